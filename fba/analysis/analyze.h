// Feature-point tracks to FAP tracks (analysis.md): the public entry point of fba_analysis.
//
//   auto points = fba::analysis::ReadLandmarkFile("face.csv", {});       // landmark_csv.h
//   fba::analysis::AnalysisOptions options;                              // --method fit
//   auto result = fba::analysis::AnalyzeTrack(*points, options);
//   // result->track: the FAP track; result->frames[i]: validity, confidence, residual;
//   // result->estimated: which FAPs were measured (leave the others out of a profile match).
//
// Steps: a neutral reference (a named frame, a separate file, the track's most neutral frame,
// or py-feat's template), the face's upright frame and FAP units from it, then per frame either
//  * kTable2: the seed's fifteen distances after a similarity alignment of the rigid points
//    (eye corners and nose base, Eigen::umeyama) to the neutral; head pitch/yaw/roll from that
//    alignment (2-D input: roll only);
//  * kFit: a regularised least-squares fit (Gauss-Newton with the Jacobian of the neutral pose)
//    of head pose and every low-level FAP the tracked points observe, against a face model's
//    rig. Exact on the model's own points; the jaw and eyeball rotations and the lids sliding
//    over the eyeballs are posed by the model itself, so they are not linearised away.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fba/analysis/point_track.h"
#include "fba/fap_track.h"
#include "fba/render/face_model.h"
#include "fba/status.h"

namespace fba::analysis {

enum class Method { kTable2, kFit };
std::string_view MethodName(Method method);  // "table2", "fit"

// The frame rate written when the input gives none, and the highest an MPEG-4 FAP stream can
// carry (frame_rate 255 + 15/16).
inline constexpr double kDefaultFps = 25.0;
inline constexpr double kMaxStreamFps = 255.0 + 15.0 / 16.0;

// kFit: a Gaussian prior on the difference of every coupled pair of FAPs, N(0, s^2): left and
// right (stretch_l / stretch_r_cornerlip, close_t_l / close_t_r_eyelid, ...; MPEG-4's sign
// conventions make a mirror-symmetric movement equal values) and the inner and outer lip
// contour (stretch_l_cornerlip / stretch_l_cornerlip_o, 4 / 51, ...; lips of even thickness
// move both alike). Weighed against the points like the fit's N(0, 300^2) prior on each value,
// by (landmark noise / s)^2, so exact points are still fitted exactly. Where the two agree
// their evidence is pooled (each FAP gets close to half the noise variance of its own point).
// Each pair's s is measured on the track, as the noise is: the RMS difference of the first
// pass's (unregularised) estimates less the part the noise explains, so a face the points show
// asymmetric (a one-sided smile) keeps its asymmetry; and s is never below
// kDefaultSymmetryStddev, the synthesis' RMS left-right difference on calibration cases the
// benchmark does not evaluate (fba-analysis-bench --calibrate; README "Method").
inline constexpr double kDefaultSymmetryStddev = 7.7;

// A limit on one FAP's output values, FAP units, low <= high.
struct FapLimit {
  double low = 0;
  double high = 0;
};
using FapLimits = std::array<std::optional<FapLimit>, kNumFaps>;  // [fap - 1]; nullopt = no limit

// What the limits did to one FAP: how many frames' estimates lay beyond its limit (set to the
// limit), and the raw estimates' extremes over those frames.
struct LimitedFap {
  int64_t values = 0;
  double raw_min = 0, raw_max = 0;
};

struct AnalysisOptions {
  Method method = Method::kFit;
  // Neutral reference, in order of preference:
  std::optional<int64_t> neutral_frame;       // the frame with this number (as the input numbers it)
  // With neutral_frame: the frames numbered neutral_frame..neutral_last_frame (those with
  // landmarks), each aligned to the first by a similarity over the points they share and
  // averaged: n frames of landmark noise weigh 1/n in every estimate instead of 1.
  std::optional<int64_t> neutral_last_frame;
  const PointTrack* neutral_track = nullptr;  // a separate neutral recording (its most neutral frame)
  bool neutral_template = false;              // py-feat's template (2-D 68-point tracks only)
  // Frame rate of the output; 0 takes the input's (timestamps), else kDefaultFps.
  double fps = 0;
  // Temporal smoothing: a Gaussian of this standard deviation in seconds over the valid frames'
  // estimates; 0 = off (the default).
  double smooth_seconds = 0;
  // The face model of the fit; nullptr = the built-in default face.
  const render::FaceModel* model = nullptr;
  // kFit: also report, per frame, the Cramer-Rao lower bound of each fitted FAP's standard
  // deviation for landmark noise of this standard deviation per coordinate (in the input's
  // units; pixels for 2-D): no unbiased estimate from these points can do better (head pose a
  // nuisance, no prior). 0 = not computed.
  double bound_noise = 0;
  // kFit: the least scale of the prior on left-right differences (kDefaultSymmetryStddev), FAP
  // units; 0 = no such prior (each side measured from its own points only).
  double symmetry_stddev = kDefaultSymmetryStddev;
  // Limits on the output values, both methods: an estimate beyond its FAP's limit is set to it
  // (the rounded track stays inside too) and counted in AnalysisResult::limited; smoothing comes
  // after. None by default (the library reports what the points say); `fba analyze` fills them
  // with the ranges the synthesis profiles allow (synthesis/profile.h ProfileFapRange) unless
  // --no-clamp.
  FapLimits fap_limits{};
  std::string track_name = "fba_analyze";
};

struct FrameEstimate {
  bool valid = false;                // the frame had landmarks; otherwise it holds the last values
  std::optional<double> confidence;  // the tracker's own confidence, where the input has one
  // RMS distance between the tracked points and their estimate (the fitted model, or for
  // table2 the aligned neutral's rigid points), in ES units (pupil distance / 1024).
  double residual = 0;
  bool converged = true;             // kFit: the iteration met its tolerance
};

struct NeutralReport {
  std::string rule;                  // one line: which neutral and why
  std::optional<size_t> frame_index; // index into the track's frames, when it is one of them
  bool evidence = false;             // the input showed the chosen frame to be neutral
  // How many tracked frames the neutral points come from: 1 (one frame, its landmark noise in
  // every estimate alike), n (the mean of n frames), 0 (py-feat's template: no landmark noise).
  int measured_frames = 1;
};

struct AnalysisResult {
  FapTrack track;                    // rounded values, mask = estimated
  FapMask estimated;                 // the FAPs the method measured (head rotation included)
  std::vector<std::array<double, kNumFaps>> values;  // unrounded estimates per frame, [n - 1]
                                                     // (after AnalysisOptions::fap_limits)
  std::array<LimitedFap, kNumFaps> limited{};       // [n - 1]: what fap_limits changed
  std::vector<FrameEstimate> frames;
  // With AnalysisOptions::bound_noise > 0: per frame the bound of each estimated FAP, subject FAP
  // units [n - 1] (infinite where the points do not determine it; 0 on frames not fitted).
  std::vector<std::array<double, kNumFaps>> bounds;
  NeutralReport neutral;
  FapUnits units;                    // of the neutral face, in the input's units
  int dimensions = 3;
  std::vector<std::string> warnings;  // one line each
  std::vector<std::string> notes;     // one line each: decisions worth knowing (not problems)
};

Result<AnalysisResult> AnalyzeTrack(const PointTrack& track, const AnalysisOptions& options);

// The FAPs a method estimates from a set of tracked points (what `fba analyze --list-faps`
// prints): for kTable2 those whose Table 2 distances are tracked, for kFit those whose feature
// point is tracked and which the model's rig moves observably (in 2-D, not along z).
FapMask EstimableFaps(Method method, const std::vector<FeaturePointId>& tracked, int dims,
                      const render::FaceModel& model);

}  // namespace fba::analysis
