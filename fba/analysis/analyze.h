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

struct AnalysisOptions {
  Method method = Method::kFit;
  // Neutral reference, in order of preference:
  std::optional<int64_t> neutral_frame;       // the frame with this number (as the input numbers it)
  const PointTrack* neutral_track = nullptr;  // a separate neutral recording (its most neutral frame)
  bool neutral_template = false;              // py-feat's template (2-D 68-point tracks only)
  // Frame rate of the output; 0 takes the input's (timestamps), else kDefaultFps.
  double fps = 0;
  // Temporal smoothing: a Gaussian of this standard deviation in seconds over the valid frames'
  // estimates; 0 = off (the default).
  double smooth_seconds = 0;
  // The face model of the fit; nullptr = the built-in default face.
  const render::FaceModel* model = nullptr;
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
};

struct AnalysisResult {
  FapTrack track;                    // rounded values, mask = estimated
  FapMask estimated;                 // the FAPs the method measured (head rotation included)
  std::vector<std::array<double, kNumFaps>> values;  // unrounded estimates per frame, [n - 1]
  std::vector<FrameEstimate> frames;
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
