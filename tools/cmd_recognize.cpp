// `fba recognize IN.fap`: the synthesis profiles, inverted (synthesis/recognize.h): per frame a
// belief per archetype, the best profile, an activation estimate and the nearest emotion word, or
// "none"; a per-frame CSV report and a readable summary with the segments.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "synthesis/recognize.h"
#include "synthesis/send.h"
#include "synthesis/text_lines.h"
#include "tools/commands.h"
#include "tools/recognition_report.h"
#include "tools/track_summary.h"

namespace fba::cli {
namespace {

namespace syn = fba::synthesis;

struct RecognizeArgs {
  std::string input;
  std::string report;
  std::vector<std::string> profile_files, word_files;
  std::optional<double> threshold;
  double hysteresis = 0.1;
  std::string angles = "whissell";
  std::string lower_lip = "printed";
  double fps = 25;
  bool no_wheel_blends = false;
  std::string send, output;  // Figure 1: what the analysis side sends
};

bool EndsWithCsv(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".csv";
}

void RunRecognize(const RecognizeArgs& args) {
  if (EndsWithCsv(args.input))
    throw CliError(args.input + ": a landmark CSV needs the feature-point analysis (fba analyze, issue #15), "
                   "which this build does not have yet; give a .fap track");
  syn::ProfileSet profiles(args.lower_lip == "physical" ? syn::LowerLipReading::kPhysical
                                                       : syn::LowerLipReading::kAsPrinted);
  syn::WordTable words;
  for (const std::string& path : args.profile_files)
    ThrowIfError(profiles.LoadText(ValueOrThrow(ReadWholeFile(path, syn::kMaxTextBytes + 1)), path));
  for (const std::string& path : args.word_files)
    ThrowIfError(words.LoadText(ValueOrThrow(ReadWholeFile(path, syn::kMaxTextBytes + 1)), path));
  syn::RecognizerOptions options;
  if (args.threshold) options.threshold = *args.threshold;
  options.hysteresis_seconds = args.hysteresis;
  options.wheel_blends = !args.no_wheel_blends;
  options.angles = args.angles == "grid" ? syn::AngleSet::kGrid : syn::AngleSet::kWhissell;
  const syn::Recognizer recognizer = ValueOrThrow(syn::Recognizer::Create(profiles, words, options));

  FapReadOptions read_options;
  read_options.source_name = args.input;
  read_options.headerless_fps = args.fps;
  const FapReadResult read = ValueOrThrow(ReadFapText(ValueOrThrow(ReadWholeFile(args.input)), read_options));
  PrintWarnings(std::cerr, read.warnings);
  const syn::TrackRecognition recognition = syn::RecognizeTrack(read.track, recognizer);

  if (args.send.empty() != args.output.empty()) throw CliError("recognize: --send and -o go together");
  std::optional<FapTrack> sent;
  if (!args.send.empty()) {
    syn::SendOptions send;
    send.mode = *syn::ParseSendMode(args.send);
    sent = ValueOrThrow(syn::ComposeSentTrack(read.track, recognition, recognizer, send)).track;
  }
  if (!args.report.empty()) ThrowIfError(WriteFileAtomic(args.report, RecognitionCsv(read.track, recognition, recognizer)));
  if (sent) ThrowIfError(WriteFileAtomic(args.output, WriteFapText(*sent)));
  std::ostream& out = args.report == "-" || args.output == "-" ? std::cerr : std::cout;
  out << RecognitionSummary(args.input, read.track, recognition, recognizer);
  if (!args.report.empty() && args.report != "-") out << "wrote " << args.report << '\n';
  if (sent && args.output != "-") out << "wrote " << args.output << " (what Figure 1 sends: " << args.send << ")\n";
}

}  // namespace

void AddRecognizeCommand(CLI::App& app) {
  auto args = std::make_shared<RecognizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "recognize", "Recognise expressions in a FAP track: belief per archetype, activation, word, segments");
  cmd->add_option("IN", args->input, ".fap track (landmark .csv once the analysis exists)")->required();
  cmd->add_option("--report", args->report, "per-frame CSV report (- for standard output)");
  cmd->add_option("--profiles", args->profile_files, "profile file(s) adding or replacing profiles (synthesis/README.md)");
  cmd->add_option("--words", args->word_files, "word file(s) adding or overriding emotion words");
  cmd->add_option("--threshold", args->threshold,
                  "belief below which a frame is 'none', 0..1 (default " +
                      FormatNumber(syn::kDefaultRecognitionThreshold) + ", chosen in synthesis/README.md)");
  cmd->add_option("--hysteresis", args->hysteresis,
                  "seconds a new label must hold before it starts a segment (default 0.1, at least 2 frames)");
  cmd->add_option("--angles", args->angles, "which words belong to a category: whissell (default) or grid angles")
      ->check(CLI::IsMember({"whissell", "grid"}));
  cmd->add_option("--lower-lip", args->lower_lip,
                  "Table 3's raise_b_midlip sign: printed (default) or physical (synthesis/README.md)")
      ->check(CLI::IsMember({"printed", "physical"}));
  cmd->add_option("--send", args->send,
                  "also write what Figure 1 sends (-o): auto (the profile where recognised, else the FAPs), "
                  "profile, estimated")
      ->check(CLI::IsMember({"auto", "profile", "estimated"}));
  cmd->add_option("-o,--output", args->output, "with --send: the .fap track to write (- for standard output)");
  cmd->add_flag("--no-wheel-blends", args->no_wheel_blends,
                "match the profiles only, not the blends of neighbouring archetypes");
  cmd->add_option("--fps", args->fps, "frame rate of a headerless .fap (default 25)")->check(CLI::Range(0.1, 1000.0));
  cmd->callback([args] { RunRecognize(*args); });
}

}  // namespace fba::cli
