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
#include "tools/commands.h"
#include "tools/track_summary.h"

namespace fba::cli {
namespace {

namespace an = fba::analysis;

struct AnalyzeArgs {
  std::string input, output, method = "fit", format = "auto", neutral, neutral_file, model = "default";
  std::string frame_report;
  bool two_d = false, list_faps = false;
  double fps = 0, smooth = 0;
};

an::LandmarkReadOptions ReadOptions(const AnalyzeArgs& args) {
  an::LandmarkReadOptions options;
  options.format = *an::LandmarkFormatByName(args.format);
  options.use_2d = args.two_d;
  return options;
}

an::Method MethodOf(const std::string& name) { return name == "table2" ? an::Method::kTable2 : an::Method::kFit; }

// --neutral: a frame number as the input numbers its frames, or "template".
void ParseNeutral(const std::string& text, an::AnalysisOptions& options) {
  if (text.empty()) return;
  if (text == "template") {
    options.neutral_template = true;
    return;
  }
  size_t used = 0;
  long long number = 0;
  try {
    number = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) throw CliError("--neutral '" + text + "': expected a frame number or 'template'");
  options.neutral_frame = number;
}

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
    const an::PointTrack track = ValueOrThrow(an::ReadLandmarkFile(args.input, ReadOptions(args)));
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

// What goes into the .fap: the estimated track. (Recognition will choose here between the
// estimate and a recognised profile's FAPs, seed Figure 1.)
const FapTrack& TrackToWrite(const an::AnalysisResult& result) { return result.track; }

void RunAnalyze(const AnalyzeArgs& args) {
  const render::FaceModel model = ValueOrThrow(render::LoadModel(args.model));
  if (args.list_faps) {
    ListFaps(args, model);
    return;
  }
  if (args.input.empty()) throw CliError("analyze: give the landmark file IN (or --list-faps)");
  if (args.output.empty()) throw CliError("analyze: give -o OUT.fap");
  an::AnalysisOptions options;
  options.method = MethodOf(args.method);
  options.fps = args.fps;
  options.smooth_seconds = args.smooth;
  options.model = &model;
  ParseNeutral(args.neutral, options);
  const an::PointTrack points = ValueOrThrow(an::ReadLandmarkFile(args.input, ReadOptions(args)));
  std::optional<an::PointTrack> neutral_points;
  if (!args.neutral_file.empty()) {
    if (!args.neutral.empty()) throw CliError("analyze: give --neutral or --neutral-file, not both");
    neutral_points = ValueOrThrow(an::ReadLandmarkFile(args.neutral_file, ReadOptions(args)));
    options.neutral_track = &*neutral_points;
  }
  const an::AnalysisResult result = ValueOrThrow(an::AnalyzeTrack(points, options));
  const FapTrack& track = TrackToWrite(result);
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
  out << "fba analyze: wrote " << args.output << " (method " << an::MethodName(options.method) << ")\n";
  out << "input       " << args.input << ": " << points.format << "\n";
  out << "frames      " << points.frames.size() << " (" << valid << " estimated, " << points.invalid_rows
      << " without landmarks), " << FormatNumber(track.fps) << " frames/s\n";
  out << "neutral     " << result.neutral.rule << "\n";
  out << "estimated   " << result.estimated.count() << " FAPs (fba analyze --list-faps)";
  if (valid > 0) out << ", mean residual " << FormatNumber(std::round(residual / valid * 1000) / 1000) << " ES";
  out << "\n";
  for (const std::string& note : result.notes) out << "note        " << note << "\n";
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
  cmd->add_option("--method", args->method, "fit (default: the face model's rig) or table2 (the seed's 15 features)")
      ->check(CLI::IsMember({"fit", "table2"}));
  cmd->add_option("--format", args->format, "input format: auto (from the header), openface, py-feat, points")
      ->check(CLI::IsMember({"auto", "openface", "py-feat", "points"}));
  cmd->add_flag("--2d", args->two_d, "use the 2-D image landmarks (OpenFace x_i/y_i; points CSV px/py)");
  cmd->add_option("--neutral", args->neutral, "neutral face: a frame number as the input numbers it, or 'template'");
  cmd->add_option("--neutral-file", args->neutral_file, "neutral face from another landmark file (its most neutral frame)");
  cmd->add_option("--fps", args->fps, "output frame rate (default: from the input's timestamps, else 25)")
      ->check(CLI::Range(0.01, 1000.0));
  cmd->add_option("--smooth", args->smooth, "temporal smoothing: Gaussian sigma in seconds (default 0 = off)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--model", args->model, "face model of the fit: 'default' or a Candide-3 .wfm file");
  cmd->add_option("--frame-report", args->frame_report, "write per-frame validity, confidence and residual as CSV");
  cmd->add_flag("--list-faps", args->list_faps, "print which FAPs each method estimates (for IN, or the usual layouts)");
  cmd->callback([args] { RunAnalyze(*args); });
}

}  // namespace fba::cli
