#include "tools/analysis_bench/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "fba/analysis/ibug68.h"
#include "fba/analysis/landmark_csv.h"
#include "fba/analysis/model_fit.h"
#include "fba/analysis/table2.h"
#include "fba/render/deform.h"
#include "fba/render/renderer.h"
#include "synthesis/archetype_data.h"
#include "synthesis/prng.h"
#include "synthesis/profile.h"
#include "synthesis/synthesize.h"
#include "synthesis/timeline.h"
#include "tools/profile_limits.h"
#include "tools/svg_plot.h"

namespace fba::bench {
namespace {

namespace an = fba::analysis;
namespace syn = fba::synthesis;

constexpr double kPi = 3.14159265358979323846;
constexpr double kCaseSeconds = 4.0;
constexpr double kFps = 25;
constexpr uint64_t kRotationStream = 0x726f74;  // "rot"
constexpr uint64_t kNoiseStream = 0x6e6f6973;   // "nois"
constexpr double kRotationKnotSeconds = 0.5;

std::string Fixed(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// Positions of the model's feature points (those on vertices) over a track, 3-D and projected.
struct PosedTrack {
  std::vector<FeaturePointId> points;
  std::vector<std::vector<Vec3>> model_units, pixels;  // [frame][point]
};

PosedTrack PoseTrack(const FapTrack& truth, const render::FaceModel& model, const render::Renderer& camera) {
  PosedTrack out;
  std::vector<uint32_t> vertices;
  for (const auto& [id, vertex] : model.feature_vertices) {
    out.points.push_back(id);
    vertices.push_back(vertex);
  }
  render::PointDeformer deformer(model, vertices);
  std::vector<render::Vec3f> posed;
  for (const FapFrame& frame : truth.frames) {
    deformer.Pose(render::EffectiveFapValues(frame), posed);
    std::vector<Vec3> m, px;
    for (const render::Vec3f& p : posed) {
      m.push_back({p.x, p.y, p.z});
      const auto q = camera.ProjectToPixels(p);
      px.push_back({q ? (*q)[0] : 0, q ? (*q)[1] : 0, 0});
    }
    out.model_units.push_back(std::move(m));
    out.pixels.push_back(std::move(px));
  }
  return out;
}

// Pixels per model unit at the face (the pupils' depth) in a kRenderSize render.
double PixelsPerUnit(const render::FaceModel& model, const render::Renderer& camera) {
  const Vec3 l = *model.feature_points.get({3, 5}), r = *model.feature_points.get({3, 6});
  const render::Vec3f mid{static_cast<float>(0.5 * (l.x + r.x)), static_cast<float>(0.5 * (l.y + r.y)),
                          static_cast<float>(0.5 * (l.z + r.z))};
  const auto a = camera.ProjectToPixels(mid), b = camera.ProjectToPixels(mid + render::Vec3f{0.01f, 0, 0});
  return std::hypot((*b)[0] - (*a)[0], (*b)[1] - (*a)[1]) / 0.01;
}

bool In68(FeaturePointId id) {
  static const std::vector<FeaturePointId> tracked = an::TrackedIbugPoints();
  return std::find(tracked.begin(), tracked.end(), id) != tracked.end();
}

an::PointTrack PointsOf(const PosedTrack& posed, const LoopCondition& c, uint64_t noise_seed, double ppu) {
  an::PointTrack track;
  track.source = c.Name();
  track.dimensions = c.dims;
  track.fps = kFps;
  const bool subset = c.points == "68pt";
  if (subset) {
    track.from_68_points = true;
    track.stand_ins = {{3, 5}, {3, 6}};
  }
  const double sigma = c.dims == 3 ? c.noise_px / ppu : c.noise_px;
  for (size_t f = 0; f < posed.model_units.size(); ++f) {
    an::PointFrame frame;
    frame.frame_number = static_cast<int64_t>(f);
    frame.line = static_cast<int64_t>(f) + 2;
    for (size_t i = 0; i < posed.points.size(); ++i) {
      const FeaturePointId id = posed.points[i];
      const bool pupil = id == FeaturePointId{3, 5} || id == FeaturePointId{3, 6};
      if (subset && !In68(id) && !pupil) continue;
      Vec3 p = c.dims == 3 ? posed.model_units[f][i] : posed.pixels[f][i];
      const uint64_t index = (f * 128 + i) * 3;
      if (sigma > 0) {
        p.x += sigma * syn::RandomGaussian(noise_seed, kNoiseStream, index);
        p.y += sigma * syn::RandomGaussian(noise_seed, kNoiseStream, index + 1);
        if (c.dims == 3) p.z += sigma * syn::RandomGaussian(noise_seed, kNoiseStream, index + 2);
      }
      frame.points.set(id, p);
    }
    track.frames.push_back(std::move(frame));
  }
  return track;
}

uint64_t HashText(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

std::string LoopCondition::Name() const { return points + "-" + std::to_string(dims) + "d"; }

std::vector<LoopCase> DefaultCases() {
  // Archetypes, same-category words (worry, terror: fear; happy: joy; furious, anxious: within
  // 11.25 degrees of anger / fear) and wheel blends (hopeful: anger + joy; critical: disgust +
  // anger; boastful: anger + joy).
  const char* emotions[] = {"joy",   "sadness", "anger",   "fear",    "disgust", "surprise", "worry",
                            "terror", "happy",  "furious", "anxious", "hopeful", "critical", "boastful"};
  std::vector<LoopCase> out;
  for (const char* e : emotions)
    for (const double factor : {1.0, 0.75}) {
      out.push_back({e, factor, 1, false});
      out.push_back({e, factor, 3, true});
    }
  return out;
}

std::vector<LoopCase> CalibrationCases() {
  std::vector<LoopCase> out;
  for (LoopCase c : DefaultCases()) {
    c.seed = c.seed == 1 ? 5 : 7;
    out.push_back(c);
  }
  return out;
}

Result<SymmetrySpread> MeasureSymmetrySpread(const std::vector<LoopCase>& cases) {
  std::map<int, std::pair<double, int64_t>> sums;  // left FAP -> (sum of squares, frames)
  for (const LoopCase& c : cases) {
    FBA_ASSIGN_OR_RETURN(const FapTrack truth, SynthesizeCase(c, 0));
    for (int left = kFirstLowLevelFap; left < kNumFaps; ++left) {
      const auto right = an::detail::RightPartner(left);
      if (!right) continue;
      bool moves = false;
      for (const FapFrame& f : truth.frames) moves = moves || f.value(left) != 0 || f.value(*right) != 0;
      if (!moves) continue;
      auto& [sum, frames] = sums[left];
      for (const FapFrame& f : truth.frames) {
        const double d = static_cast<double>(f.value(left)) - f.value(*right);
        sum += d * d;
        ++frames;
      }
    }
  }
  SymmetrySpread out;
  double sum = 0;
  int64_t frames = 0;
  for (const auto& [left, cell] : sums) {
    out.per_pair.push_back({left, std::sqrt(cell.first / static_cast<double>(cell.second))});
    sum += cell.first;
    frames += cell.second;
  }
  out.pooled = frames ? std::sqrt(sum / static_cast<double>(frames)) : 0.0;
  return out;
}

std::vector<LoopCase> CheckCases() { return {{"surprise", 1.0, 3, true}, {"hopeful", 0.75, 1, false}}; }

std::vector<LoopCondition> CheckConditions() {
  std::vector<LoopCondition> out;
  for (const LoopCondition& c : DefaultConditions())
    if (c.noise_px == 0 || c.noise_px == 1) out.push_back(c);
  return out;
}

std::vector<LoopCondition> DefaultConditions() {
  std::vector<LoopCondition> out;
  for (const char* points : {"model", "68pt"})
    for (int dims : {3, 2})
      for (double rotation : {0.0, 20.0})
        for (double noise : {0.0, 0.5, 1.0, 2.0}) out.push_back({points, dims, noise, rotation});
  return out;
}

Result<FapTrack> SynthesizeCase(const LoopCase& c, double rotation_deg) {
  const syn::ProfileSet profiles;
  const syn::WordTable words;
  syn::EmotionRequest request;
  request.name = c.emotion;
  FBA_ASSIGN_OR_RETURN(const syn::ResolvedEmotion resolved,
                       syn::ResolveEmotion(request, syn::EmotionContext{profiles, words}));
  request.activation = resolved.activation * c.activation_factor;
  const syn::Timeline timeline = syn::SingleEmotionTimeline(request, kCaseSeconds);
  syn::SynthOptions options;
  options.fps = kFps;
  options.seed = c.seed;
  options.blinks = c.blinks;
  FBA_ASSIGN_OR_RETURN(FapTrack track, syn::SynthesizeTimeline(timeline, options));
  if (rotation_deg > 0) {
    // A head that turns as heads do: each angle moves smoothly between random targets in
    // +-rotation_deg, a new target every kRotationKnotSeconds, starting frontal at frame 0.
    const double limit = rotation_deg * kPi / 180;
    const uint64_t seed = c.seed ^ HashText(c.emotion);
    auto target = [&](int axis, uint64_t knot) {
      return knot == 0 ? 0.0 : 2 * syn::RandomUnit(seed, kRotationStream + static_cast<uint64_t>(axis), knot) - 1;
    };
    for (size_t i = 0; i < track.frames.size(); ++i) {
      const double x = static_cast<double>(i) / kFps / kRotationKnotSeconds;
      const auto knot = static_cast<uint64_t>(x);
      const double w = x - static_cast<double>(knot), ease = w * w * (3 - 2 * w);
      for (int k = 0; k < 3; ++k) {
        const double a = target(k, knot), b = target(k, knot + 1);
        const double angle = limit * (a + ease * (b - a));
        track.frames[i].set(48 + k, static_cast<int32_t>(std::lround(angle / FapUnits::kAngleUnit)));
      }
    }
  }
  return track;
}

analysis::PointTrack PointsOf(const FapTrack& truth, const render::FaceModel& model, const LoopCondition& condition,
                              uint64_t noise_seed) {
  render::RenderOptions options;
  options.width = options.height = kRenderSize;
  const auto camera = render::Renderer::Create(model, options);
  return PointsOf(truth, model, *camera, condition, noise_seed);
}

analysis::PointTrack PointsOf(const FapTrack& truth, const render::FaceModel& model, const render::Renderer& camera,
                              const LoopCondition& condition, uint64_t noise_seed) {
  const PosedTrack posed = PoseTrack(truth, model, camera);
  return PointsOf(posed, condition, noise_seed, PixelsPerUnit(model, camera));
}

bool IsTable2Fap(int fap) {
  for (const an::Table2Estimate& e : an::Table2Estimates())
    if (e.fap == fap) return true;
  return false;
}

bool IsNonLinearFap(int fap) {
  switch (fap) {
    case 3: case 5: case 10: case 11: case 14: case 15: case 16: case 18: case 52: case 57: case 58:  // jaw
    case 43: case 44: case 45: case 46: case 47:  // tongue, carried by the jaw
    case 19: case 20: case 21: case 22:           // lids sliding over the eyeballs
    case 23: case 24: case 25: case 26:           // eyeball rotation
    case 48: case 49: case 50:                    // head rotation
      return true;
    default:
      return false;
  }
}

double FapError::rms() const { return frames > 0 ? std::sqrt(sum_sq / static_cast<double>(frames)) : 0.0; }
double FapError::bound_rms() const {
  return bound_frames > 0 ? std::sqrt(bound_sum_sq / static_cast<double>(bound_frames)) : 0.0;
}

std::optional<double> TargetOf(const LoopResult& r, int fap) {
  const LoopCondition& c = r.condition;
  const FapError& e = r.per_fap[static_cast<size_t>(fap - 1)];
  const auto stddev = syn::Table3StddevSpan(fap);
  if (c.noise_px == 0 && c.rotation_deg == 0) {
    if (r.method == an::Method::kFit) return IsNonLinearFap(fap) && e.truth_max > 0 ? std::max(2.0, 0.01 * e.truth_max) : 2.0;
    if (stddev && IsTable2Fap(fap)) return 0.1 * stddev->min;
    return std::nullopt;
  }
  if (c.noise_px == 1 && c.rotation_deg == 20 && r.method == an::Method::kFit && stddev && IsTable2Fap(fap))
    return stddev->min / 4;
  return std::nullopt;
}

Result<std::vector<LoopResult>> RunClosedLoop(const std::vector<LoopCase>& cases,
                                              const std::vector<LoopCondition>& conditions,
                                              const render::FaceModel& model, double symmetry_stddev) {
  render::RenderOptions render_options;
  render_options.width = render_options.height = kRenderSize;
  FBA_ASSIGN_OR_RETURN(const render::Renderer camera, render::Renderer::Create(model, render_options));
  const double ppu = PixelsPerUnit(model, camera);
  std::vector<LoopResult> results;
  for (const LoopCondition& c : conditions)
    for (an::Method m : {an::Method::kFit, an::Method::kTable2}) {
      LoopResult r;
      r.condition = c;
      r.method = m;
      results.push_back(r);
    }
  std::vector<double> rotations;
  for (const LoopCondition& c : conditions)
    if (std::find(rotations.begin(), rotations.end(), c.rotation_deg) == rotations.end()) rotations.push_back(c.rotation_deg);
  for (const LoopCase& lc : cases)
    for (double rotation : rotations) {
      FBA_ASSIGN_OR_RETURN(const FapTrack truth, SynthesizeCase(lc, rotation));
      const PosedTrack posed = PoseTrack(truth, model, camera);
      for (LoopResult& r : results) {
        if (r.condition.rotation_deg != rotation) continue;
        const uint64_t seed = HashText(lc.emotion + "/" + r.condition.Name()) ^ (lc.seed * 0x9e3779b97f4a7c15ull) ^
                              static_cast<uint64_t>(r.condition.noise_px * 1000) ^
                              static_cast<uint64_t>(lc.activation_factor * 100) << 20;
        const an::PointTrack points = PointsOf(posed, r.condition, seed, ppu);
        an::AnalysisOptions options;
        options.method = r.method;
        options.neutral_frame = 0;
        options.model = &model;
        options.symmetry_stddev = symmetry_stddev;
        if (r.method == an::Method::kFit) options.bound_noise = r.condition.dims == 3 ? r.condition.noise_px / ppu : r.condition.noise_px;
        auto result = an::AnalyzeTrack(points, options);
        if (!result.ok())
          return Status(result.status().code(), lc.emotion + " / " + r.condition.Name() + ": " + result.status().message());
        r.estimated = result->estimated;
        for (size_t i = 0; i < truth.frames.size(); ++i) {
          ++r.frames;
          r.not_converged += result->frames[i].converged ? 0 : 1;
          for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
            if (!r.estimated.test(static_cast<size_t>(fap - 1))) continue;
            const double t = truth.frames[i].has(fap) ? truth.frames[i].value(fap) : 0.0;
            const double e = result->values[i][static_cast<size_t>(fap - 1)] - t;
            FapError& s = r.per_fap[static_cast<size_t>(fap - 1)];
            ++s.frames;
            s.sum_sq += e * e;
            s.max_abs = std::max(s.max_abs, std::fabs(e));
            s.truth_max = std::max(s.truth_max, std::fabs(t));
            if (!result->bounds.empty() && result->frames[i].valid) {
              const double b = result->bounds[i][static_cast<size_t>(fap - 1)];
              ++s.bound_frames;
              s.bound_sum_sq += b * b;
            }
          }
        }
      }
    }
  return results;
}

std::string AccuracyCsv(const std::vector<LoopResult>& results) {
  std::string out = "method,points,dims,noise_px,rotation_deg,fap,name,unit,frames,rms,max,truth_max,std_min,std_max,"
                    "target,meets,crb\n";
  for (const LoopResult& r : results)
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!r.estimated.test(static_cast<size_t>(fap - 1))) continue;
      const FapError& e = r.per_fap[static_cast<size_t>(fap - 1)];
      const auto stddev = syn::Table3StddevSpan(fap);
      const auto target = TargetOf(r, fap);
      std::ostringstream row;
      row << an::MethodName(r.method) << ',' << r.condition.points << ',' << r.condition.dims << ','
          << Fixed(r.condition.noise_px) << ',' << Fixed(r.condition.rotation_deg) << ',' << fap << ','
          << Fap(fap).name << ',' << FapUnitName(Fap(fap).unit) << ',' << e.frames << ',' << Fixed(e.rms()) << ','
          << Fixed(e.max_abs) << ',' << Fixed(e.truth_max) << ',' << (stddev ? Fixed(stddev->min) : "") << ','
          << (stddev ? Fixed(stddev->max) : "") << ',' << (target ? Fixed(*target) : "") << ','
          << (target ? (e.rms() <= *target ? "1" : "0") : "") << ','
          << (e.bound_frames == 0 ? "" : std::isfinite(e.bound_rms()) ? Fixed(e.bound_rms()) : "inf") << '\n';
      out += row.str();
    }
  return out;
}

namespace {

std::vector<std::string> SplitComma(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

// The target at 1 px: RMS within a quarter of the Table 3 std.
cli::PlotSeries TargetLine(double x0, double x1) {
  cli::PlotSeries line;
  line.label = "target std / 4";
  line.css_color = "#555";
  line.dashed = true;
  line.x = {x0, x1};
  line.y = {0.25, 0.25};
  return line;
}

}  // namespace

std::string AccuracySvg(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = SplitComma(line);
  auto col = [&](const char* name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const size_t c_method = col("method"), c_points = col("points"), c_dims = col("dims"), c_noise = col("noise_px"),
               c_rot = col("rotation_deg"), c_fap = col("fap"), c_rms = col("rms"), c_std = col("std_min");
  // (series) -> noise -> (sum of rms / std, count)
  std::map<std::string, std::map<double, std::pair<double, int>>> relative;
  std::map<std::string, std::vector<std::pair<double, double>>> per_fap;
  std::vector<std::pair<double, double>> target;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = SplitComma(line);
    if (f.size() != header.size()) continue;
    const int fap = std::stoi(f[c_fap]);
    if (!IsTable2Fap(fap) || f[c_std].empty()) continue;
    const double noise = std::stod(f[c_noise]), rotation = std::stod(f[c_rot]), rms = std::stod(f[c_rms]);
    const double stddev = std::stod(f[c_std]);
    const std::string series = f[c_method] + " " + f[c_points] + "-" + f[c_dims] + "d";
    if (rotation == 20) {
      auto& cell = relative[series][noise];
      cell.first += rms / stddev;
      cell.second += 1;
    }
    if (rotation == 20 && noise == 1) {
      per_fap[series].push_back({static_cast<double>(fap), rms / stddev});
      if (series == "fit model-3d") target.push_back({static_cast<double>(fap), 0.25});
    }
  }
  cli::PlotPanel left;
  left.title = "Closed loop: mean RMS error of the Table 2 FAPs, head rotation +-20 deg";
  left.x_label = "landmark noise sigma, pixels at 512x512";
  left.y_label = "RMS error / smallest Table 3 std";
  // One colour per input (points and dimensions), Table 2 dashed beside the fit.
  std::vector<std::string> inputs;
  auto colour_of = [&](const std::string& series) {
    const std::string input = series.substr(series.find(' ') + 1);
    auto it = std::find(inputs.begin(), inputs.end(), input);
    if (it == inputs.end()) it = inputs.insert(inputs.end(), input);
    return static_cast<int>(it - inputs.begin());
  };
  for (const auto& [series, cells] : relative) {
    cli::PlotSeries s;
    s.label = series;
    s.color = colour_of(series);
    s.dashed = series.rfind("table2", 0) == 0;
    for (const auto& [noise, sum] : cells) {
      s.x.push_back(noise);
      s.y.push_back(sum.first / sum.second);
    }
    left.series.push_back(std::move(s));
  }
  left.series.push_back(TargetLine(0, 2));
  cli::PlotPanel right;
  right.title = "Each Table 2 FAP at 1 px noise, +-20 deg head rotation (squares: table2)";
  right.x_label = "FAP number";
  right.y_label = "RMS error / smallest Table 3 std";
  for (const auto& [series, points] : per_fap) {
    cli::PlotSeries s;
    s.label = series;
    s.color = colour_of(series);
    s.markers_only = series.rfind("table2", 0) == 0;  // the fit as a line through its FAPs
    for (const auto& [x, y] : points) {
      s.x.push_back(x);
      s.y.push_back(y);
    }
    right.series.push_back(std::move(s));
  }
  right.series.push_back(TargetLine(3, 54));
  return cli::RenderSvgPlot({left, right});
}

bool CorpusRow::within() const {
  if (!bound_low || !bound_high) return true;
  return min >= *bound_low && max <= *bound_high;
}

bool CorpusRow::raw_within() const {
  if (!bound_low || !bound_high) return true;
  return raw_min >= *bound_low && raw_max <= *bound_high;
}

Result<std::vector<CorpusRow>> AnalyzeCorpus(const std::string& landmarks_dir, const render::FaceModel& model) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const char* sub : {"openface", "py-feat"}) {
    const fs::path dir = fs::path(landmarks_dir) / sub;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".csv" && e.path().filename() != "neutral_face_coordinates.csv") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) return InvalidArgument(landmarks_dir + ": no landmark CSV files under openface/ or py-feat/");
  const an::FapLimits limits = cli::ProfileFapLimits();
  std::vector<CorpusRow> rows;
  for (const fs::path& path : files) {
    // Each file as it reads by default, and a 3-D file once more from its 2-D landmarks.
    std::vector<an::PointTrack> inputs;
    for (bool two_d : {false, true}) {
      an::LandmarkReadOptions read;
      read.use_2d = two_d;
      FBA_ASSIGN_OR_RETURN(an::PointTrack points, an::ReadLandmarkFile(path.string(), read));
      if (two_d && !inputs.empty() && inputs.front().dimensions == 2) break;
      inputs.push_back(std::move(points));
    }
    for (const an::PointTrack& points : inputs) {
      for (an::Method m : {an::Method::kFit, an::Method::kTable2}) {
        an::AnalysisOptions options;
        options.method = m;
        options.model = &model;
        FBA_ASSIGN_OR_RETURN(const an::AnalysisResult raw, an::AnalyzeTrack(points, options));
        options.fap_limits = limits;
        FBA_ASSIGN_OR_RETURN(const an::AnalysisResult result, an::AnalyzeTrack(points, options));
        for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
          if (!result.estimated.test(static_cast<size_t>(fap - 1))) continue;
          CorpusRow row;
          row.file = path.parent_path().filename().string() + "/" + path.filename().string();
          row.input = std::to_string(points.dimensions) + "d";
          row.method = std::string(an::MethodName(m));
          row.fap = fap;
          row.min = row.raw_min = 1e300;
          row.max = row.raw_max = -1e300;
          double sum = 0, sum_sq = 0;
          for (size_t i = 0; i < result.frames.size(); ++i) {
            if (!result.frames[i].valid) continue;
            const double v = result.track.frames[i].value(fap), r = raw.track.frames[i].value(fap);
            row.min = std::min(row.min, v);
            row.max = std::max(row.max, v);
            row.raw_min = std::min(row.raw_min, r);
            row.raw_max = std::max(row.raw_max, r);
            sum += v;
            sum_sq += v * v;
            ++row.frames;
          }
          if (row.frames == 0) continue;
          row.mean = sum / static_cast<double>(row.frames);
          row.stddev = std::sqrt(std::max(0.0, sum_sq / static_cast<double>(row.frames) - row.mean * row.mean));
          row.limited = result.limited[static_cast<size_t>(fap - 1)].values;
          if (const auto& limit = limits[static_cast<size_t>(fap - 1)]) {
            row.bound_low = limit->low;
            row.bound_high = limit->high;
          }
          rows.push_back(row);
        }
      }
    }
  }
  return rows;
}

std::string CorpusCsv(const std::vector<CorpusRow>& rows) {
  std::string out = "file,input,method,fap,name,frames,raw_min,raw_max,min,max,mean,std,limited,bound_low,bound_high,within\n";
  for (const CorpusRow& r : rows) {
    std::ostringstream row;
    row << r.file << ',' << r.input << ',' << r.method << ',' << r.fap << ',' << Fap(r.fap).name << ',' << r.frames
        << ',' << Fixed(r.raw_min) << ',' << Fixed(r.raw_max) << ',' << Fixed(r.min) << ',' << Fixed(r.max) << ','
        << Fixed(r.mean) << ',' << Fixed(r.stddev) << ',' << r.limited << ','
        << (r.bound_low ? Fixed(*r.bound_low) : "") << ',' << (r.bound_high ? Fixed(*r.bound_high) : "") << ','
        << (r.within() ? 1 : 0) << '\n';
    out += row.str();
  }
  return out;
}

}  // namespace fba::bench
