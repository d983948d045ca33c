#include "synthesis/synthesize.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "synthesis/prng.h"

namespace fba::synthesis {
namespace {

constexpr uint64_t kBlinkStream = 1;

// Xface's cubic ease 3w^2 - 2w^3: zero slope at both ends, steepest (1.5) in the middle.
double Smoothstep(double w) {
  w = std::clamp(w, 0.0, 1.0);
  return w * w * (3.0 - 2.0 * w);
}

// One keyframe's envelope: rises over `onset` from `start`, holds, falls over `release` from
// `hold_end`. A ramp of 0 s is a step (asked for explicitly in the timeline).
struct Envelope {
  double start = 0, onset = 0, hold_end = 0, release = 0;
  double end() const { return hold_end + release; }
  double at(double t) const {
    const double up = onset > 0 ? Smoothstep((t - start) / onset) : (t >= start ? 1.0 : 0.0);
    const double down = release > 0 ? 1.0 - Smoothstep((t - hold_end) / release) : (t < hold_end ? 1.0 : 0.0);
    return std::min(up, down);
  }
};

std::vector<Envelope> Envelopes(const Timeline& timeline) {
  std::vector<Envelope> out;
  const auto& keys = timeline.keys;
  for (size_t k = 0; k < keys.size(); ++k) {
    Envelope e;
    e.start = keys[k].time;
    e.onset = keys[k].onset;
    if (keys[k].apex) {
      e.hold_end = e.start + e.onset + *keys[k].apex;
      e.release = keys[k].offset.value_or(kDefaultOffsetSeconds);
    } else if (k + 1 < keys.size()) {  // cross-fade into the next keyframe over its onset
      e.hold_end = keys[k + 1].time;
      e.release = keys[k + 1].onset;
    } else {
      e.hold_end = timeline.end.value_or(e.start + e.onset + kDefaultFinalHoldSeconds);
      e.release = 0;
    }
    out.push_back(e);
  }
  return out;
}

// Value noise: a random target in [0, 1) every period, joined by smoothstep, so the value
// moves at most 1.5 / period of its range per second and never leaves [0, 1).
double SlowNoise(uint64_t seed, uint64_t stream, double x) {
  const double cell = std::floor(x);
  const double frac = x - cell;
  const auto index = static_cast<uint64_t>(cell);
  const double a = RandomUnit(seed, stream, index);
  const double b = RandomUnit(seed, stream, index + 1);
  return a + Smoothstep(frac) * (b - a);
}

uint64_t KeyStream(size_t key, int fap) {
  return (static_cast<uint64_t>(key) + 1) << 8 | static_cast<uint64_t>(fap);
}

int32_t RoundToInt(double v) { return static_cast<int32_t>(std::floor(v + 0.5)); }

// Closing amount of the top lids during a blink, x in [0, 1]: closes in the first 3/8, opens
// in the rest (the lid falls faster than it rises), peaking at exactly 1.
double BlinkShape(double x) {
  constexpr double kClose = 3.0 / 8.0;
  if (x <= 0 || x >= 1) return 0;
  return x < kClose ? Smoothstep(x / kClose) : 1.0 - Smoothstep((x - kClose) / (1 - kClose));
}

std::vector<int64_t> BlinkStartFrames(uint64_t seed, double duration, double fps) {
  std::vector<int64_t> starts;
  double t = 0;
  for (uint64_t n = 0;; ++n) {
    const double frames_extra = std::floor(RandomUnit(seed, kBlinkStream, n) * 50.0);  // rand[0, 50)
    t += kBlinkMinIntervalSeconds + frames_extra / 25.0;
    if (t >= duration) break;
    starts.push_back(static_cast<int64_t>(std::floor(t * fps + 0.5)));
  }
  return starts;
}

ExpressionParams ExpressionFromShares(const std::array<double, kNumArchetypes + 1>& amount) {
  std::array<int, kNumArchetypes> order = {1, 2, 3, 4, 5, 6};
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return amount[static_cast<size_t>(a)] > amount[static_cast<size_t>(b)]; });
  auto intensity = [&](int archetype) {
    return std::clamp(RoundToInt(63.0 * amount[static_cast<size_t>(archetype)]), 0, 63);
  };
  ExpressionParams p;
  if (const int i1 = intensity(order[0]); i1 > 0) p.select1 = order[0], p.intensity1 = i1;
  if (const int i2 = intensity(order[1]); i2 > 0) p.select2 = order[1], p.intensity2 = i2;
  return p;
}

Status CheckOptions(const SynthOptions& options) {
  if (!(options.fps > 0) || options.fps > kMaxFps)
    return InvalidArgument("frame rate " + std::to_string(options.fps) + " is outside (0, 120]");
  if (!(options.variation_period >= 0.05) || options.variation_period > 60)
    return InvalidArgument("variation period must be in [0.05, 60] seconds");
  return Status::Ok();
}

}  // namespace

double TimelineDuration(const Timeline& timeline) {
  if (timeline.end) return *timeline.end;
  double end = 0;
  for (const Envelope& e : Envelopes(timeline)) end = std::max(end, e.end());
  return end;
}

std::vector<double> KeyframeEnvelopes(const Timeline& timeline, double t) {
  std::vector<double> out;
  for (const Envelope& e : Envelopes(timeline)) out.push_back(e.at(t));
  return out;
}

Result<std::vector<ResolvedEmotion>> ResolveTimeline(const Timeline& timeline, const SynthOptions& options) {
  const ProfileSet default_profiles;
  const WordTable default_words;
  const EmotionContext context{options.profiles ? *options.profiles : default_profiles,
                               options.words ? *options.words : default_words, options.angles};
  std::vector<ResolvedEmotion> resolved;
  for (size_t k = 0; k < timeline.keys.size(); ++k) {
    const Keyframe& key = timeline.keys[k];
    auto emotion = ResolveEmotion(key.emotion, context);
    if (!emotion.ok()) {
      const std::string where = key.line > 0 ? timeline.source_name + ":" + std::to_string(key.line)
                                             : timeline.source_name + ": keyframe " + std::to_string(k + 1);
      return Status(emotion.status().code(), where + ": " + emotion.status().message());
    }
    resolved.push_back(std::move(emotion).value());
  }
  return resolved;
}

Result<FapTrack> SynthesizeTimeline(const Timeline& timeline, const SynthOptions& options) {
  FBA_RETURN_IF_ERROR(CheckOptions(options));
  if (timeline.keys.empty()) return InvalidArgument(timeline.source_name + ": no keyframes");
  if (timeline.keys.size() > kMaxKeyframes)
    return InvalidArgument(timeline.source_name + ": more than " + std::to_string(kMaxKeyframes) + " keyframes");
  FBA_ASSIGN_OR_RETURN(const std::vector<ResolvedEmotion> emotions, ResolveTimeline(timeline, options));
  const std::vector<Envelope> envelopes = Envelopes(timeline);
  const double duration = TimelineDuration(timeline);
  if (!(duration <= kMaxTimelineSeconds))
    return InvalidArgument(timeline.source_name + ": the timeline lasts " + std::to_string(duration) +
                           " s, more than the 600 s accepted");
  const auto frame_count = std::max<int64_t>(1, static_cast<int64_t>(std::floor(duration * options.fps + 0.5)));

  const bool low_level = options.output != FapOutput::kExpression;
  const bool expression = options.output != FapOutput::kLowLevel;
  FapMask mask;
  if (low_level)
    for (const ResolvedEmotion& emotion : emotions)
      for (const FapRange& range : emotion.profile.ranges) mask.set(static_cast<size_t>(range.fap - 1));
  if (options.blinks) mask.set(19 - 1), mask.set(20 - 1);
  if (expression) mask.set(2 - 1);

  const std::vector<int64_t> blinks =
      options.blinks ? BlinkStartFrames(options.seed, duration, options.fps) : std::vector<int64_t>{};
  const double blink_frames = kBlinkSeconds * options.fps;
  size_t next_blink = 0;

  FapTrack track;
  track.name = options.track_name;
  track.fps = options.fps;
  track.frames.reserve(static_cast<size_t>(frame_count));
  std::vector<size_t> active;  // keyframes whose envelope may be non-zero now
  size_t next_key = 0;
  for (int64_t i = 0; i < frame_count; ++i) {
    const double t = static_cast<double>(i) / options.fps;
    while (next_key < envelopes.size() && envelopes[next_key].start <= t) active.push_back(next_key++);
    std::erase_if(active, [&](size_t k) { return envelopes[k].end() < t && envelopes[k].at(t) == 0; });

    std::array<double, kNumFaps> value{};
    std::array<double, kNumArchetypes + 1> share{};
    double total = 0;
    for (size_t k : active) total += envelopes[k].at(t);
    const double normaliser = std::max(1.0, total);  // overlapping keyframes share the face
    const double x = t / options.variation_period;
    for (size_t k : active) {
      const double weight = envelopes[k].at(t) / normaliser * timeline.keys[k].intensity;
      if (weight <= 0) continue;
      const double shared = SlowNoise(options.seed, KeyStream(k, 0), x);
      for (const FapRange& range : emotions[k].profile.ranges) {
        const double own = SlowNoise(options.seed, KeyStream(k, range.fap), x);
        const double u = kSharedVariation * shared + (1 - kSharedVariation) * own;
        value[static_cast<size_t>(range.fap - 1)] += weight * (range.low + u * range.length());
      }
      for (const ArchetypeShare& s : emotions[k].shares)
        if (s.archetype) share[static_cast<size_t>(s.archetype)] += weight * s.amount;
    }
    if (options.blinks) {
      if (!low_level) value[19 - 1] = value[20 - 1] = 0;  // FAP 2 carries the expression's own lids
      while (next_blink < blinks.size() &&
             static_cast<double>(blinks[next_blink]) + blink_frames <= static_cast<double>(i))
        ++next_blink;
      if (next_blink < blinks.size() && blinks[next_blink] <= i) {
        const double closing = BlinkShape(static_cast<double>(i - blinks[next_blink]) / blink_frames);
        for (int lid : {19, 20}) {
          double& v = value[static_cast<size_t>(lid - 1)];
          v += closing * (kBlinkClosedValue - v);
        }
      }
    }

    FapFrame frame;
    frame.frame_number = i;
    frame.mask = mask;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
      if (frame.has(fap))
        frame.values[static_cast<size_t>(fap - 1)] = RoundToInt(value[static_cast<size_t>(fap - 1)]);
    if (expression) frame.expression = ExpressionFromShares(share);
    track.frames.push_back(frame);
  }
  return track;
}

}  // namespace fba::synthesis
