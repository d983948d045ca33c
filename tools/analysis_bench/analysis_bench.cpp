// fba-analysis-bench: accuracy of the analysis in the closed loop (synthesis -> rasterizer's
// feature points -> noise and head rotation -> analysis), the plausibility of its estimates on
// real tracker output, and its speed. Deterministic except for the timings, which are printed
// and written only with --speed. The committed results are tools/data/analysis_bench.csv (.svg)
// and tools/data/analysis_corpus.csv; tests/analysis compares them with a fresh run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fba/analysis/analyze.h"
#include "fba/analysis/landmark_csv.h"
#include "fba/file_io.h"
#include "fba/render/face_model.h"
#include "synthesis/profile.h"
#include "tools/cpu_clock.h"
#include "tools/analysis_bench/closed_loop.h"

namespace {

namespace an = fba::analysis;
namespace bench = fba::bench;

struct Args {
  std::string csv, plot, corpus, corpus_csv, speed_csv, check_csv;
  bool speed = false, quick = false, calibrate = false;
  int speed_frames = 20000;
};

[[noreturn]] void Usage(const char* why) {
  std::fprintf(stderr,
               "fba-analysis-bench: %s\n"
               "usage: fba-analysis-bench [--csv FILE] [--plot FILE.svg] [--corpus DIR --corpus-csv FILE]\n"
               "                          [--speed [--speed-frames N] [--speed-csv FILE]] [--check-csv FILE] [--quick]\n"
               "       fba-analysis-bench --calibrate   (the fit's symmetry prior, on the calibration cases)\n",
               why);
  std::exit(2);
}

Args Parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) Usage(("missing value after " + arg).c_str());
      return argv[++i];
    };
    if (arg == "--csv") a.csv = value();
    else if (arg == "--plot") a.plot = value();
    else if (arg == "--corpus") a.corpus = value();
    else if (arg == "--corpus-csv") a.corpus_csv = value();
    else if (arg == "--speed") a.speed = true;
    else if (arg == "--speed-frames") a.speed_frames = std::atoi(value().c_str());
    else if (arg == "--speed-csv") a.speed_csv = value();
    else if (arg == "--quick") a.quick = true;
    else if (arg == "--calibrate") a.calibrate = true;
    else if (arg == "--check-csv") a.check_csv = value();
    else Usage(("unknown argument " + arg).c_str());
  }
  if (a.speed_frames < 100) Usage("--speed-frames must be at least 100");
  return a;
}

template <typename T>
T OrDie(fba::Result<T> r) {
  if (!r.ok()) {
    std::fprintf(stderr, "fba-analysis-bench: %s\n", r.status().message().c_str());
    std::exit(1);
  }
  return std::move(r).value();
}
void OrDie(const fba::Status& s) {
  if (!s.ok()) {
    std::fprintf(stderr, "fba-analysis-bench: %s\n", s.message().c_str());
    std::exit(1);
  }
}

void PrintSummary(const std::vector<bench::LoopResult>& results) {
  std::printf("%-7s %-6s %-4s %5s %4s  %8s %8s %6s  %s\n", "method", "points", "dims", "noise", "rot", "table2",
              "worst", "FAP", "targets met");
  for (const bench::LoopResult& r : results) {
    // Mean over the Table 2 FAPs of RMS / smallest Table 3 std; the worst such FAP.
    double sum = 0, worst = 0;
    int n = 0, worst_fap = 0, met = 0, targets = 0;
    for (int fap = fba::kFirstLowLevelFap; fap <= fba::kNumFaps; ++fap) {
      if (!r.estimated.test(static_cast<size_t>(fap - 1))) continue;
      if (const auto t = bench::TargetOf(r, fap)) {
        ++targets;
        met += r.per_fap[static_cast<size_t>(fap - 1)].rms() <= *t;
      }
      const auto s = fba::synthesis::Table3StddevSpan(fap);
      if (!s || !bench::IsTable2Fap(fap)) continue;
      const double rel = r.per_fap[static_cast<size_t>(fap - 1)].rms() / s->min;
      sum += rel;
      ++n;
      if (rel > worst) worst = rel, worst_fap = fap;
    }
    std::printf("%-7s %-6s %-4d %5.1f %4.0f  %8.3f %8.3f %6d  %s\n", std::string(an::MethodName(r.method)).c_str(),
                r.condition.points.c_str(), r.condition.dims, r.condition.noise_px, r.condition.rotation_deg,
                n ? sum / n : 0.0, worst, worst_fap,
                targets ? (std::to_string(met) + "/" + std::to_string(targets)).c_str() : "-");
  }
  std::printf("(table2 / worst: RMS error over the Table 2 FAPs relative to each FAP's smallest Table 3 std)\n");
}

// Frames per second of AnalyzeTrack on a 68-point track (parsing excluded), one thread, CPU time.
std::string MeasureSpeed(const fba::render::FaceModel& model, int frames) {
  std::string csv = "method,points,dims,frames,seconds,frames_per_s\n";
  const fba::FapTrack truth = OrDie(bench::SynthesizeCase({"joy", 1.0, 1, true}, 20));
  for (int dims : {3, 2}) {
    bench::LoopCondition condition{"68pt", dims, 1.0, 20};
    const an::PointTrack base = bench::PointsOf(truth, model, condition, 7);
    an::PointTrack track = base;
    track.frames.clear();
    for (int i = 0; i < frames; ++i) {
      an::PointFrame f = base.frames[static_cast<size_t>(i) % base.frames.size()];
      f.frame_number = i;
      track.frames.push_back(std::move(f));
    }
    for (an::Method m : {an::Method::kFit, an::Method::kTable2}) {
      an::AnalysisOptions options;
      options.method = m;
      options.neutral_frame = 0;
      options.model = &model;
      // CPU time: the machine is shared, so wall time would count other programs' turns too.
      const double start = fba::cli::ProcessCpuSeconds();
      const an::AnalysisResult result = OrDie(an::AnalyzeTrack(track, options));
      const double seconds = fba::cli::ProcessCpuSeconds() - start;
      const double fps = frames / seconds;
      std::printf("speed: %-6s 68pt %dd  %d frames in %.3f s = %.0f frames/s\n", std::string(an::MethodName(m)).c_str(),
                  dims, frames, seconds, fps);
      char line[160];
      std::snprintf(line, sizeof line, "%s,68pt,%d,%d,%.4f,%.0f\n", std::string(an::MethodName(m)).c_str(), dims,
                    frames, seconds, fps);
      csv += line;
      if (result.track.frames.size() != static_cast<size_t>(frames)) std::abort();
    }
  }
  return csv;
}

// The scale of the fit's prior on left-right differences, from cases the benchmark does not
// evaluate: the synthesis' RMS left-right difference, and the closed loop at 1 px with +-20
// degrees of head rotation for scales around it (mean RMS / smallest Table 3 std over the
// Table 2 FAPs, and the worst ratio of fit to table2 over them).
void Calibrate(const fba::render::FaceModel& model) {
  const std::vector<bench::LoopCase> cases = bench::CalibrationCases();
  const bench::SymmetrySpread spread = OrDie(bench::MeasureSymmetrySpread(cases));
  std::printf("calibration: %zu cases; RMS left-right difference of the synthesis, pooled over the pairs it moves: %.2f\n",
              cases.size(), spread.pooled);
  for (const auto& [left, rms] : spread.per_pair)
    std::printf("  %2d/%2d %-22s %8.2f\n", left, left + 1, std::string(fba::Fap(left).name).c_str(), rms);
  std::vector<bench::LoopCondition> conditions;
  for (const char* points : {"model", "68pt"})
    for (int dims : {3, 2}) conditions.push_back({points, dims, 1.0, 20});
  std::printf("%8s %-9s %10s %12s\n", "floor", "input", "fit mean", "worst fit/table2");
  for (double scale : {0.0, 4.0, 7.7, 16.0, 32.0}) {
    const auto results = OrDie(bench::RunClosedLoop(cases, conditions, model, scale));
    for (size_t i = 0; i + 1 < results.size(); i += 2) {
      const bench::LoopResult& fit = results[i];
      const bench::LoopResult& table2 = results[i + 1];
      double sum = 0, worst = 0;
      int n = 0, worst_fap = 0;
      for (int fap = fba::kFirstLowLevelFap; fap <= fba::kNumFaps; ++fap) {
        const auto s = fba::synthesis::Table3StddevSpan(fap);
        if (!s || !bench::IsTable2Fap(fap) || !fit.estimated.test(static_cast<size_t>(fap - 1))) continue;
        const double rms = fit.per_fap[static_cast<size_t>(fap - 1)].rms();
        sum += rms / s->min;
        ++n;
        const double ratio = rms / table2.per_fap[static_cast<size_t>(fap - 1)].rms();
        if (table2.estimated.test(static_cast<size_t>(fap - 1)) && ratio > worst) worst = ratio, worst_fap = fap;
      }
      std::printf("%8.1f %-9s %10.3f %12.3f (FAP %d)\n", scale, fit.condition.Name().c_str(), n ? sum / n : 0.0, worst,
                  worst_fap);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = Parse(argc, argv);
  const fba::render::FaceModel model = fba::render::DefaultFace();
  if (args.calibrate) {
    Calibrate(model);
    return 0;
  }
  std::vector<bench::LoopCase> cases = bench::DefaultCases();
  if (args.quick) cases = bench::CheckCases();
  const auto results = OrDie(bench::RunClosedLoop(cases, bench::DefaultConditions(), model));
  PrintSummary(results);
  const std::string csv = bench::AccuracyCsv(results);
  if (!args.csv.empty()) OrDie(fba::WriteFileAtomic(args.csv, csv));
  if (!args.plot.empty()) OrDie(fba::WriteFileAtomic(args.plot, bench::AccuracySvg(csv)));
  if (!args.check_csv.empty()) {
    const auto check = OrDie(bench::RunClosedLoop(bench::CheckCases(), bench::CheckConditions(), model));
    OrDie(fba::WriteFileAtomic(args.check_csv, bench::AccuracyCsv(check)));
  }
  if (!args.corpus.empty()) {
    const auto rows = OrDie(bench::AnalyzeCorpus(args.corpus, model));
    int outside = 0, raw_outside = 0;
    for (const bench::CorpusRow& r : rows) {
      if (!r.within()) ++outside;
      if (r.raw_within()) continue;
      ++raw_outside;
      std::printf("corpus: %s %s %s FAP %d (%s) raw [%g, %g] beyond [%g, %g]: %lld values limited, output [%g, %g]\n",
                  r.file.c_str(), r.input.c_str(), r.method.c_str(), r.fap, std::string(fba::Fap(r.fap).name).c_str(),
                  r.raw_min, r.raw_max, *r.bound_low, *r.bound_high, static_cast<long long>(r.limited), r.min, r.max);
    }
    std::printf("corpus: %zu rows, raw estimates beyond the synthesis profiles' ranges on %d, output on %d\n",
                rows.size(), raw_outside, outside);
    if (!args.corpus_csv.empty()) OrDie(fba::WriteFileAtomic(args.corpus_csv, bench::CorpusCsv(rows)));
  }
  if (args.speed) {
    const std::string speed = MeasureSpeed(model, args.speed_frames);
    if (!args.speed_csv.empty()) OrDie(fba::WriteFileAtomic(args.speed_csv, speed));
  }
  return 0;
}
