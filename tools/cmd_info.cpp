// `fba info FILE`: a summary of a .fap file, or of an .fba stream (delegated to the codec
// commands' PrintStreamInfo).
#include <algorithm>
#include <cctype>
#include <iostream>
#include <memory>
#include <string>

#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "tools/commands.h"
#include "tools/track_summary.h"

namespace fba::cli {
namespace {

struct InfoArgs {
  std::string path;
  double fps = 25.0;
  bool fps_given = false;
};

bool HasFbaExtension(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".fba";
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
    PrintStreamInfo(args.path);
    return;
  }
  const std::string text = ValueOrThrow(ReadWholeFile(args.path));
  if (HasFbaStartCode(text)) {
    if (args.path == "-") throw CliError("-: an .fba stream on standard input is not supported by info; give its path");
    PrintStreamInfo(args.path);
    return;
  }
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
  std::cout << "warnings    " << (warnings.empty() ? std::string("none") : std::to_string(warnings.size()) + " (on stderr)")
            << '\n';
  std::cout.flush();
  PrintWarnings(std::cerr, warnings);
}

}  // namespace

void AddInfoCommand(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* info = app.add_subcommand("info", "Summarize a .fap file (or an .fba stream)");
  info->add_option("FILE", args->path, "a .fap text file, an .fba stream, or - for standard input")->required();
  info->add_option("--fps", args->fps, "frame rate for a .fap file without header (default 25)")
      ->check(CLI::Range(1e-3, 1000.0));
  info->callback([args, info] {
    args->fps_given = info->count("--fps") > 0;
    RunInfo(*args);
  });
}

}  // namespace fba::cli
