// `fba info FILE`: a summary of a .fap or .bap file, or of an .fba stream (delegated to the
// codec commands' PrintStreamInfo).
#include <algorithm>
#include <cctype>
#include <iostream>
#include <memory>
#include <string>

#include "fba/bap_file.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "tools/bap_options.h"
#include "tools/bap_summary.h"
#include "tools/commands.h"
#include "tools/track_summary.h"

namespace fba::cli {
namespace {

struct InfoArgs {
  std::string path;
  double fps = 25.0;
  bool fps_given = false;
  std::string bap_angle_unit;  // empty: by the file (unit comment, else version)
  std::string bqp_table = "reference";  // for an .fba stream's body planes
};

bool HasExtension(const std::string& path, const std::string& extension) {
  if (path.size() < extension.size()) return false;
  std::string ext = path.substr(path.size() - extension.size());
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == extension;
}
bool HasFbaExtension(const std::string& path) { return HasExtension(path, ".fba"); }

// The last row of a summary, then the warnings themselves on stderr.
void PrintWarningsRow(const std::vector<std::string>& warnings) {
  std::cout << "warnings    " << (warnings.empty() ? std::string("none") : std::to_string(warnings.size()) + " (on stderr)")
            << '\n';
  std::cout.flush();
  PrintWarnings(std::cerr, warnings);
}

void RunBapInfo(const InfoArgs& args, std::string_view text) {
  BapReadOptions options;
  options.source_name = args.path;
  options.angle_unit = ParseBapAngleUnit(args.bap_angle_unit);
  const BapReadResult read = ValueOrThrow(ReadBapText(text, options));
  std::vector<std::string> warnings = read.warnings;
  if (args.fps_given) {
    warnings.push_back(args.path + ": --fps " + FormatNumber(args.fps) + " ignored: a .bap header gives " +
                       FormatNumber(read.track.fps) + " fps");
  }
  TrackOrigin origin;
  origin.source = args.path;
  origin.format = "BAP text: " + DescribeBapLayout(read.layout);
  origin.declared_frames = read.declared_frames;
  // Values are shown as written; only the degrees depend on the unit.
  const std::string units = "rotations in " + std::string(BapAngleUnitName(read.track.angle_unit)) + " (" +
                            read.angle_unit_source + "), values as written; translations and extensions as written";
  PrintBapTrackSummary(std::cout, read.track, SummarizeBapTrack(read.track), origin, units);
  PrintWarningsRow(warnings);
}

// An FBA stream starts with the visual object sequence (00 00 01 B0) in general, but the
// streams this toolkit handles start with a face object start code: 00 00 01 BA (face object)
// or 00 00 01 01 (face object plane), fba-bitstream.md §1.1.
bool HasFbaStartCode(std::string_view bytes) {
  return bytes.size() >= 4 && bytes[0] == '\0' && bytes[1] == '\0' && bytes[2] == '\x01' &&
         (bytes[3] == '\xBA' || bytes[3] == '\x01');
}

void RunInfo(const InfoArgs& args) {
  if (HasFbaExtension(args.path)) {
    PrintStreamInfo(args.path, ParseBqpTable(args.bqp_table));
    return;
  }
  const std::string text = ValueOrThrow(ReadWholeFile(args.path));
  if (HasFbaStartCode(text)) {
    if (args.path == "-") throw CliError("-: an .fba stream on standard input is not supported by info; give its path");
    PrintStreamInfo(args.path, ParseBqpTable(args.bqp_table));
    return;
  }
  if (HasExtension(args.path, ".bap") || (!HasExtension(args.path, ".fap") && LooksLikeBapText(text))) {
    RunBapInfo(args, text);
    return;
  }
  if (!args.bap_angle_unit.empty()) throw CliError(args.path + ": --bap-angle-unit applies to .bap files only");
  FapReadOptions options;
  options.source_name = args.path;
  options.headerless_fps = args.fps;
  const FapReadResult read = ValueOrThrow(ReadFapText(text, options));
  std::vector<std::string> warnings = read.warnings;
  if (args.fps_given && !read.headerless) {
    warnings.push_back(args.path + ": --fps " + FormatNumber(args.fps) + " ignored: the header gives " +
                       FormatNumber(read.track.fps) + " fps");
  }
  TrackOrigin origin;
  origin.source = args.path;
  origin.format = read.headerless ? "FAP text without header (headerless message; rate from --fps)"
                                  : "FAP text, version " + read.track.version;
  origin.declared_frames = read.headerless ? -1 : read.declared_frames;
  PrintTrackSummary(std::cout, read.track, SummarizeTrack(read.track), origin);
  PrintWarningsRow(warnings);
}

}  // namespace

void AddInfoCommand(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* info = app.add_subcommand("info", "Summarize a .fap or .bap file (or an .fba stream)");
  info->add_option("FILE", args->path, "a .fap or .bap text file, an .fba stream, or - for standard input")
      ->required();
  info->add_option("--fps", args->fps, "frame rate for a .fap file without header (default 25)")
      ->check(CLI::Range(1e-3, 1000.0));
  AddBapAngleUnitOption(info, args->bap_angle_unit,
                        "unit of a .bap file's rotations: rad1e5 (1e-5 rad) or halfturn (100000 = 180 deg); default: "
                        "the file's '# angle unit:' comment, else halfturn for version 3.2 and rad1e5 otherwise");
  AddBqpTableOption(info, args->bqp_table,
                    "BAP step table of an .fba stream's body planes: reference (the reference decoder's, default) "
                    "or standard; nothing in a stream says which");
  info->callback([args, info] {
    args->fps_given = info->count("--fps") > 0;
    RunInfo(*args);
  });
}

}  // namespace fba::cli
