// `fba analyze`: a landmark track (OpenFace / py-feat CSV, or the toolkit's feature-point CSV)
// to a .fap track, by the seed's Table 2 or by the model fit (fba/analysis/analyze.h).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fba/analysis/analyze.h"
#include "fba/analysis/ibug68.h"
#include "fba/analysis/landmark_csv.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "fba/render/face_model.h"
#include "synthesis/recognize.h"
#include "synthesis/send.h"
#include "tools/analysis_input.h"
#include "tools/commands.h"
#include "tools/recognition_report.h"
#include "tools/recognizer_options.h"
#include "tools/track_summary.h"

namespace fba::cli {
namespace {

namespace an = fba::analysis;

struct AnalyzeArgs {
  std::string input, output;
  AnalysisArgs analysis;
  std::string frame_report;
  bool list_faps = false;
  std::string send;  // Figure 1: estimated (default), auto, profile
  RecognizerArgs recognizer;
};

std::string Mark(bool on) { return on ? "  x  " : "  .  "; }

// The FAPs each method estimates: for the input's points, or without an input for the 68-point
// layout (3-D and 2-D) and for every feature point of the face model (the rasterizer's output).
void ListFaps(const AnalyzeArgs& args, const render::FaceModel& model) {
  struct Column {
    std::string title;
    FapMask mask;
  };
  std::vector<Column> columns;
  auto add = [&](const std::string& title, const std::vector<FeaturePointId>& points, int dims) {
    columns.push_back({"table2 " + title, an::EstimableFaps(an::Method::kTable2, points, dims, model)});
    columns.push_back({"fit " + title, an::EstimableFaps(an::Method::kFit, points, dims, model)});
  };
  if (!args.input.empty()) {
    const an::PointTrack track = ValueOrThrow(an::ReadLandmarkFile(args.input, LandmarkOptionsOf(args.analysis)));
    std::vector<FeaturePointId> points;
    for (FeaturePointId id : track.common_points())
      if (!track.is_stand_in(id)) points.push_back(id);
    std::cout << args.input << ": " << track.format << ", " << points.size() << " tracked feature points\n";
    add(std::to_string(track.dimensions) + "-D", points, track.dimensions);
  } else {
    const std::vector<FeaturePointId> ibug = an::TrackedIbugPoints();
    std::vector<FeaturePointId> all;
    for (const auto& [id, vertex] : model.feature_vertices) all.push_back(id);
    add("68pt 3-D", ibug, 3);
    add("68pt 2-D", ibug, 2);
    add("model 3-D", all, 3);
  }
  std::printf("%3s  %-22s %-5s", "FAP", "name", "unit");
  for (const Column& c : columns) std::printf(" %-15s", c.title.c_str());
  std::printf("\n");
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    bool any = false;
    for (const Column& c : columns) any = any || c.mask.test(static_cast<size_t>(fap - 1));
    if (!any) continue;
    const FapInfo& info = Fap(fap);
    std::printf("%3d  %-22s %-5s", fap, std::string(info.name).c_str(), std::string(FapUnitName(info.unit)).c_str());
    for (const Column& c : columns) std::printf(" %-15s", Mark(c.mask.test(static_cast<size_t>(fap - 1))).c_str());
    std::printf("\n");
  }
  std::printf("%-33s", "total");
  for (const Column& c : columns) std::printf(" %-15zu", c.mask.count());
  std::printf("\n");
}

std::string FrameReport(const an::PointTrack& points, const an::AnalysisResult& result) {
  std::string out = "frame,time,valid,confidence,residual_es,converged\n";
  char line[160];
  for (size_t i = 0; i < result.frames.size(); ++i) {
    const an::FrameEstimate& f = result.frames[i];
    const std::string confidence = f.confidence ? FormatNumber(*f.confidence) : "";
    std::snprintf(line, sizeof line, "%lld,%s,%d,%s,%.6g,%d\n", static_cast<long long>(points.frames[i].frame_number),
                  FormatNumber(result.track.time_of(i)).c_str(), f.valid ? 1 : 0, confidence.c_str(), f.residual,
                  f.converged ? 1 : 0);
    out += line;
  }
  return out;
}

// What goes into the .fap (the seed's Figure 1): the estimate, or with --send auto|profile the
// recognised profiles where they are recognised (synthesis/send.h).
struct Sending {
  std::optional<synthesis::Recognizer> recognizer;
  synthesis::TrackRecognition recognition;
  synthesis::SentTrack sent;
};

Sending ComposeSent(const AnalyzeArgs& args, const an::AnalysisResult& result) {
  const FapTrack& estimate = result.track;
  Sending out;
  const synthesis::SendMode mode = *synthesis::ParseSendMode(args.send);
  if (mode == synthesis::SendMode::kEstimated) {
    out.sent.track = estimate;
    return out;
  }
  out.recognizer.emplace(BuildRecognizer(args.recognizer));
  const synthesis::FapNoise noise = AnalysedTrackNoise(result);
  out.recognition = synthesis::RecognizeTrack(estimate, *out.recognizer, &noise);
  synthesis::SendOptions options;
  options.mode = mode;
  out.sent = ValueOrThrow(synthesis::ComposeSentTrack(estimate, out.recognition, *out.recognizer, options));
  return out;
}

void RunAnalyze(const AnalyzeArgs& args) {
  if (args.list_faps) {
    ListFaps(args, ValueOrThrow(render::LoadModel(args.analysis.model)));
    return;
  }
  if (args.input.empty()) throw CliError("analyze: give the landmark file IN (or --list-faps)");
  if (args.output.empty()) throw CliError("analyze: give -o OUT.fap");
  const AnalysedFile analysed = AnalyseLandmarkFile(args.input, args.analysis);
  const an::PointTrack& points = analysed.points;
  const an::AnalysisResult& result = analysed.result;
  const Sending sending = ComposeSent(args, result);
  const FapTrack& track = sending.sent.track;
  if (!args.frame_report.empty()) ThrowIfError(WriteFileAtomic(args.frame_report, FrameReport(points, result)));
  ThrowIfError(WriteFileAtomic(args.output, WriteFapText(track)));

  std::ostream& out = args.output == "-" ? std::cerr : std::cout;
  size_t valid = 0;
  double residual = 0;
  for (const an::FrameEstimate& f : result.frames)
    if (f.valid) {
      ++valid;
      residual += f.residual;
    }
  const an::Method method = args.analysis.method == "table2" ? an::Method::kTable2 : an::Method::kFit;
  out << "fba analyze: wrote " << args.output << " (method " << an::MethodName(method) << ", sends " << args.send
      << ")\n";
  out << "input       " << args.input << ": " << points.format << "\n";
  out << "frames      " << points.frames.size() << " (" << valid << " estimated, " << points.invalid_rows
      << " without landmarks), " << FormatNumber(track.fps) << " frames/s\n";
  out << "neutral     " << result.neutral.rule << "\n";
  out << "estimated   " << result.estimated.count() << " FAPs (fba analyze --list-faps)";
  if (valid > 0) out << ", mean residual " << FormatNumber(std::round(residual / valid * 1000) / 1000) << " ES";
  out << "\n";
  for (const std::string& note : result.notes) out << "note        " << note << "\n";
  if (args.send != "estimated") {
    size_t driven = 0;
    for (double w : sending.sent.profile_weight) driven += w > 0;
    out << "sent        " << args.send << ": " << sending.sent.timeline.keys.size() << " recognised segment(s) sent as "
        << "profiles, " << driven << " of " << track.frames.size() << " frames driven by them\n";
    out << "\n" << RecognitionSummary(args.input, result.track, sending.recognition, *sending.recognizer);
  }
  TrackOrigin origin;
  origin.source = args.output;
  origin.format = "FAP text, version 2.1 (analysed)";
  origin.declared_frames = static_cast<int64_t>(track.frames.size());
  out << "\n";
  PrintTrackSummary(out, track, SummarizeTrack(track), origin);
  out.flush();
  PrintWarnings(std::cerr, result.warnings);
}

}  // namespace

void AddAnalyzeCommand(CLI::App& app) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* cmd = app.add_subcommand("analyze", "Estimate a .fap track from facial landmarks (OpenFace, py-feat, points CSV)");
  cmd->add_option("input", args->input, "landmark CSV: OpenFace 2.x, py-feat, or frame,point,x,y[,z] ('-' for stdin)");
  cmd->add_option("-o,--output", args->output, "output .fap file ('-' for standard output)");
  AddAnalysisOptions(cmd, args->analysis, true);
  args->send = "estimated";
  cmd->add_option("--send", args->send,
                  "what the .fap carries (the seed's Figure 1): estimated (default: the estimated FAPs), auto (the "
                  "recognised profile where one is recognised, the estimate elsewhere), profile (the profiles only)")
      ->check(CLI::IsMember({"auto", "profile", "estimated"}));
  AddRecognizerOptions(cmd, args->recognizer);
  cmd->add_option("--frame-report", args->frame_report, "write per-frame validity, confidence and residual as CSV");
  cmd->add_flag("--list-faps", args->list_faps, "print which FAPs each method estimates (for IN, or the usual layouts)");
  cmd->callback([args] { RunAnalyze(*args); });
}

}  // namespace fba::cli
