#include "tools/recognition_bench.h"

#include <time.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fba/analysis/analyze.h"
#include "fba/fap_file.h"
#include "fba/fap_table.h"
#include "fba/render/face_model.h"
#include "fba/render/renderer.h"
#include "synthesis/prng.h"
#include "synthesis/recognize.h"
#include "synthesis/synthesize.h"
#include "tools/analysis_bench/closed_loop.h"
#include "tools/profile_limits.h"
#include "tools/recognition_corpus.h"
#include "tools/svg_plot.h"
#include "tools/text_format.h"

namespace fba::bench {
namespace {

using cli::FormatFixed;

namespace syn = fba::synthesis;

// The closed-loop track: neutral, a 0.4 s onset from 0.6 s, a 1.2 s apex, a 0.4 s offset, neutral
// again until 3 s (75 frames at 25 fps: 15 neutral, 31 apex, 9 neutral, the rest on the ramps).
constexpr double kKeyTime = 0.6, kRamp = 0.4, kApex = 1.2, kTrackSeconds = 3.0, kFps = 25;
static_assert(kLeadInFrames == static_cast<int>(kKeyTime * kFps), "the neutral lead-in is the frames before the onset");
constexpr std::array<double, 6> kScaledActivations = {2, 3, 4, 5, 6, 7};
// Candidate thresholds of the calibration table: a 1-2-5 series.
constexpr std::array<double, 10> kThresholds = {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 0.9};
constexpr uint64_t kNoiseStream = 0x6e6f697365ULL;  // "noise"

double ThreadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string Quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

struct Item {
  std::string name;   // "anger", "anger@2", "worried"
  std::string group;  // "archetype", "archetype-scaled", "word-category", "word-blend"
  syn::WordCategories truth;
  double activation = 0;
  syn::EmotionRequest request;
};

std::vector<Item> ClosedLoopItems(const syn::WordTable& words, syn::AngleSet angles) {
  std::vector<Item> items;
  for (int a = 1; a <= syn::kNumArchetypes; ++a) {
    Item item;
    item.name = std::string(ExpressionName(a));
    item.group = "archetype";
    item.truth = {a, 0};
    item.activation = syn::ArchetypeActivation(a);
    item.request.name = item.name;
    items.push_back(item);
  }
  for (int a = 1; a <= syn::kNumArchetypes; ++a)
    for (double activation : kScaledActivations) {
      Item item;
      item.name = std::string(ExpressionName(a)) + "@" + FormatFixed(activation, 0);
      item.group = "archetype-scaled";
      item.truth = {a, 0};
      item.activation = activation;
      item.request.name = std::string(ExpressionName(a));
      item.request.activation = activation;
      items.push_back(item);
    }
  // Every word with a published activation that is not an archetype's own name.
  for (const syn::EmotionWord& word : words.all()) {
    if (!word.activation || ExpressionByName(word.word)) continue;
    const syn::WordCategories truth = syn::CategoriesOf(word, angles);
    if (!truth.primary) continue;
    Item item;
    item.name = word.word;
    item.group = truth.secondary ? "word-blend" : "word-category";
    item.truth = truth;
    item.activation = *word.activation;
    item.request.name = word.word;
    items.push_back(item);
  }
  return items;
}

// The FAPs the closed loop measures: the FAPs of Table 3 (the default profiles), which are exactly
// the FAPs Table 2's features estimate.
FapMask MeasuredFaps() {
  FapMask mask;
  for (int a = 1; a <= syn::kNumArchetypes; ++a)
    for (const syn::FapRange& range : syn::DefaultProfile(a).ranges) mask.set(static_cast<size_t>(range.fap - 1));
  return mask;
}

double PixelsOf(const FapUnitPixels& px, FapUnit unit) {
  switch (unit) {
    case FapUnit::kIRISD: return px.irisd;
    case FapUnit::kES: return px.es;
    case FapUnit::kENS: return px.ens;
    case FapUnit::kMNS: return px.mns;
    case FapUnit::kMW: return px.mw;
    default: return 0;
  }
}

// How landmark noise reaches the FAPs when they are measured as the seed's Table 2 does
// (analysis.md §1): each feature f1..f14 is one distance between two landmarks, so it carries
// sqrt(2) sigma pixels of noise, and the split features share theirs: both lids of an eye are
// -f/2 of the eye's opening, the four lip-corner stretches f14/2 of the mouth's width. (f15 only
// checks f1/f2.) Once the feature-point analysis exists, the closed loop goes through real feature
// points instead and this model retires.
struct NoiseShare {
  int fap;
  int feature;    // 1..14: FAPs of one feature share one noise draw
  double factor;  // FAP noise = factor x feature noise
};
constexpr NoiseShare kTable2Noise[] = {
    {37, 1, 1},    {38, 2, 1},    {4, 3, 1},     {5, 4, 1},    {31, 5, 1},   {32, 6, 1},  {35, 7, 1},
    {36, 8, 1},    {33, 9, 1},    {34, 10, 1},   {3, 11, 1},   {19, 12, -0.5}, {21, 12, -0.5},
    {20, 13, -0.5}, {22, 13, -0.5}, {6, 14, 0.5}, {7, 14, 0.5}, {53, 14, 0.5}, {54, 14, 0.5},
};

enum class Phase { kNeutral, kRamp, kApex };

struct Outcome {
  int top = 0, label = 0;
  double belief = 0, activation = 0;
};

// Everything measured at one noise level on one set of seeds.
struct Tally {
  std::array<std::array<size_t, syn::kNumArchetypes + 1>, syn::kNumArchetypes + 1> confusion{};  // [true][label]
  std::map<std::string, size_t> apex, right, top_right;      // per group (top: the argmax, before the threshold)
  std::map<std::string, std::vector<double>> errors;         // per group: |activation error| on right frames
  std::map<std::string, std::array<size_t, 2>> word_counts;  // word -> apex frames, right
  std::map<std::string, std::vector<double>> word_errors;
  size_t neutral = 0, neutral_none = 0;
  // For the threshold table: (right top?, belief) of apex frames; beliefs of neutral frames.
  std::vector<std::pair<bool, double>> apex_outcomes;
  std::map<std::string, std::vector<std::pair<bool, double>>> group_outcomes;  // the same, per group
  std::vector<double> neutral_beliefs;

  // Rates at another threshold than the recognizer's: apex frames of the groups whose top
  // archetype is right and passes t; neutral frames whose best belief is below t.
  double RightAt(double t, std::initializer_list<const char*> groups) const {
    size_t right = 0, all = 0;
    for (const char* g : groups) {
      const auto it = group_outcomes.find(g);
      if (it == group_outcomes.end()) continue;
      for (const auto& [ok, b] : it->second) right += ok && b >= t, ++all;
    }
    return all ? static_cast<double>(right) / static_cast<double>(all) : 0;
  }
  double NoneAt(double t) const {
    size_t none = 0;
    for (double b : neutral_beliefs) none += b < t;
    return neutral_beliefs.empty() ? 0 : static_cast<double>(none) / static_cast<double>(neutral_beliefs.size());
  }
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double Rate(size_t part, size_t whole) { return whole ? static_cast<double>(part) / static_cast<double>(whole) : 0; }

bool IsRight(const syn::WordCategories& truth, int label) {
  return label != syn::kNone && (label == truth.primary || label == truth.secondary);
}

// How a synthesised track reaches the recognizer (RecognitionBenchOptions::paths).
struct ClosedLoop {
  LoopPath path = LoopPath::kFapUnits;
  const render::FaceModel* model = nullptr;  // kPoints: the face the points are posed on and fitted to
  const render::Renderer* camera = nullptr;  // kPoints: its 512 x 512 framing camera
  std::vector<Item> items;
  FapMask measured;
  // FAP units of noise per pixel of landmark noise, by FAP, and the Table 2 feature it comes from.
  std::array<double, kNumFaps> sigma_per_px{};
  std::array<int, kNumFaps> feature{};
  int neutral_frames = 1;  // kPoints: frames averaged into the analysis' neutral (not scored)
  double recognise_seconds = 0, analysis_seconds = 0;
  size_t recognised_frames = 0, analysed_frames = 0;
};

// kFapUnits: the frames carry the FAPs Table 2 measures with the noise model of kTable2Noise.
FapTrack WithFapUnitNoise(const ClosedLoop& loop, const FapTrack& truth, size_t index, uint64_t seed,
                          double noise_px) {
  FapTrack out = truth;
  for (size_t i = 0; i < truth.frames.size(); ++i) {
    FapFrame& frame = out.frames[i];
    frame.mask = loop.measured;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!frame.has(fap)) continue;
      const double clean = truth.frames[i].has(fap) ? truth.frames[i].value(fap) : 0.0;
      const auto feature = static_cast<uint64_t>(loop.feature[static_cast<size_t>(fap - 1)]);
      const uint64_t stream = kNoiseStream ^ (static_cast<uint64_t>(index) << 8 | feature);
      const double noise = noise_px * loop.sigma_per_px[static_cast<size_t>(fap - 1)] * syn::RandomGaussian(seed, stream, i);
      frame.values[static_cast<size_t>(fap - 1)] = static_cast<int32_t>(std::floor(clean + noise + 0.5));
    }
  }
  return out;
}

// kPoints: every feature point of the default face posed as the rasterizer poses it (`fba render
// --points-out`), in model units with landmark noise of sigma pixels of a 512 x 512 render, then
// the analysis (the model fit; neutral = the mean of the first loop.neutral_frames frames, which
// are neutral, as `fba analyze --neutral 0-14` takes it; the output limited to the ranges the
// synthesis profiles allow, as `fba recognize IN.csv` limits it by default).
Result<FapTrack> ThroughFeaturePoints(const ClosedLoop& loop, const FapTrack& truth, size_t index, uint64_t seed,
                                      double noise_px) {
  LoopCondition condition;
  condition.points = "model";
  condition.dims = 3;
  condition.noise_px = noise_px;
  const uint64_t noise_seed = (seed * 0x9e3779b97f4a7c15ull) ^ (static_cast<uint64_t>(index) << 32) ^ kNoiseStream;
  const analysis::PointTrack points = PointsOf(truth, *loop.model, *loop.camera, condition, noise_seed);
  analysis::AnalysisOptions options;
  options.method = analysis::Method::kFit;
  options.neutral_frame = 0;
  if (loop.neutral_frames > 1) options.neutral_last_frame = loop.neutral_frames - 1;
  options.model = loop.model;
  options.fap_limits = cli::ProfileFapLimits();
  auto result = analysis::AnalyzeTrack(points, options);
  if (!result.ok()) return Status(result.status().code(), truth.name + ": " + result.status().message());
  return std::move(result->track);
}

Status RunItems(ClosedLoop& loop, const syn::Recognizer& recognizer, const std::vector<uint64_t>& seeds,
                double noise_px, Tally& tally) {
  syn::SynthOptions synth;
  synth.fps = kFps;
  synth.profiles = &recognizer.profiles();
  synth.words = &recognizer.words();
  synth.angles = recognizer.options().angles;
  for (size_t index = 0; index < loop.items.size(); ++index) {
    const Item& item = loop.items[index];
    syn::Timeline timeline;
    timeline.source_name = item.name;
    synth.track_name = item.name;
    syn::Keyframe key;
    key.time = kKeyTime;
    key.emotion = item.request;
    key.onset = kRamp;
    key.apex = kApex;
    key.offset = kRamp;
    timeline.keys.push_back(key);
    timeline.end = kTrackSeconds;
    for (uint64_t seed : seeds) {
      synth.seed = seed;
      FBA_ASSIGN_OR_RETURN(const FapTrack track, syn::SynthesizeTimeline(timeline, synth));
      FapTrack measured;
      if (loop.path == LoopPath::kPoints) {
        const double start = ThreadSeconds();
        FBA_ASSIGN_OR_RETURN(measured, ThroughFeaturePoints(loop, track, index, seed, noise_px));
        loop.analysis_seconds += ThreadSeconds() - start;
        loop.analysed_frames += track.frames.size();
      } else {
        measured = WithFapUnitNoise(loop, track, index, seed, noise_px);
      }
      // The neutral hypothesis' noise, estimated from the measured track as RecognizeTrack does;
      // on the points path the estimate is a difference from the analysis' neutral reference.
      const bool points = loop.path == LoopPath::kPoints;
      std::optional<syn::FapNoise> noise;
      if (recognizer.options().neutral_hypothesis)
        noise = syn::EstimateFapNoise(measured, points ? loop.neutral_frames : 0);
      for (size_t i = 0; i < track.frames.size(); ++i) {
        const double envelope = syn::KeyframeEnvelopes(timeline, track.time_of(i))[0];
        const Phase phase = envelope == 0 ? Phase::kNeutral : envelope == 1 ? Phase::kApex : Phase::kRamp;
        if (phase == Phase::kRamp) continue;
        if (points && i < static_cast<size_t>(loop.neutral_frames)) continue;  // the reference itself
        const FapFrame& frame = measured.frames[i];
        const double start = ThreadSeconds();
        const syn::FrameRecognition r = recognizer.Recognize(frame, noise ? &*noise : nullptr);
        loop.recognise_seconds += ThreadSeconds() - start;
        ++loop.recognised_frames;
        // For the threshold table: the top belief, or 0 where the neutral hypothesis called the
        // frame none (it is none at every threshold).
        const double top_belief = r.top && !r.neutral_won() ? r.belief[static_cast<size_t>(r.top)] : 0.0;
        if (phase == Phase::kNeutral) {
          ++tally.neutral;
          tally.neutral_none += r.label == syn::kNone;
          ++tally.confusion[0][static_cast<size_t>(r.label)];
          tally.neutral_beliefs.push_back(r.top ? top_belief : 0.0);
          continue;
        }
        const bool right = IsRight(item.truth, r.label);
        ++tally.apex[item.group];
        tally.right[item.group] += right;
        tally.top_right[item.group] += IsRight(item.truth, r.top);
        if (right) tally.errors[item.group].push_back(std::abs(r.activation - item.activation));
        tally.apex_outcomes.emplace_back(r.top && IsRight(item.truth, r.top), top_belief);
        tally.group_outcomes[item.group].emplace_back(tally.apex_outcomes.back());
        if (item.group == "archetype" || item.group == "archetype-scaled")
          ++tally.confusion[static_cast<size_t>(item.truth.primary)][static_cast<size_t>(r.label)];
        if (item.group.starts_with("word")) {
          auto& counts = tally.word_counts[item.name];
          ++counts[0];
          counts[1] += right;
          if (right) tally.word_errors[item.name].push_back(std::abs(r.activation - item.activation));
        }
      }
    }
  }
  return Status::Ok();
}

struct ThresholdRow {
  double threshold, neutral_none, apex_right;
};

std::vector<ThresholdRow> ThresholdTable(const Tally& tally) {
  std::vector<ThresholdRow> rows;
  for (double t : kThresholds) {
    size_t none = 0, right = 0;
    for (double b : tally.neutral_beliefs) none += b < t;
    for (const auto& [ok, b] : tally.apex_outcomes) right += ok && b >= t;
    rows.push_back({t, Rate(none, tally.neutral_beliefs.size()), Rate(right, tally.apex_outcomes.size())});
  }
  return rows;
}

// The rule (synthesis/README.md §7): the candidate that maximises neutral-called-none plus
// apex-recognised-right (Youden's J) at the calibration noise; among equal ones, the middle one.
double ChooseThreshold(const std::vector<ThresholdRow>& rows) {
  double best = -1;
  for (const ThresholdRow& r : rows) best = std::max(best, r.neutral_none + r.apex_right);
  std::vector<double> tied;
  for (const ThresholdRow& r : rows)
    if (r.neutral_none + r.apex_right >= best - 1e-12) tied.push_back(r.threshold);
  return tied[(tied.size() - 1) / 2];
}

}  // namespace

RecognitionBenchOptions CheckOptions() {
  RecognitionBenchOptions options;
  options.paths = {LoopPath::kPoints};
  options.seeds = {1};
  options.calibration_seeds.clear();
  options.noise_px = {0, 1};
  options.timing = false;
  options.item_subset = true;
  return options;
}

std::string_view LoopPathName(LoopPath path) { return path == LoopPath::kPoints ? "points" : "fap-units"; }

FapUnitPixels DefaultFacePixelsPerUnit(int size) {
  const render::FaceModel model = render::DefaultFace();
  const render::Camera camera = render::FramingCamera(model, 1.0);
  // The renderer's pinhole projection (fba/render/renderer.cpp) at size x size.
  const double fx = camera.target.x - camera.eye.x, fy = camera.target.y - camera.eye.y,
               fz = camera.target.z - camera.eye.z;
  const double fl = std::sqrt(fx * fx + fy * fy + fz * fz);
  const double focal = 0.5 * size / std::tan(camera.fov_y_degrees * 0.5 * 3.14159265358979323846 / 180.0);
  auto pixels_between = [&](const char* a, const char* b) {
    const Vec3 p = model.feature_points.get(*ParseFeaturePoint(a)).value_or(Vec3{});
    const Vec3 q = model.feature_points.get(*ParseFeaturePoint(b)).value_or(Vec3{});
    // Depth along the view axis of the pair's middle; the face is frontal, so the distance
    // projects at that depth's scale.
    const double mx = 0.5 * (p.x + q.x) - camera.eye.x, my = 0.5 * (p.y + q.y) - camera.eye.y,
                 mz = 0.5 * (p.z + q.z) - camera.eye.z;
    const double depth = (mx * fx + my * fy + mz * fz) / fl;
    const double dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
    return std::sqrt(dx * dx + dy * dy + dz * dz) * focal / depth;
  };
  // FAPU = the distance / 1024 (fba/fapu.h); pixels per FAP unit = its pixels / 1024.
  FapUnitPixels px;
  px.irisd = pixels_between("3.1", "3.3") / 1024;
  px.es = pixels_between("3.5", "3.6") / 1024;
  px.ens = pixels_between("3.5", "9.15") / 1024;  // ENS0 is vertical: eye line to nose
  px.mns = pixels_between("9.15", "2.2") / 1024;
  px.mw = pixels_between("8.3", "8.4") / 1024;
  return px;
}

Result<RecognitionBenchResult> RunRecognitionBench(const RecognitionBenchOptions& options) {
  const syn::ProfileSet profiles(options.lower_lip);
  const syn::WordTable words;
  syn::RecognizerOptions recognizer_options;
  recognizer_options.wheel_blends = options.wheel_blends;
  FBA_ASSIGN_OR_RETURN(const syn::Recognizer recognizer, syn::Recognizer::Create(profiles, words, recognizer_options));

  if (options.neutral_frames < 1 || options.neutral_frames > kLeadInFrames)
    return InvalidArgument("the points loop's neutral reference: 1.." + std::to_string(kLeadInFrames) +
                           " frames (the neutral lead-in), not " + std::to_string(options.neutral_frames));
  ClosedLoop loop;
  loop.neutral_frames = options.neutral_frames;
  loop.items = ClosedLoopItems(words, recognizer.options().angles);
  if (options.item_subset) {
    std::vector<Item> subset;
    size_t word = 0;
    for (const Item& item : loop.items)
      if (item.group == "archetype" || (item.group == "archetype-scaled" && (item.activation == 2 || item.activation == 7)) ||
          (item.group.starts_with("word") && word++ % 10 == 0))
        subset.push_back(item);
    loop.items = std::move(subset);
  }
  loop.measured = MeasuredFaps();
  const FapUnitPixels px = DefaultFacePixelsPerUnit(512);
  // A feature measured as the distance between two landmarks, each with independent noise of
  // sigma pixels, has sigma * sqrt(2) pixels of noise, i.e. sqrt(2) / (pixels per FAP unit) FAP
  // units per pixel of landmark noise, shared as kTable2Noise says.
  for (const NoiseShare& share : kTable2Noise) {
    const double p = PixelsOf(px, Fap(share.fap).unit);
    loop.sigma_per_px[static_cast<size_t>(share.fap - 1)] = p > 0 ? share.factor * std::sqrt(2.0) / p : 0;
    loop.feature[static_cast<size_t>(share.fap - 1)] = share.feature;
  }

  RecognitionBenchResult result;
  std::string& csv = result.csv;
  csv = "table,set,noise_px,row,column,value\n";
  auto row = [&](const std::string& table, const std::string& set, const std::string& noise, const std::string& r,
                 const std::string& c, const std::string& v) {
    csv += table + "," + set + "," + noise + "," + Quote(r) + "," + Quote(c) + "," + v + "\n";
  };
  const std::array<std::pair<const char*, double>, 5> unit_pixels = {
      {{"IRISD", px.irisd}, {"ES", px.es}, {"ENS", px.ens}, {"MNS", px.mns}, {"MW", px.mw}}};
  for (const auto& [unit, p] : unit_pixels) {
    row("noise_model", "", "1", unit, "pixels_per_fap_unit", FormatFixed(p, 5));
    row("noise_model", "", "1", unit, "fap_units_per_pixel", FormatFixed(std::sqrt(2.0) / p, 3));
  }

  std::string& report = result.report;
  std::map<std::string, size_t> per_group;
  for (const Item& item : loop.items) ++per_group[item.group];
  report += "Closed loop: " + std::to_string(loop.items.size()) + " emotions (" +
            std::to_string(per_group["archetype"]) + " archetypes, " + std::to_string(per_group["archetype-scaled"]) +
            " scaled archetypes, " + std::to_string(per_group["word-category"] + per_group["word-blend"]) +
            " words) x " + std::to_string(options.seeds.size()) +
            " seeds, 3 s tracks at 25 fps; apex and neutral frames scored.\n";
  report += "Noise: sigma px of landmark noise at 512x512 = sqrt(2) sigma / (px per FAP unit) FAP units per FAP:";
  for (const auto& [unit, p] : unit_pixels) report += " " + std::string(unit) + " " + FormatFixed(std::sqrt(2.0) / p, 1);
  report += " (per px)\n\n";

  const render::FaceModel face = render::DefaultFace();
  render::RenderOptions camera_options;
  camera_options.width = camera_options.height = kRenderSize;
  FBA_ASSIGN_OR_RETURN(const render::Renderer camera, render::Renderer::Create(face, camera_options));
  loop.model = &face;
  loop.camera = &camera;
  std::vector<cli::PlotSeries> accuracy_series;
  std::vector<ThresholdRow> thresholds;  // of the first path, for the plot
  const std::string cal_noise = FormatFixed(options.calibration_noise_px, 1);
  for (const LoopPath path : options.paths) {
    loop.path = path;
    const std::string test_set(LoopPathName(path)), calibration_set = test_set + "-calibration";
    report += path == LoopPath::kPoints
                  ? "=== Through feature points: every feature point of the default face (model units, 3-D), noise sigma px "
                    "of a 512x512 render per coordinate, the analysis' model fit (neutral = the mean of the first " +
                        std::to_string(loop.neutral_frames) + " frames, not scored), the recognizer\n\n"
                  : std::string("=== FAPs with the noise in FAP units: Table 2's FAPs, sigma px per landmark as above\n\n");
    const double analysis_seconds_before = loop.analysis_seconds;
    const size_t analysed_before = loop.analysed_frames;
    // The calibration table first: it fixes the threshold the test numbers are then read at.
    Tally calibration;
    if (!options.calibration_seeds.empty())
      FBA_RETURN_IF_ERROR(RunItems(loop, recognizer, options.calibration_seeds, options.calibration_noise_px, calibration));
    const std::vector<ThresholdRow> path_thresholds = ThresholdTable(calibration);
    const double chosen =
        options.calibration_seeds.empty() ? syn::kDefaultRecognitionThreshold : ChooseThreshold(path_thresholds);
    if (path == LoopPath::kPoints && !options.calibration_seeds.empty()) result.points_chosen_threshold = chosen;
    else result.chosen_threshold = chosen;
    if (thresholds.empty()) thresholds = path_thresholds;
    if (!options.calibration_seeds.empty()) {
      report += "Threshold (calibration seeds, sigma " + cal_noise + " px): neutral frames called none / apex frames right\n";
      for (const ThresholdRow& r : path_thresholds) {
        row("threshold", calibration_set, cal_noise, FormatFixed(r.threshold, 3), "neutral_none", FormatFixed(r.neutral_none, 4));
        row("threshold", calibration_set, cal_noise, FormatFixed(r.threshold, 3), "apex_right", FormatFixed(r.apex_right, 4));
        report += "  " + FormatFixed(r.threshold, 3) + "  " + FormatFixed(100 * r.neutral_none, 1) + " %  " + FormatFixed(100 * r.apex_right, 1) +
                  " %  J = " + FormatFixed(r.neutral_none + r.apex_right - 1, 4) + "\n";
      }
      row("threshold_choice", calibration_set, cal_noise, "max J, middle of ties", "chosen", FormatFixed(chosen, 3));
      row("threshold_choice", calibration_set, cal_noise, "library default", "kDefaultRecognitionThreshold",
          FormatFixed(syn::kDefaultRecognitionThreshold, 3));
      report += "  rule: the largest neutral-none + apex-right, the middle of ties -> " + FormatFixed(chosen, 3) +
                " (library default " + FormatFixed(syn::kDefaultRecognitionThreshold, 3) + ")\n\n";
    }

    const size_t first_series = accuracy_series.size();
    accuracy_series.resize(first_series + 4);
    cli::PlotSeries* series = &accuracy_series[first_series];
    series[0].label = test_set + ": archetypes, apex, top-1 (argmax)";
    series[1].label = test_set + ": archetypes at activation 2..7";
    series[2].label = test_set + ": words: category or neighbour";
    series[3].label = test_set + ": neutral frames: none";
    for (double noise : options.noise_px) {
      Tally tally;
      FBA_RETURN_IF_ERROR(RunItems(loop, recognizer, options.seeds, noise, tally));
      const std::string n = FormatFixed(noise, 1);
      // Confusion: true archetype (apex frames of the archetype tracks) and neutral, against the label.
      report += test_set + ", sigma " + n + " px: frames at the apex (archetype tracks) and neutral frames (all tracks)\n";
      report += "  true \\ recognised";
      for (int c = 1; c <= syn::kNumArchetypes + 1; ++c) {
        char cell[32];
        std::snprintf(cell, sizeof cell, "%9s", std::string(syn::LabelName(c % 7)).c_str());
        report += cell;
      }
      report += "\n";
      for (int t = 1; t <= syn::kNumArchetypes + 1; ++t) {
        const int truth = t % 7;
        char head[32];
        std::snprintf(head, sizeof head, "  %-18s", truth ? std::string(ExpressionName(truth)).c_str() : "neutral");
        report += head;
        for (int c = 1; c <= syn::kNumArchetypes + 1; ++c) {
          const size_t count = tally.confusion[static_cast<size_t>(truth)][static_cast<size_t>(c % 7)];
          row("confusion", test_set, n, truth ? std::string(ExpressionName(truth)) : "neutral",
              std::string(syn::LabelName(c % 7)), std::to_string(count));
          char cell[32];
          std::snprintf(cell, sizeof cell, "%9zu", count);
          report += cell;
        }
        report += "\n";
      }
      auto group_rate = [&](const std::string& group) { return Rate(tally.right[group], tally.apex[group]); };
      auto top_rate = [&](const std::string& group) { return Rate(tally.top_right[group], tally.apex[group]); };
      const size_t word_apex = tally.apex["word-category"] + tally.apex["word-blend"];
      const size_t word_right = tally.right["word-category"] + tally.right["word-blend"];
      std::vector<double> word_errors = tally.errors["word-category"];
      word_errors.insert(word_errors.end(), tally.errors["word-blend"].begin(), tally.errors["word-blend"].end());
      struct Metric {
        std::string name;
        double value;
        int decimals;
      };
      const std::vector<Metric> metrics = {
          {"archetype_apex_top1", top_rate("archetype"), 4},
          {"archetype_apex_labelled_right", group_rate("archetype"), 4},
          {"archetype_scaled_apex_top1", top_rate("archetype-scaled"), 4},
          {"archetype_scaled_apex_labelled_right", group_rate("archetype-scaled"), 4},
          {"neutral_none", Rate(tally.neutral_none, tally.neutral), 4},
          {"word_apex_right", Rate(word_right, word_apex), 4},
          {"word_category_apex_right", group_rate("word-category"), 4},
          {"word_blend_apex_right", group_rate("word-blend"), 4},
          {"archetype_scaled_activation_error_median", Median(tally.errors["archetype-scaled"]), 3},
          {"word_activation_error_median", Median(word_errors), 3},
          {"word_category_activation_error_median", Median(tally.errors["word-category"]), 3},
          {"word_blend_activation_error_median", Median(tally.errors["word-blend"]), 3},
          {"apex_frames_archetype", static_cast<double>(tally.apex["archetype"]), 0},
          {"apex_frames_words", static_cast<double>(word_apex), 0},
          {"neutral_frames", static_cast<double>(tally.neutral), 0},
          // At the threshold the rule picks on this path's own calibration seeds (for fap-units
          // it is the library's default).
          {"calibrated_threshold", chosen, 3},
          {"archetype_apex_labelled_right_at_calibrated_threshold", tally.RightAt(chosen, {"archetype"}), 4},
          {"neutral_none_at_calibrated_threshold", tally.NoneAt(chosen), 4},
          {"word_apex_right_at_calibrated_threshold", tally.RightAt(chosen, {"word-category", "word-blend"}), 4},
      };
      for (const Metric& m : metrics) {
        row("summary", test_set, n, m.name, "value", FormatFixed(m.value, m.decimals));
        char line[160];
        if (m.decimals == 4) std::snprintf(line, sizeof line, "  %-42s %6.1f %%\n", m.name.c_str(), 100 * m.value);
        else if (m.decimals == 3) std::snprintf(line, sizeof line, "  %-42s %6.2f\n", m.name.c_str(), m.value);
        else std::snprintf(line, sizeof line, "  %-42s %6.0f\n", m.name.c_str(), m.value);
        report += line;
      }
      report += "\n";
      for (const auto& [word, counts] : tally.word_counts) {
        row("words", test_set, n, word, "apex_frames", std::to_string(counts[0]));
        row("words", test_set, n, word, "right", FormatFixed(Rate(counts[1], counts[0]), 4));
        row("words", test_set, n, word, "activation_error_median", FormatFixed(Median(tally.word_errors[word]), 3));
      }
      series[0].x.push_back(noise), series[0].y.push_back(100 * top_rate("archetype"));
      series[1].x.push_back(noise), series[1].y.push_back(100 * group_rate("archetype-scaled"));
      series[2].x.push_back(noise), series[2].y.push_back(100 * Rate(word_right, word_apex));
      series[3].x.push_back(noise), series[3].y.push_back(100 * Rate(tally.neutral_none, tally.neutral));
    }
    if (options.timing && loop.analysed_frames > analysed_before && path == LoopPath::kPoints)
      result.analysis_frames_per_second = static_cast<double>(loop.analysed_frames - analysed_before) /
                                          (loop.analysis_seconds - analysis_seconds_before);
  }
  // Per-word detail at the first noise level of interest is in the CSV; the items' categories:
  for (const Item& item : loop.items)
    if (item.group.starts_with("word"))
      row("word_truth", "", "", item.name,
          std::string(ExpressionName(item.truth.primary)) +
              (item.truth.secondary ? "/" + std::string(ExpressionName(item.truth.secondary)) : ""),
          FormatFixed(item.activation, 1));

  if (!options.corpus_dir.empty())
    FBA_RETURN_IF_ERROR(AppendCorpusTables(options.corpus_dir, words, recognizer_options, row, report));

  if (options.timing && loop.recognised_frames && loop.recognise_seconds > 0)
    result.frames_per_second = static_cast<double>(loop.recognised_frames) / loop.recognise_seconds;

  std::vector<cli::PlotPanel> panels(2);
  panels[0].title = "Closed loop: right at the apex / neutral called none";
  panels[0].x_label = "landmark noise sigma (px at 512x512; fap-units: as FAP units, points: on the points)";
  panels[0].y_label = "% of frames";
  panels[0].series = accuracy_series;
  panels[1].title = "Threshold (" + std::string(LoopPathName(options.paths.empty() ? LoopPath::kFapUnits : options.paths[0])) + " calibration seeds, sigma " + cal_noise + " px)";
  panels[1].x_label = "threshold on the best belief";
  panels[1].y_label = "% of frames";
  panels[1].log_x = true;
  cli::PlotSeries none_series, right_series;
  none_series.label = "neutral frames called none";
  right_series.label = "apex frames recognised right";
  for (const ThresholdRow& r : thresholds) {
    none_series.x.push_back(r.threshold), none_series.y.push_back(100 * r.neutral_none);
    right_series.x.push_back(r.threshold), right_series.y.push_back(100 * r.apex_right);
  }
  panels[1].series = {none_series, right_series};
  result.svg = cli::RenderSvgPlot(panels);
  return result;
}

}  // namespace fba::bench
