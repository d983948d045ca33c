#include "fba/analysis/analyze.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fba/analysis/geometry.h"
#include "fba/analysis/ibug68.h"
#include "fba/analysis/model_fit.h"
#include "fba/analysis/table2.h"

namespace fba::analysis {
namespace {

using detail::AlignPoints;
using detail::FaceFrame;
using detail::FromEigen;
using detail::ToEigen;

// Rigid points of the head-pose alignment (analysis.md §2): the eye corners and the nose base,
// or the nose tip where the base is not tracked.
constexpr FeaturePointId kRigidPoints[] = {{3, 7}, {3, 8}, {3, 11}, {3, 12}, {9, 15}};
constexpr FeaturePointId kRigidFallback{9, 3};
// A value this large is not a face but a failed estimate; the frame then holds the last values.
constexpr double kMaxPlausibleValue = 100000;
// Frames of the fit's first pass, which measures the landmark noise.
constexpr size_t kNoiseSampleFrames = 48;

// "file:line: frame N", for messages about one frame.
std::string FrameName(const PointTrack& track, const PointFrame& f) {
  return track.source + ":" + std::to_string(f.line) + ": frame " + std::to_string(f.frame_number);
}
std::string NeutralName(const PointTrack& track, const PointFrame& f) {
  return track.source + ":" + std::to_string(f.line) + ": neutral frame " + std::to_string(f.frame_number);
}

struct Neutral {
  FeaturePointSet points;  // in the track's coordinates
  std::string what;        // names it in errors
  NeutralReport report;
};

Result<Neutral> NeutralFromTrack(const PointTrack& track, std::vector<std::string>& warnings, bool allow_template) {
  Neutral n;
  std::optional<size_t> best;
  size_t valid_frames = 0;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const PointFrame& f = track.frames[i];
    if (!f.valid) continue;
    ++valid_frames;
    if (!best) best = i;
    if (f.neutral_score && (!track.frames[*best].neutral_score || *f.neutral_score > *track.frames[*best].neutral_score))
      best = i;
  }
  if (!best) return InvalidArgument(track.source + ": no frame with landmarks to take as the neutral face");
  const PointFrame& f = track.frames[*best];
  n.points = f.points;
  n.what = NeutralName(track, f);
  n.report.frame_index = *best;
  if (f.neutral_score && track.neutral_evidence_threshold) {
    char score[32];
    std::snprintf(score, sizeof score, "%.3f", *f.neutral_score);
    if (*f.neutral_score >= *track.neutral_evidence_threshold) {
      n.report.evidence = true;
      n.report.rule = "frame " + std::to_string(f.frame_number) + ", the most neutral one by " +
                      track.neutral_evidence_name + " (score " + score + ")";
      return n;
    }
    const std::string none = "no frame of " + track.source + " is neutral by " + track.neutral_evidence_name +
                             " (the best, frame " + std::to_string(f.frame_number) + ", scores " + score + ")";
    const bool template_fits = track.dimensions == 2 && track.from_68_points;
    if (allow_template && template_fits && valid_frames == 1) {
      warnings.push_back(none + "; the track has no other frame, so py-feat's neutral template is the neutral: it is "
                                "a generic face, so the FAPs also hold how this face's proportions differ from it");
      n.points = MapIbug68(PyFeatNeutralTemplate());
      n.what = "py-feat's neutral template";
      n.report.frame_index.reset();
      n.report.rule = "py-feat's neutral template (a single frame, not neutral)";
      n.report.measured_frames = 0;
      return n;
    }
    warnings.push_back(none + "; taking that frame as the neutral, so the FAPs are relative to it (name a neutral with "
                              "--neutral FRAME or --neutral-file FILE" +
                       (template_fits ? std::string(", or take py-feat's generic neutral face with --neutral template")
                                      : std::string()) +
                       ")");
    n.report.rule = "frame " + std::to_string(f.frame_number) + ", the most neutral one by " +
                    track.neutral_evidence_name + " (score " + score + ", below the evidence threshold)";
    return n;
  }
  warnings.push_back(track.source + ": the input carries no evidence of a neutral face; taking the first frame with "
                                    "landmarks (frame " + std::to_string(f.frame_number) +
                     ") as the neutral (name one with --neutral FRAME or --neutral-file FILE)");
  n.report.rule = "frame " + std::to_string(f.frame_number) + ", the first with landmarks (no neutral evidence in the input)";
  return n;
}

// The neutral as the mean of the frames numbered first..last that have landmarks, each aligned to
// the first of them (AlignPoints over the points the track tracks in every frame) so that head
// movement between them does not blur it.
Result<Neutral> NeutralFromFrames(const PointTrack& track, int64_t first, int64_t last) {
  const std::string range = std::to_string(first) + "-" + std::to_string(last);
  if (last < first) return InvalidArgument(track.source + ": neutral frames " + range + ": the last is before the first");
  std::vector<size_t> frames;
  int64_t without_landmarks = 0;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const PointFrame& f = track.frames[i];
    if (f.frame_number < first || f.frame_number > last) continue;
    if (f.valid) frames.push_back(i);
    else ++without_landmarks;
  }
  if (frames.empty())
    return InvalidArgument(track.source + ": no frame numbered " + range + " with landmarks to take as the neutral face");
  const PointFrame& reference = track.frames[frames.front()];
  const std::vector<FeaturePointId> shared = track.common_points();
  Neutral n;
  n.what = track.source + ":" + std::to_string(reference.line) + ": neutral frames " + range;
  std::vector<std::pair<FeaturePointId, Eigen::Vector3d>> sums;
  for (const FeaturePointId id : shared)
    if (reference.points.get(id)) sums.emplace_back(id, Eigen::Vector3d::Zero());
  for (const size_t i : frames) {
    const PointFrame& f = track.frames[i];
    const auto to_reference = detail::AlignPoints(f.points, reference.points, shared, track.dimensions);
    if (!to_reference)
      return InvalidArgument(FrameName(track, f) + ": too few points to align it with neutral frame " +
                             std::to_string(reference.frame_number) + " (3 are needed)");
    for (auto& [id, sum] : sums) sum += to_reference->Apply(detail::ToEigen(*f.points.get(id)));
  }
  for (const auto& [id, sum] : sums) n.points.set(id, detail::FromEigen(sum / static_cast<double>(frames.size())));
  n.report.rule = "frames " + range + " (named): the mean of " + std::to_string(frames.size()) +
                  " frames, each aligned to the first" +
                  (without_landmarks ? " (" + std::to_string(without_landmarks) + " without landmarks left out)" : "");
  n.report.frame_index = frames.front();
  n.report.evidence = true;
  n.report.measured_frames = static_cast<int>(frames.size());
  return n;
}

Result<Neutral> ChooseNeutral(const PointTrack& track, const AnalysisOptions& options, std::vector<std::string>& warnings) {
  if (options.neutral_frame && options.neutral_last_frame)
    return NeutralFromFrames(track, *options.neutral_frame, *options.neutral_last_frame);
  if (options.neutral_frame) {
    for (size_t i = 0; i < track.frames.size(); ++i) {
      const PointFrame& f = track.frames[i];
      if (f.frame_number != *options.neutral_frame) continue;
      if (!f.valid)
        return InvalidArgument(FrameName(track, f) + " has no landmarks (the tracker failed there); it cannot be the neutral");
      Neutral n;
      n.points = f.points;
      n.what = NeutralName(track, f);
      n.report.rule = "frame " + std::to_string(f.frame_number) + " (named)";
      n.report.frame_index = i;
      n.report.evidence = true;
      return n;
    }
    return InvalidArgument(track.source + ": no frame numbered " + std::to_string(*options.neutral_frame) +
                           " to take as the neutral face");
  }
  if (options.neutral_track) {
    const PointTrack& file = *options.neutral_track;
    if (file.dimensions != track.dimensions)
      return InvalidArgument(file.source + ": the neutral file is " + std::to_string(file.dimensions) + "-D but " +
                             track.source + " is " + std::to_string(track.dimensions) + "-D");
    std::vector<std::string> ignored;
    FBA_ASSIGN_OR_RETURN(Neutral n, NeutralFromTrack(file, ignored, false));
    n.report.rule = n.report.rule + " of the neutral file " + file.source;
    n.report.frame_index.reset();
    n.report.evidence = true;
    return n;
  }
  if (options.neutral_template) {
    if (track.dimensions != 2 || !track.from_68_points)
      return InvalidArgument(track.source + ": py-feat's neutral template is a 2-D 68-point face; it serves 2-D "
                                            "68-point tracks only");
    Neutral n;
    n.points = MapIbug68(PyFeatNeutralTemplate());
    n.what = "py-feat's neutral template";
    n.report.rule = "py-feat's neutral template (asked for): a generic face, so the FAPs also hold how this face's "
                    "proportions differ from it";
    n.report.evidence = true;
    n.report.measured_frames = 0;
    return n;
  }
  return NeutralFromTrack(track, warnings, true);
}

// The points a method may measure with: tracked in the neutral, not stand-ins.
std::vector<FeaturePointId> TrackedPoints(const PointTrack& track, const FeaturePointSet& neutral) {
  std::vector<FeaturePointId> out;
  for (FeaturePointId id : AllFeaturePoints())
    if (neutral.get(id) && !track.is_stand_in(id)) out.push_back(id);
  return out;
}

std::vector<FeaturePointId> RigidPoints(const FeaturePointSet& neutral, const std::vector<FeaturePointId>& tracked) {
  std::vector<FeaturePointId> out;
  for (FeaturePointId id : kRigidPoints)
    if (neutral.get(id) && std::find(tracked.begin(), tracked.end(), id) != tracked.end()) out.push_back(id);
  if (std::find(out.begin(), out.end(), FeaturePointId{9, 15}) == out.end() && neutral.get(kRigidFallback))
    out.push_back(kRigidFallback);
  return out;
}

bool Has(const std::vector<FeaturePointId>& points, FeaturePointId id) {
  return std::find(points.begin(), points.end(), id) != points.end();
}

const Table2Feature* FeatureByNumber(int number) {
  for (const Table2Feature& f : Table2Features())
    if (f.number == number) return &f;
  return nullptr;
}

bool FeatureTracked(int number, const std::vector<FeaturePointId>& tracked) {
  const Table2Feature* f = FeatureByNumber(number);
  return f && Has(tracked, f->a) && Has(tracked, f->b);
}

// The Table 2 rules that apply: per FAP its primary rule, or the fallback where the primary
// feature is not tracked.
std::vector<Table2Estimate> Table2Rules(const std::vector<FeaturePointId>& tracked) {
  std::vector<Table2Estimate> out;
  for (const Table2Estimate& e : Table2Estimates()) {
    if (!FeatureTracked(e.feature, tracked)) continue;
    if (e.fallback) {
      bool primary = false;
      for (const Table2Estimate& p : Table2Estimates())
        if (p.fap == e.fap && !p.fallback && FeatureTracked(p.feature, tracked)) primary = true;
      if (primary) continue;
    }
    out.push_back(e);
  }
  return out;
}

double Distance(const Vec3& a, const Vec3& b, int dims) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = dims == 2 ? 0.0 : a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Table 2 for one frame (points in the face frame). Returns false when the frame cannot be
// aligned to the neutral.
bool Table2Frame(const FeaturePointSet& frame, const FeaturePointSet& neutral, const FapUnits& units,
                 const std::vector<FeaturePointId>& rigid, const std::vector<Table2Estimate>& rules, int dims,
                 std::array<double, kNumFaps>& values, double& residual) {
  const auto align = AlignPoints(frame, neutral, rigid, dims);
  if (!align) return false;
  auto aligned = [&](FeaturePointId id) -> std::optional<Vec3> {
    const auto p = frame.get(id);
    if (!p) return std::nullopt;
    return FromEigen(align->Apply(ToEigen(*p)));
  };
  std::array<std::optional<double>, 16> feature{};
  for (const Table2Feature& f : Table2Features()) {
    const auto a = aligned(f.a), b = aligned(f.b), na = neutral.get(f.a), nb = neutral.get(f.b);
    if (!a || !b || !na || !nb) continue;
    const double d = Distance(*a, *b, dims), dn = Distance(*na, *nb, dims);
    feature[static_cast<size_t>(f.number)] = (f.grows ? d - dn : dn - d) / units.of(f.unit);
  }
  for (const Table2Estimate& e : rules)
    if (const auto f = feature[static_cast<size_t>(e.feature)]) values[static_cast<size_t>(e.fap - 1)] = e.factor * *f;
  // Head rotation: the alignment maps the frame onto the neutral, so the head turned by its inverse.
  const detail::HeadAngles angles = detail::AnglesOf(align->rotation.transpose());
  const double head[3] = {angles.pitch, angles.yaw, angles.roll};
  for (int k = dims == 2 ? 2 : 0; k < 3; ++k) {
    const int fap = 48 + k;
    values[static_cast<size_t>(fap - 1)] = head[k] / (FapUnits::kAngleUnit * Fap(fap).sign);
  }
  double sum = 0;
  int count = 0;
  for (FeaturePointId id : rigid) {
    const auto a = aligned(id), n = neutral.get(id);
    if (!a || !n) continue;
    sum += std::pow(Distance(*a, *n, dims), 2);
    ++count;
  }
  residual = count ? std::sqrt(sum / count) / units.es : 0;
  return true;
}

FapMask Table2Mask(const std::vector<FeaturePointId>& tracked, int dims) {
  FapMask mask;
  for (const Table2Estimate& e : Table2Rules(tracked)) mask.set(static_cast<size_t>(e.fap - 1));
  for (int fap = dims == 2 ? 50 : 48; fap <= 50; ++fap) mask.set(static_cast<size_t>(fap - 1));
  return mask;
}

// Gaussian smoothing over the valid frames of each estimated FAP.
void Smooth(std::vector<std::array<double, kNumFaps>>& values, const std::vector<FrameEstimate>& frames,
            const FapMask& mask, double sigma_frames) {
  if (!(sigma_frames > 0)) return;
  const auto radius = static_cast<ptrdiff_t>(std::ceil(3 * sigma_frames));
  const std::vector<std::array<double, kNumFaps>> source = values;
  const auto n = static_cast<ptrdiff_t>(values.size());
  for (ptrdiff_t i = 0; i < n; ++i) {
    if (!frames[static_cast<size_t>(i)].valid) continue;
    std::array<double, kNumFaps> sum{};
    double weight = 0;
    for (ptrdiff_t j = std::max<ptrdiff_t>(0, i - radius); j <= std::min(n - 1, i + radius); ++j) {
      if (!frames[static_cast<size_t>(j)].valid) continue;
      const double w = std::exp(-0.5 * std::pow(static_cast<double>(j - i) / sigma_frames, 2));
      for (size_t k = 0; k < static_cast<size_t>(kNumFaps); ++k) sum[k] += w * source[static_cast<size_t>(j)][k];
      weight += w;
    }
    for (size_t k = 0; k < static_cast<size_t>(kNumFaps); ++k)
      if (mask.test(k)) values[static_cast<size_t>(i)][k] = sum[k] / weight;
  }
}

int32_t RoundValue(double v, const std::optional<FapLimit>& limit) {
  if (!std::isfinite(v)) return 0;  // never reached: estimates are checked before they are kept
  double r = std::round(v);
  // A limited value rounds to the nearest integer inside its limit (a limit of +-105.3 writes 105).
  if (limit && std::ceil(limit->low) <= std::floor(limit->high))
    r = std::clamp(r, std::ceil(limit->low), std::floor(limit->high));
  return static_cast<int32_t>(std::clamp(r, static_cast<double>(std::numeric_limits<int32_t>::min()),
                                         static_cast<double>(std::numeric_limits<int32_t>::max())));
}

// Sets the estimates beyond their FAP's limit to it and counts them.
void ApplyLimits(const FapLimits& limits, const FapMask& estimated, std::array<double, kNumFaps>& values,
                 std::array<LimitedFap, kNumFaps>& limited) {
  for (size_t k = 0; k < static_cast<size_t>(kNumFaps); ++k) {
    const std::optional<FapLimit>& limit = limits[k];
    if (!limit || !estimated.test(k)) continue;
    double& v = values[k];
    if (v >= limit->low && v <= limit->high) continue;
    LimitedFap& l = limited[k];
    l.raw_min = l.values == 0 ? v : std::min(l.raw_min, v);
    l.raw_max = l.values == 0 ? v : std::max(l.raw_max, v);
    ++l.values;
    v = std::clamp(v, limit->low, limit->high);
  }
}

}  // namespace

std::string_view MethodName(Method method) { return method == Method::kTable2 ? "table2" : "fit"; }

FapMask EstimableFaps(Method method, const std::vector<FeaturePointId>& tracked, int dims,
                      const render::FaceModel& model) {
  if (method == Method::kTable2) return Table2Mask(tracked, dims);
  return detail::FitEstimable(model, tracked, dims);
}

Result<AnalysisResult> AnalyzeTrack(const PointTrack& track, const AnalysisOptions& options) {
  if (track.dimensions != 2 && track.dimensions != 3)
    return InvalidArgument(track.source + ": points must be 2-D or 3-D");
  if (options.fps < 0 || options.fps > 1000) return InvalidArgument("frame rate must be in (0, 1000]");
  if (!(options.smooth_seconds >= 0) || options.smooth_seconds > 60)
    return InvalidArgument("smoothing must be 0..60 seconds");
  if (!(options.bound_noise >= 0) || !std::isfinite(options.bound_noise))
    return InvalidArgument("the noise of the bound must be a finite number >= 0");
  if (!(options.symmetry_stddev >= 0) || !std::isfinite(options.symmetry_stddev))
    return InvalidArgument("the scale of the symmetry prior must be a finite number >= 0 (0: none)");
  for (int fap = 1; fap <= kNumFaps; ++fap)
    if (const auto& limit = options.fap_limits[static_cast<size_t>(fap - 1)];
        limit && !(std::isfinite(limit->low) && std::isfinite(limit->high) && limit->low <= limit->high))
      return InvalidArgument("the limit of FAP " + std::to_string(fap) + " must be finite numbers low <= high");
  const render::FaceModel default_model = options.model ? render::FaceModel{} : render::DefaultFace();
  const render::FaceModel& model = options.model ? *options.model : default_model;

  AnalysisResult result;
  result.dimensions = track.dimensions;
  result.warnings = track.warnings;
  FBA_ASSIGN_OR_RETURN(const Neutral neutral, ChooseNeutral(track, options, result.warnings));
  result.neutral = neutral.report;
  const int dims = track.dimensions;
  const std::vector<FeaturePointId> tracked = TrackedPoints(track, neutral.points);

  // The face's upright frame, then turned onto the face model so that the model defines it.
  FBA_ASSIGN_OR_RETURN(FaceFrame frame, detail::FaceFrameOf(neutral.points, dims, neutral.what, result.warnings));
  detail::AlignFaceFrame(frame, neutral.points, model.feature_points, tracked);
  const FeaturePointSet neutral_face = frame.Apply(neutral.points);
  const auto units = ComputeFapUnits(neutral_face);
  if (!units.ok()) return InvalidArgument(neutral.what + ": " + units.status().message());
  result.units = *units;

  const std::vector<FeaturePointId> rigid = RigidPoints(neutral_face, tracked);
  std::optional<detail::ModelFit> fit;
  std::vector<Table2Estimate> rules;
  if (options.method == Method::kFit) {
    auto created = detail::ModelFit::Create(model, neutral_face, result.units, tracked, dims);
    if (!created.ok()) return InvalidArgument(track.source + ": " + created.status().message());
    fit.emplace(std::move(created).value());
    result.estimated = fit->estimated();
    // A first pass over a sample of the frames measures the landmark noise (the residual
    // variance of an almost unregularised fit), which weighs the prior of the real pass.
    std::vector<double> variances;
    std::vector<size_t> valid;
    for (size_t i = 0; i < track.frames.size(); ++i)
      if (track.frames[i].valid) valid.push_back(i);
    const size_t samples = std::min<size_t>(valid.size(), kNoiseSampleFrames);
    fit->SampleSymmetry();
    for (size_t k = 0; k < samples; ++k) {
      const detail::FitFrame r = fit->Fit(frame.Apply(track.frames[valid[k * valid.size() / samples]].points));
      if (r.noise_variance >= 0) variances.push_back(r.noise_variance);
    }
    if (!variances.empty()) {
      std::nth_element(variances.begin(), variances.begin() + static_cast<ptrdiff_t>(variances.size() / 2), variances.end());
      fit->SetNoise(std::sqrt(variances[variances.size() / 2]));
    }
    fit->SetSymmetryFloor(options.symmetry_stddev);
    fit->Restart();
    fit->SetBoundNoise(options.bound_noise);
  } else {
    if (rigid.size() < 3)
      return InvalidArgument(track.source + ": the head-pose alignment needs 3 of the rigid points 3.7, 3.8, 3.11, "
                                            "3.12, 9.15 (or 9.3); found " + std::to_string(rigid.size()));
    rules = Table2Rules(tracked);
    result.estimated = Table2Mask(tracked, dims);
  }
  if (dims == 2)
    result.notes.push_back("2-D points: distances that depend on depth (the jaw seen from the front, brows against the "
                           "eye corners under head pitch) are approximations" +
                           std::string(options.method == Method::kFit ? "; the fit lends the face model's depth" : ""));

  // Frame rate.
  double fps = options.fps;
  if (fps == 0) {
    if (track.fps > kMaxStreamFps) {
      char rate[32];
      std::snprintf(rate, sizeof rate, "%g", track.fps);
      result.warnings.push_back(track.source + ": the timestamps imply " + rate +
                                " frames/s, more than an MPEG-4 FAP stream can carry (255.94 at most); the track is "
                                "written at 25 frames/s (give --fps to set the rate)");
      fps = kDefaultFps;
    } else if (track.fps > 0) {
      fps = track.fps;
    } else {
      fps = kDefaultFps;
      result.notes.push_back("the input gives no timestamps: frames are written at 25 frames/s (--fps to change)");
    }
  }

  std::array<double, kNumFaps> held{};
  int64_t failed = 0, not_converged = 0;
  for (const PointFrame& f : track.frames) {
    FrameEstimate estimate;
    estimate.confidence = f.confidence;
    std::array<double, kNumFaps> values = held;
    std::array<double, kNumFaps> bound{};
    if (f.valid) {
      const FeaturePointSet points = frame.Apply(f.points);
      bool ok = false;
      if (fit) {
        const detail::FitFrame r = fit->Fit(points);
        estimate.converged = r.converged;
        estimate.residual = r.residual;
        ok = r.converged || r.residual > 0;
        bound = r.bound;
        if (ok)
          for (size_t k = 0; k < static_cast<size_t>(kNumFaps); ++k)
            if (result.estimated.test(k)) values[k] = r.values[k];
      } else {
        ok = Table2Frame(points, neutral_face, result.units, rigid, rules, dims, values, estimate.residual);
      }
      for (size_t k = 0; k < static_cast<size_t>(kNumFaps) && ok; ++k)
        if (!(std::fabs(values[k]) <= kMaxPlausibleValue)) ok = false;
      if (!ok) {
        values = held;
        ++failed;
        if (fit) fit->Restart();
      } else {
        estimate.valid = true;
        if (!estimate.converged) ++not_converged;
        // A unidirectional FAP (Table C-1, e.g. open_jaw) has no negative values for a player.
        for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
          double& v = values[static_cast<size_t>(fap - 1)];
          if (!Fap(fap).bidirectional) v = std::max(v, 0.0);
        }
        ApplyLimits(options.fap_limits, result.estimated, values, result.limited);
      }
    }
    held = values;
    result.values.push_back(values);
    result.frames.push_back(estimate);
    if (fit && options.bound_noise > 0) result.bounds.push_back(estimate.valid ? bound : std::array<double, kNumFaps>{});
  }
  if (track.invalid_rows > 0)
    result.notes.push_back(std::to_string(track.invalid_rows) + " frames without landmarks hold the previous values");
  if (failed > 0)
    result.warnings.push_back(track.source + ": " + std::to_string(failed) +
                              " frames could not be estimated (too few points or a failed fit); they hold the previous "
                              "values");
  if (not_converged > 0)
    result.warnings.push_back(track.source + ": the fit did not meet its tolerance on " + std::to_string(not_converged) +
                              " frames (their estimates are the last iterate)");
  Smooth(result.values, result.frames, result.estimated, options.smooth_seconds * fps);

  result.track.name = options.track_name;
  result.track.fps = fps;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    FapFrame out;
    out.frame_number = track.frames[i].frame_number;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
      if (result.estimated.test(static_cast<size_t>(fap - 1)))
        out.set(fap, RoundValue(result.values[i][static_cast<size_t>(fap - 1)],
                                options.fap_limits[static_cast<size_t>(fap - 1)]));
    result.track.frames.push_back(out);
  }
  return result;
}

}  // namespace fba::analysis
