#include "tools/recognition_bench.h"

#include <time.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fba/fap_file.h"
#include "fba/fap_table.h"
#include "fba/render/face_model.h"
#include "fba/render/renderer.h"
#include "synthesis/prng.h"
#include "synthesis/recognize.h"
#include "synthesis/synthesize.h"
#include "tools/svg_plot.h"

namespace fba::bench {
namespace {

namespace syn = fba::synthesis;

// The closed-loop track: neutral, a 0.4 s onset from 0.6 s, a 1.2 s apex, a 0.4 s offset, neutral
// again until 3 s (75 frames at 25 fps: 15 neutral, 31 apex, 9 neutral, the rest on the ramps).
constexpr double kKeyTime = 0.6, kRamp = 0.4, kApex = 1.2, kTrackSeconds = 3.0, kFps = 25;
constexpr std::array<double, 6> kScaledActivations = {2, 3, 4, 5, 6, 7};
// Candidate thresholds of the calibration table: a 1-2-5 series.
constexpr std::array<double, 10> kThresholds = {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 0.9};
constexpr uint64_t kNoiseStream = 0x6e6f697365ULL;  // "noise"

double ThreadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string Num(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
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
      item.name = std::string(ExpressionName(a)) + "@" + Num(activation, 0);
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

// A standard normal deviate, the same for every noise level (so the levels differ only in scale).
double Gaussian(uint64_t seed, uint64_t stream, uint64_t index) {
  const double u1 = syn::RandomUnit(seed, stream, 2 * index);
  const double u2 = syn::RandomUnit(seed, stream, 2 * index + 1);
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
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
  std::vector<double> neutral_beliefs;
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

struct ClosedLoop {
  std::vector<Item> items;
  FapMask measured;
  // FAP units of noise per pixel of landmark noise, by FAP, and the Table 2 feature it comes from.
  std::array<double, kNumFaps> sigma_per_px{};
  std::array<int, kNumFaps> feature{};
  double recognise_seconds = 0;
  size_t recognised_frames = 0;
};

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
      for (size_t i = 0; i < track.frames.size(); ++i) {
        const double envelope = syn::KeyframeEnvelopes(timeline, track.time_of(i))[0];
        const Phase phase = envelope == 0 ? Phase::kNeutral : envelope == 1 ? Phase::kApex : Phase::kRamp;
        if (phase == Phase::kRamp) continue;
        FapFrame frame;
        frame.frame_number = static_cast<int64_t>(i);
        frame.mask = loop.measured;
        for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
          if (!frame.has(fap)) continue;
          const double clean = track.frames[i].has(fap) ? track.frames[i].value(fap) : 0.0;
          const auto feature = static_cast<uint64_t>(loop.feature[static_cast<size_t>(fap - 1)]);
          const uint64_t stream = kNoiseStream ^ (static_cast<uint64_t>(index) << 8 | feature);
          const double noise = noise_px * loop.sigma_per_px[static_cast<size_t>(fap - 1)] * Gaussian(seed, stream, i);
          frame.values[static_cast<size_t>(fap - 1)] = static_cast<int32_t>(std::floor(clean + noise + 0.5));
        }
        const double start = ThreadSeconds();
        const syn::FrameRecognition r = recognizer.Recognize(frame);
        loop.recognise_seconds += ThreadSeconds() - start;
        ++loop.recognised_frames;
        const double top_belief = r.top ? r.belief[static_cast<size_t>(r.top)] : 0.0;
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

struct CorpusFile {
  std::string name;      // relative path
  int expected = -1;     // -1: the name gives no archetype
  syn::LabelCounts counts;
  int recognised_majority = syn::kNone;  // among frames with a label
  size_t recognised_frames = 0;
};

// An archetype named by the file: a token of its stem equal to an archetype's name, or its first
// three letters or more ("dis", "surp" in the catalan files).
int ExpectedFromName(const std::filesystem::path& path) {
  std::string stem = path.stem().string();
  for (char& c : stem) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  size_t start = 0;
  while (start <= stem.size()) {
    size_t end = stem.find_first_of("_-. ", start);
    if (end == std::string::npos) end = stem.size();
    const std::string token = stem.substr(start, end - start);
    for (int a = 1; a <= syn::kNumArchetypes && token.size() >= 3; ++a)
      if (std::string(ExpressionName(a)).starts_with(token)) return a;
    start = end + 1;
  }
  return -1;
}

Result<std::vector<CorpusFile>> RunCorpus(const std::string& dir, const syn::Recognizer& recognizer) {
  std::vector<std::filesystem::path> paths;
  std::error_code ec;
  for (const char* sub : {"catalan", "xface"}) {
    const std::filesystem::path folder = std::filesystem::path(dir) / sub;
    if (!std::filesystem::is_directory(folder, ec)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
      if (entry.path().extension() == ".fap") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<CorpusFile> files;
  for (const auto& path : paths) {
    FBA_ASSIGN_OR_RETURN(const FapReadResult read, ReadFapFile(path.string()));
    const syn::TrackRecognition recognition = syn::RecognizeTrack(read.track, recognizer);
    CorpusFile file;
    file.name = path.parent_path().filename().string() + "/" + path.filename().string();
    file.expected = ExpectedFromName(path);
    file.counts = syn::CountLabels(read.track, recognition, recognizer);
    for (int label = 1; label <= syn::kNumArchetypes; ++label) {
      const size_t n = file.counts.frames[static_cast<size_t>(label)];
      file.recognised_frames += n;
      if (n > (file.recognised_majority ? file.counts.frames[static_cast<size_t>(file.recognised_majority)] : 0))
        file.recognised_majority = label;
    }
    files.push_back(file);
  }
  return files;
}

}  // namespace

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

  ClosedLoop loop;
  loop.items = ClosedLoopItems(words, recognizer.options().angles);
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
    row("noise_model", "", "1", unit, "pixels_per_fap_unit", Num(p, 5));
    row("noise_model", "", "1", unit, "fap_units_per_pixel", Num(std::sqrt(2.0) / p, 3));
  }

  std::string& report = result.report;
  report += "Closed loop: " + std::to_string(loop.items.size()) + " emotions (6 archetypes, 36 scaled archetypes, " +
            std::to_string(loop.items.size() - 42) + " words) x " + std::to_string(options.seeds.size()) +
            " seeds, 3 s tracks at 25 fps; apex and neutral frames scored.\n";
  report += "Noise: sigma px of landmark noise at 512x512 = sqrt(2) sigma / (px per FAP unit) FAP units per FAP:";
  for (const auto& [unit, p] : unit_pixels) report += " " + std::string(unit) + " " + Num(std::sqrt(2.0) / p, 1);
  report += " (per px)\n\n";

  // The calibration table first: it fixes the threshold the test numbers are then read at.
  Tally calibration;
  FBA_RETURN_IF_ERROR(RunItems(loop, recognizer, options.calibration_seeds, options.calibration_noise_px, calibration));
  const std::vector<ThresholdRow> thresholds = ThresholdTable(calibration);
  result.chosen_threshold = ChooseThreshold(thresholds);
  const std::string cal_noise = Num(options.calibration_noise_px, 1);
  report += "Threshold (calibration seeds, sigma " + cal_noise + " px): neutral frames called none / apex frames right\n";
  for (const ThresholdRow& r : thresholds) {
    row("threshold", "calibration", cal_noise, Num(r.threshold, 3), "neutral_none", Num(r.neutral_none, 4));
    row("threshold", "calibration", cal_noise, Num(r.threshold, 3), "apex_right", Num(r.apex_right, 4));
    report += "  " + Num(r.threshold, 3) + "  " + Num(100 * r.neutral_none, 1) + " %  " + Num(100 * r.apex_right, 1) +
              " %  J = " + Num(r.neutral_none + r.apex_right - 1, 4) + "\n";
  }
  row("threshold_choice", "calibration", cal_noise, "max J, middle of ties", "chosen", Num(result.chosen_threshold, 3));
  row("threshold_choice", "calibration", cal_noise, "library default", "kDefaultRecognitionThreshold",
      Num(syn::kDefaultRecognitionThreshold, 3));
  report += "  rule: the largest neutral-none + apex-right, the middle of ties -> " + Num(result.chosen_threshold, 3) +
            " (library default " + Num(syn::kDefaultRecognitionThreshold, 3) + ")\n\n";

  std::vector<cli::PlotSeries> accuracy_series(4);
  accuracy_series[0].label = "archetypes, apex, top-1 (argmax)";
  accuracy_series[1].label = "archetypes at activation 2..7";
  accuracy_series[2].label = "words: category or neighbour";
  accuracy_series[3].label = "neutral frames: none";
  for (double noise : options.noise_px) {
    Tally tally;
    FBA_RETURN_IF_ERROR(RunItems(loop, recognizer, options.seeds, noise, tally));
    const std::string n = Num(noise, 1);
    // Confusion: true archetype (apex frames of the archetype tracks) and neutral, against the label.
    report += "sigma " + n + " px: frames at the apex (archetype tracks) and neutral frames (all tracks)\n";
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
        row("confusion", "test", n, truth ? std::string(ExpressionName(truth)) : "neutral",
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
    };
    for (const Metric& m : metrics) {
      row("summary", "test", n, m.name, "value", Num(m.value, m.decimals));
      char line[160];
      if (m.decimals == 4) std::snprintf(line, sizeof line, "  %-42s %6.1f %%\n", m.name.c_str(), 100 * m.value);
      else if (m.decimals == 3) std::snprintf(line, sizeof line, "  %-42s %6.2f\n", m.name.c_str(), m.value);
      else std::snprintf(line, sizeof line, "  %-42s %6.0f\n", m.name.c_str(), m.value);
      report += line;
    }
    report += "\n";
    for (const auto& [word, counts] : tally.word_counts) {
      row("words", "test", n, word, "apex_frames", std::to_string(counts[0]));
      row("words", "test", n, word, "right", Num(Rate(counts[1], counts[0]), 4));
      row("words", "test", n, word, "activation_error_median", Num(Median(tally.word_errors[word]), 3));
    }
    accuracy_series[0].x.push_back(noise), accuracy_series[0].y.push_back(100 * top_rate("archetype"));
    accuracy_series[1].x.push_back(noise), accuracy_series[1].y.push_back(100 * group_rate("archetype-scaled"));
    accuracy_series[2].x.push_back(noise), accuracy_series[2].y.push_back(100 * Rate(word_right, word_apex));
    accuracy_series[3].x.push_back(noise), accuracy_series[3].y.push_back(100 * Rate(tally.neutral_none, tally.neutral));
  }
  // Per-word detail at the first noise level of interest is in the CSV; the items' categories:
  for (const Item& item : loop.items)
    if (item.group.starts_with("word"))
      row("word_truth", "", "", item.name,
          std::string(ExpressionName(item.truth.primary)) +
              (item.truth.secondary ? "/" + std::string(ExpressionName(item.truth.secondary)) : ""),
          Num(item.activation, 1));

  if (!options.corpus_dir.empty()) {
    // The real tracks under both readings of Table 3's F5 column (profile.h, LowerLipReading).
    for (const syn::LowerLipReading reading : {syn::LowerLipReading::kAsPrinted, syn::LowerLipReading::kPhysical}) {
      const std::string set = reading == syn::LowerLipReading::kPhysical ? "lower-lip-physical" : "lower-lip-printed";
      FBA_ASSIGN_OR_RETURN(const syn::Recognizer corpus_recognizer,
                           syn::Recognizer::Create(syn::ProfileSet(reading), words, recognizer_options));
      FBA_ASSIGN_OR_RETURN(const std::vector<CorpusFile> files, RunCorpus(options.corpus_dir, corpus_recognizer));
      report += "Real tracks (" + options.corpus_dir + ", " + set +
                "): the majority among the recognised frames of those showing an expression\n";
      for (const CorpusFile& f : files) {
        const std::string expected = f.expected > 0 ? std::string(ExpressionName(f.expected)) : "-";
        const std::string majority(syn::LabelName(f.recognised_majority));
        row("corpus", set, "", f.name, "expected", expected);
        row("corpus", set, "", f.name, "majority_recognised", majority);
        row("corpus", set, "", f.name, "majority_with_none", std::string(syn::LabelName(f.counts.majority)));
        row("corpus", set, "", f.name, "expressive_frames", std::to_string(f.counts.expressive_frames));
        if (f.expected > 0) row("corpus", set, "", f.name, "right", f.recognised_majority == f.expected ? "1" : "0");
        char line[200];
        std::snprintf(line, sizeof line, "  %-24s expected %-9s majority %-9s (%zu of %zu frames recognised)  ",
                      f.name.c_str(), expected.c_str(), majority.c_str(), f.recognised_frames,
                      f.counts.expressive_frames);
        report += line;
        for (int label = 0; label <= syn::kNumArchetypes; ++label) {
          const size_t count = f.counts.frames[static_cast<size_t>(label)];
          row("corpus_frames", set, "", f.name, std::string(syn::LabelName(label)), std::to_string(count));
          if (count) report += std::string(syn::LabelName(label)) + " " + std::to_string(count) + " ";
        }
        report += "\n";
      }
      report += "\n";
    }
  }

  if (options.timing && loop.recognised_frames && loop.recognise_seconds > 0)
    result.frames_per_second = static_cast<double>(loop.recognised_frames) / loop.recognise_seconds;

  std::vector<cli::PlotPanel> panels(2);
  panels[0].title = "Closed loop: right at the apex / neutral called none";
  panels[0].x_label = "landmark noise sigma (px at 512x512, in FAP units)";
  panels[0].y_label = "% of frames";
  panels[0].series = accuracy_series;
  panels[1].title = "Threshold (calibration seeds, sigma " + cal_noise + " px)";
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
