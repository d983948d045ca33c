// `fba recognize IN.fap`: the synthesis profiles, inverted (synthesis/recognize.h): per frame a
// belief per archetype, the best profile, an activation estimate and the nearest emotion word, or
// "none"; a per-frame CSV report and a readable summary with the segments.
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
#include "tools/analysis_input.h"
#include "tools/commands.h"
#include "tools/recognition_report.h"
#include "tools/recognizer_options.h"
#include "tools/track_summary.h"

namespace fba::cli {
namespace {

namespace syn = fba::synthesis;

struct RecognizeArgs {
  std::string input;
  std::string report;
  RecognizerArgs recognizer;
  AnalysisArgs analysis;  // a landmark CSV is analysed first
  double fps = 25;
  std::string send, output;  // Figure 1: what the analysis side sends
};

// The track to recognise: a .fap as it is, a landmark CSV through the feature-point analysis;
// for an analysed track also the noise of its values for the neutral hypothesis (they are
// differences from its neutral reference, whose own noise the track's frames cannot show; a
// .fap's noise RecognizeTrack estimates from the track alone).
struct InputTrackNoise {
  FapTrack track;
  std::optional<syn::FapNoise> noise;
};

InputTrackNoise InputTrack(const RecognizeArgs& args, std::ostream& out) {
  if (IsLandmarkCsvPath(args.input)) {
    const AnalysedFile analysed = AnalyseLandmarkFile(args.input, args.analysis);
    out << "analysed    " << args.input << ": " << analysed.points.format << ", method "
        << analysis::MethodName(args.analysis.method == "table2" ? analysis::Method::kTable2 : analysis::Method::kFit)
        << ", " << analysed.result.estimated.count() << " FAPs estimated, " << analysed.points.invalid_rows
        << " frames without landmarks\n";
    out << "neutral     " << analysed.result.neutral.rule << "\n";
    PrintWarnings(std::cerr, analysed.result.warnings);
    return {analysed.result.track, AnalysedTrackNoise(analysed.result)};
  }
  FapReadOptions read_options;
  read_options.source_name = args.input;
  read_options.headerless_fps = args.fps;
  FapReadResult read = ValueOrThrow(ReadFapText(ValueOrThrow(ReadWholeFile(args.input)), read_options));
  PrintWarnings(std::cerr, read.warnings);
  return {std::move(read.track), std::nullopt};
}

void RunRecognize(const RecognizeArgs& args) {
  const syn::Recognizer recognizer = BuildRecognizer(args.recognizer);
  if (args.send.empty() != args.output.empty()) throw CliError("recognize: --send and -o go together");
  std::ostream& out = args.report == "-" || args.output == "-" ? std::cerr : std::cout;
  const InputTrackNoise input = InputTrack(args, out);
  const FapTrack& track = input.track;
  const syn::TrackRecognition recognition =
      syn::RecognizeTrack(track, recognizer, input.noise ? &*input.noise : nullptr);

  std::optional<FapTrack> sent;
  if (!args.send.empty()) {
    syn::SendOptions send;
    send.mode = *syn::ParseSendMode(args.send);
    sent = ValueOrThrow(syn::ComposeSentTrack(track, recognition, recognizer, send)).track;
  }
  if (!args.report.empty()) ThrowIfError(WriteFileAtomic(args.report, RecognitionCsv(track, recognition, recognizer)));
  if (sent) ThrowIfError(WriteFileAtomic(args.output, WriteFapText(*sent)));
  out << RecognitionSummary(args.input, track, recognition, recognizer);
  if (!args.report.empty() && args.report != "-") out << "wrote " << args.report << '\n';
  if (sent && args.output != "-") out << "wrote " << args.output << " (what Figure 1 sends: " << args.send << ")\n";
}

}  // namespace

void AddRecognizeCommand(CLI::App& app) {
  auto args = std::make_shared<RecognizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "recognize", "Recognise expressions in a FAP track: belief per archetype, activation, word, segments");
  cmd->add_option("IN", args->input, ".fap track, or a landmark .csv (OpenFace, py-feat, points) that is analysed first")->required();
  cmd->add_option("--report", args->report, "per-frame CSV report (- for standard output)");
  AddRecognizerOptions(cmd, args->recognizer);
  cmd->add_option("--send", args->send,
                  "also write what Figure 1 sends (-o): auto (the profile where recognised, else the FAPs), "
                  "profile, estimated")
      ->check(CLI::IsMember({"auto", "profile", "estimated"}));
  cmd->add_option("-o,--output", args->output, "with --send: the .fap track to write (- for standard output)");
  cmd->add_option("--fps", args->fps, "frame rate of a headerless .fap (default 25)")->check(CLI::Range(0.1, 1000.0));
  AddAnalysisOptions(cmd, args->analysis, false);
  cmd->callback([args] { RunRecognize(*args); });
}

}  // namespace fba::cli
