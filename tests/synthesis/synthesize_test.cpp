// From timelines to FAP tracks: ranges, smoothness, reproducibility, blinks, FAP 2.
#include "synthesis/synthesize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "fba/fap_file.h"
#include "synthesis/prng.h"

namespace fba::synthesis {
namespace {

FapTrack Synth(const Timeline& timeline, const SynthOptions& options = {}) {
  auto track = SynthesizeTimeline(timeline, options);
  EXPECT_TRUE(track.ok()) << track.status().message();
  return track.ok() ? std::move(track).value() : FapTrack{};
}

Timeline One(const std::string& name, double seconds = 4, std::optional<double> activation = std::nullopt) {
  EmotionRequest request;
  request.name = name;
  request.activation = activation;
  return SingleEmotionTimeline(request, seconds);
}

ResolvedEmotion ResolveOne(const std::string& name) {
  auto resolved = ResolveTimeline(One(name), SynthOptions{});
  EXPECT_TRUE(resolved.ok()) << resolved.status().message();
  return resolved.ok() ? resolved.value()[0] : ResolvedEmotion{};
}

TEST(Prng, SplitMix64MatchesItsReferenceOutput) {
  // The reference splitmix64 generator started from state 0 yields 0xe220a8397b1dcdaf first.
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafULL);
  for (uint64_t i = 0; i < 1000; ++i) {
    const double u = RandomUnit(7, 3, i);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Synthesize, ValuesLieInsideTheirRanges) {
  for (const char* name : {"joy", "sadness", "anger", "fear", "disgust", "surprise", "worry", "terror",
                           "delighted", "bashful", "hopeful"}) {
    const Timeline timeline = One(name, 6);
    const ResolvedEmotion emotion = ResolveOne(name);
    for (uint64_t seed : {1u, 2u, 99u}) {
      SynthOptions options;
      options.seed = seed;
      const FapTrack track = Synth(timeline, options);
      ASSERT_EQ(track.frames.size(), 150u);
      size_t apex_frames = 0;
      for (size_t i = 0; i < track.frames.size(); ++i) {
        const double envelope = KeyframeEnvelopes(timeline, track.time_of(i))[0];
        const bool apex = envelope == 1.0;
        apex_frames += apex;
        for (const FapRange& range : emotion.profile.ranges) {
          ASSERT_TRUE(track.frames[i].has(range.fap));
          const double v = track.frames[i].value(range.fap);
          // At the apex, inside the range (0.5 for rounding to integers); on the ramps, between
          // neutral and the range.
          const double low = apex ? range.low : std::min(0.0, range.low);
          const double high = apex ? range.high : std::max(0.0, range.high);
          EXPECT_GE(v, low - 0.5) << name << " FAP " << range.fap << " frame " << i;
          EXPECT_LE(v, high + 0.5) << name << " FAP " << range.fap << " frame " << i;
        }
      }
      EXPECT_GT(apex_frames, 100u);
    }
  }
}

TEST(Synthesize, ValuesVarySlowlyInsideTheRange) {
  // Not frozen at one value (the paper's "not robot-like"), and not jittering either.
  const FapTrack track = Synth(One("surprise", 10));
  const ResolvedEmotion surprise = ResolveOne("surprise");
  const FapRange& jaw = *surprise.profile.find(3);
  int32_t lowest = INT32_MAX, highest = INT32_MIN;
  for (size_t i = 25; i + 25 < track.frames.size(); ++i) {
    lowest = std::min(lowest, track.frames[i].value(3));
    highest = std::max(highest, track.frames[i].value(3));
  }
  EXPECT_GT(highest - lowest, 0.2 * jaw.length());
}

// The bound stated in synthesis/README.md: between consecutive frames, a FAP j moves at most
//   (2 A_j * 1.5 / r  +  L_j * 1.5 / T) / fps  +  1
// A_j = largest |low|, |high| of j over the timeline's profiles, L_j = longest range of j,
// r = shortest non-zero ramp (onset, offset, or the next keyframe's onset for a cross-fade),
// T = variation period; when at most two keyframes ramp at once (every cross-fade). Blinks aside.
void ExpectSmooth(const Timeline& timeline, const SynthOptions& options) {
  const FapTrack track = Synth(timeline, options);
  const auto resolved = ResolveTimeline(timeline, options);
  ASSERT_TRUE(resolved.ok());
  double r = 1e9;
  for (size_t k = 0; k < timeline.keys.size(); ++k) {
    const Keyframe& key = timeline.keys[k];
    if (key.onset > 0) r = std::min(r, key.onset);
    if (key.apex && key.offset.value_or(kDefaultOffsetSeconds) > 0)
      r = std::min(r, key.offset.value_or(kDefaultOffsetSeconds));
  }
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    double a = 0, l = 0;
    for (const ResolvedEmotion& emotion : *resolved)
      if (const FapRange* range = emotion.profile.find(fap)) {
        a = std::max({a, std::abs(range->low), std::abs(range->high)});
        l = std::max(l, range->length());
      }
    if (a == 0) continue;
    const double bound = (2 * a * 1.5 / r + l * 1.5 / options.variation_period) / options.fps + 1;
    double largest = 0;
    for (size_t i = 1; i < track.frames.size(); ++i)
      largest = std::max(
          largest, std::abs(static_cast<double>(track.frames[i].value(fap)) - track.frames[i - 1].value(fap)));
    EXPECT_LE(largest, bound) << "FAP " << fap << " at " << options.fps << " fps";
    EXPECT_GT(largest, 0) << "FAP " << fap << " never moves";
  }
}

TEST(Synthesize, FrameToFrameChangeIsBounded) {
  for (double fps : {25.0, 50.0, 12.5}) {
    for (uint64_t seed : {1u, 5u}) {
      SynthOptions options;
      options.fps = fps;
      options.seed = seed;
      ExpectSmooth(DefaultMixedTimeline(), options);
      ExpectSmooth(One("terror", 3), options);
      options.angles = AngleSet::kGrid;
      ExpectSmooth(
          *ParseTimeline("0 bashful onset=0.3\n1 angle=200 activation=3\n2.5 surprise onset=0.2\nend 5\n", "t"),
          options);
    }
  }
}

TEST(Synthesize, NeutralWhereNoEmotionIsActive) {
  const Timeline mixed = DefaultMixedTimeline();
  const FapTrack track = Synth(mixed);
  ASSERT_EQ(track.frames.size(), 200u);  // 8 s at 25 fps
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const double t = track.time_of(i);
    if (t > 0.2 && t < 7.6) continue;  // joy starts at 0.2; anger ends at 5.6 + 0.5 + 0.8 + 0.7
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
      EXPECT_EQ(track.frames[i].value(fap), 0) << "frame " << i << " FAP " << fap;
  }
  EXPECT_NE(track.frames[100].value(3), 0);  // surprise opens the jaw at 4 s
}

TEST(Synthesize, SameSeedSameBytesOtherSeedOtherTrack) {
  SynthOptions options;
  options.blinks = true;
  options.output = FapOutput::kBoth;
  const FapTrack a = Synth(DefaultMixedTimeline(), options);
  const FapTrack b = Synth(DefaultMixedTimeline(), options);
  EXPECT_EQ(a, b);
  EXPECT_EQ(WriteFapText(a), WriteFapText(b));
  options.seed = 2;
  const FapTrack c = Synth(DefaultMixedTimeline(), options);
  EXPECT_NE(a, c);
  size_t differing = 0;
  for (size_t i = 0; i < a.frames.size(); ++i) differing += a.frames[i].values != c.frames[i].values;
  EXPECT_GT(differing, a.frames.size() / 2);
}

TEST(Synthesize, IntensityScalesTheExpression) {
  Timeline full = One("anger", 4);
  Timeline half = full;
  half.keys[0].intensity = 0.5;
  const FapTrack a = Synth(full), b = Synth(half);
  for (size_t i = 0; i < a.frames.size(); ++i)
    EXPECT_NEAR(b.frames[i].value(31), 0.5 * a.frames[i].value(31), 1.0);
}

TEST(Synthesize, AZeroOnsetIsAJumpOnRequest) {
  const FapTrack track = Synth(*ParseTimeline("1 surprise onset=0\nend 2\n", "jump"));
  EXPECT_EQ(track.frames[24].value(31), 0);
  EXPECT_GE(track.frames[25].value(31), ResolveOne("surprise").profile.find(31)->low - 0.5);
}

TEST(Synthesize, BlinksCloseTheTopLidsAtGretasRhythm) {
  SynthOptions options;
  options.blinks = true;
  const FapTrack track = Synth(One("neutral", 30), options);
  std::vector<size_t> closed;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    ASSERT_TRUE(track.frames[i].has(19) && track.frames[i].has(20));
    EXPECT_EQ(track.frames[i].value(19), track.frames[i].value(20));
    if (track.frames[i].value(19) == kBlinkClosedValue) closed.push_back(i);
    EXPECT_FALSE(track.frames[i].has(21));
  }
  ASSERT_GE(closed.size(), 5u);
  for (size_t n = 1; n < closed.size(); ++n) {
    EXPECT_GE(closed[n] - closed[n - 1], 71u);
    EXPECT_LT(closed[n] - closed[n - 1], 121u + 1);
  }
  // A blink lasts 8 frames at 25 fps: the lid is moving in 7 of them.
  size_t moving = 0;
  for (size_t i = closed[0] - 3; i < closed[0] + 8; ++i) moving += track.frames[i].value(19) != 0;
  EXPECT_EQ(moving, 7u);
  // Without the option, a neutral face never moves.
  const FapTrack still = Synth(One("neutral", 5));
  for (const FapFrame& frame : still.frames) EXPECT_TRUE(frame.mask.none());
}

TEST(Synthesize, ExpressionFapCarriesTheArchetypes) {
  SynthOptions options;
  options.output = FapOutput::kExpression;
  const FapTrack joy = Synth(One("joy", 4), options);
  const FapFrame& apex = joy.frames[50];
  EXPECT_EQ(apex.mask.count(), 1u);
  EXPECT_TRUE(apex.has(2));
  EXPECT_EQ(apex.expression.select1, 1);
  EXPECT_EQ(apex.expression.intensity1, 63);
  EXPECT_EQ(apex.expression.select2, 0);
  EXPECT_EQ(joy.frames[0].expression.intensity1, 0);  // starts neutral
  const FapTrack worry = Synth(One("worry", 4), options);
  EXPECT_EQ(worry.frames[50].expression.select1, kFear);
  EXPECT_EQ(worry.frames[50].expression.intensity1, static_cast<int>(std::floor(63 * 3.9 / 4.9 + 0.5)));
  const FapTrack hopeful = Synth(One("hopeful", 4), options);
  const ExpressionParams& h = hopeful.frames[50].expression;
  EXPECT_EQ(std::set<int>({h.select1, h.select2}), (std::set<int>{kJoy, kAnger}));
  EXPECT_GE(h.intensity1, h.intensity2);
  options.output = FapOutput::kBoth;
  const FapTrack both = Synth(One("joy", 4), options);
  EXPECT_TRUE(both.frames[50].has(2));
  EXPECT_TRUE(both.frames[50].has(6));
}

TEST(Synthesize, RefusesBadOptions) {
  SynthOptions options;
  options.fps = 0;
  EXPECT_FALSE(SynthesizeTimeline(One("joy"), options).ok());
  options.fps = 1000;
  EXPECT_FALSE(SynthesizeTimeline(One("joy"), options).ok());
  options.fps = std::nan("");
  EXPECT_FALSE(SynthesizeTimeline(One("joy"), options).ok());
  EXPECT_FALSE(SynthesizeTimeline(Timeline{}, SynthOptions{}).ok());
}

}  // namespace
}  // namespace fba::synthesis
