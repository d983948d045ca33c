// The analysis benchmark's harness, shared by `fba-analysis-bench` and the tests that compare
// its committed results (tools/data/analysis_bench.csv): the closed loop
//   synthesis (emotion -> FAP track) -> the rasterizer's deformation (feature points, model
//   units and projected pixels) -> landmark noise and head rotation -> fba_analysis -> the error
//   against the synthesised track,
// the plausibility of the estimates on real tracker output, and the analysis speed.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fba/analysis/analyze.h"
#include "fba/analysis/point_track.h"
#include "fba/fap_track.h"
#include "fba/render/face_model.h"
#include "fba/render/renderer.h"
#include "fba/status.h"

namespace fba::bench {

// One synthesised performance: an emotion (archetype or word) at a fraction of its own
// activation, a seed, optionally with Greta's blinks.
struct LoopCase {
  std::string emotion;
  double activation_factor = 1;
  uint64_t seed = 1;
  bool blinks = false;
};

// How the points reach the analysis.
struct LoopCondition {
  std::string points = "model";  // "model": every feature point on a vertex; "68pt": a 68-point tracker's
  int dims = 3;                  // 3: model units; 2: pixels of the 512x512 render (perspective camera)
  double noise_px = 0;           // Gaussian landmark noise, pixels at 512x512 (3-D: the same in model units)
  double rotation_deg = 0;       // head pitch, yaw and roll each wander smoothly over +-this (frame 0 frontal)
  std::string Name() const;      // e.g. "model-3d"
};

// The default benchmark: six archetypes and eight words (same-category, wheel blends), seeds 1
// and 2 (2 with blinks), at their own activation and at 3/4 of it; 2 s each at 25 frames/s.
std::vector<LoopCase> DefaultCases();
// A small subset that tests recompute in well under a second: an archetype with blinks and a
// wheel blend, without the 0.5 and 2 px noise levels. Committed beside the full results.
std::vector<LoopCase> CheckCases();
// The calibration set of the fit's symmetry prior (model_fit.h kFitSymmetryStddev): the
// default cases' emotions and activations at seeds 5 and 7 (7 with blinks), none of which the
// benchmark evaluates.
std::vector<LoopCase> CalibrationCases();
// The RMS left-right difference (model_fit.h RightPartner pairs) of the synthesised tracks, over
// every frame and every pair the track moves, pooled (first) and per pair (FAP of the left one).
struct SymmetrySpread {
  double pooled = 0;
  std::vector<std::pair<int, double>> per_pair;
};
Result<SymmetrySpread> MeasureSymmetrySpread(const std::vector<LoopCase>& cases);
std::vector<LoopCondition> CheckConditions();
// Every combination of points {model, 68pt}, dims {3, 2}, noise {0, 0.5, 1, 2} px and rotation
// {0, 20} degrees.
std::vector<LoopCondition> DefaultConditions();
inline constexpr int kRenderSize = 512;

// The synthesised truth of a case, with head rotation when asked.
Result<FapTrack> SynthesizeCase(const LoopCase& c, double rotation_deg);

// The feature points of every frame of `truth` posed on the model, as the analysis reads them:
// 3-D in model units, or 2-D in pixels of a kRenderSize render, with the condition's noise.
analysis::PointTrack PointsOf(const FapTrack& truth, const render::FaceModel& model, const LoopCondition& condition,
                              uint64_t noise_seed);
// The same with the kRenderSize camera made once by the caller (render::Renderer::Create(model,
// {kRenderSize x kRenderSize})), for loops over many tracks.
analysis::PointTrack PointsOf(const FapTrack& truth, const render::FaceModel& model, const render::Renderer& camera,
                              const LoopCondition& condition, uint64_t noise_seed);

// The FAPs Table 2 estimates (the ones with Table 3 numbers it can measure).
bool IsTable2Fap(int fap);
// FAPs the default face moves non-linearly (rotations, the lids sliding over the eyeballs, and
// the lower-lip / tongue FAPs the jaw's rotation carries along).
bool IsNonLinearFap(int fap);

struct FapError {
  int64_t frames = 0;
  double sum_sq = 0, max_abs = 0, truth_max = 0;
  // The fit's Cramer-Rao bound (AnalysisOptions::bound_noise at the condition's noise), summed
  // in squares over the frames that have it.
  int64_t bound_frames = 0;
  double bound_sum_sq = 0;
  double rms() const;
  double bound_rms() const;  // the RMS error no unbiased estimate from these points goes below
};

struct LoopResult {
  LoopCondition condition;
  analysis::Method method = analysis::Method::kFit;
  FapMask estimated;
  std::array<FapError, kNumFaps> per_fap{};
  int64_t frames = 0, not_converged = 0;
};

// The target of a row, when the issue names one for that condition (see README "Analysis"):
//  * noise 0, no rotation: fit within 2 FAP units RMS (non-linear FAPs: 1 % of their largest
//    value, when they moved), table2 within 10 % of the smallest Table 3 std;
//  * noise 1 px, rotation 20 degrees: fit within the smallest Table 3 std / 4 (Table 2 FAPs).
std::optional<double> TargetOf(const LoopResult& r, int fap);

// Runs every case under every condition with both methods.
// `symmetry_stddev`: the fit's prior on left-right differences (AnalysisOptions).
Result<std::vector<LoopResult>> RunClosedLoop(const std::vector<LoopCase>& cases,
                                              const std::vector<LoopCondition>& conditions,
                                              const render::FaceModel& model,
                                              double symmetry_stddev = analysis::kDefaultSymmetryStddev);

// method,points,dims,noise_px,rotation_deg,fap,name,unit,frames,rms,max,truth_max,std_min,std_max,target,meets,crb
// Numbers with 3 decimals; one row per estimated FAP. crb: FapError::bound_rms() for the fit
// with noise ("inf" where the points do not determine the FAP), empty otherwise.
std::string AccuracyCsv(const std::vector<LoopResult>& results);

// Two panels: RMS error over the Table 2 FAPs (relative to their smallest Table 3 std) against
// the noise, per method and input; and each Table 2 FAP's RMS at 1 px with 20 degrees of head
// rotation against its target. Drawn from the CSV text, so the committed SVG follows the CSV.
std::string AccuracySvg(const std::string& accuracy_csv);

// Plausibility of real tracker output: per file, input (3-D / 2-D) and method, each estimated
// FAP's raw range (AnalysisOptions without limits, as `fba analyze --no-clamp` writes it), and
// the output's as `fba analyze` writes it by default (limited to the ranges the synthesis
// profiles allow, synthesis::ProfileFapRange: range, mean, standard deviation over the valid
// frames, and how many values the limit changed), with that range.
struct CorpusRow {
  std::string file, input, method;
  int fap = 0;
  int64_t frames = 0;
  double raw_min = 0, raw_max = 0;       // --no-clamp
  double min = 0, max = 0, mean = 0, stddev = 0;  // the output
  int64_t limited = 0;
  std::optional<double> bound_low, bound_high;
  bool within() const;      // the output inside the range
  bool raw_within() const;  // the raw estimates inside it
};
Result<std::vector<CorpusRow>> AnalyzeCorpus(const std::string& landmarks_dir, const render::FaceModel& model);
// file,input,method,fap,name,frames,raw_min,raw_max,min,max,mean,std,limited,bound_low,bound_high,within
std::string CorpusCsv(const std::vector<CorpusRow>& rows);

}  // namespace fba::bench
