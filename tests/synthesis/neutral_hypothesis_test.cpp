// The neutral face as a competing hypothesis (synthesis/recognize.h): the per-FAP noise estimated
// from a track, and frames that noise alone would show called "none" while real expressions stay.
#include <gtest/gtest.h>

#include <cmath>

#include "synthesis/prng.h"
#include "synthesis/recognize.h"

namespace fba::synthesis {
namespace {

double Gaussian(uint64_t stream, uint64_t index) { return RandomGaussian(7, stream, index); }

// FAP 31 holds `level` plus white noise of `sigma`, FAP 19 a slow ramp without noise; FAP 33 is
// carried on the first `few` frames only.
FapTrack NoisyTrack(size_t frames, double level, double sigma, size_t few = 0) {
  FapTrack track;
  track.fps = 25;
  for (size_t i = 0; i < frames; ++i) {
    FapFrame frame;
    frame.set(31, static_cast<int32_t>(std::lround(level + sigma * Gaussian(1, i))));
    frame.set(19, static_cast<int32_t>(i / 5));
    if (i < few) frame.set(33, 10);
    track.frames.push_back(frame);
  }
  return track;
}

Recognizer MakeRecognizer(bool neutral_hypothesis = true) {
  RecognizerOptions options;
  options.neutral_hypothesis = neutral_hypothesis;
  auto recognizer = Recognizer::Create(ProfileSet(), WordTable(), options);
  EXPECT_TRUE(recognizer.ok()) << recognizer.status().message();
  return std::move(recognizer).value();
}

TEST(FapNoise, WhiteNoiseIsMeasuredAndSlowMovementIsNot) {
  const FapNoise noise = EstimateFapNoise(NoisyTrack(2000, 40, 20));
  ASSERT_TRUE(noise.known(31));
  EXPECT_NEAR(noise.stddev[30], 20, 2);  // 10 %: the median of 2000 differences
  ASSERT_TRUE(noise.known(19));
  EXPECT_EQ(noise.stddev[18], 0);  // a ramp of one unit per 5 frames: most differences are 0
  EXPECT_FALSE(noise.known(5));    // never carried
}

TEST(FapNoise, ANeutralReferenceAddsItsOwnVariance) {
  const FapTrack track = NoisyTrack(2000, 0, 20);
  const double alone = EstimateFapNoise(track).stddev[30];
  EXPECT_NEAR(EstimateFapNoise(track, 1).stddev[30], alone * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(EstimateFapNoise(track, 4).stddev[30], alone * std::sqrt(1.25), 1e-9);
}

TEST(FapNoise, TooFewFramePairsLeaveTheNoiseUnknown) {
  const FapNoise noise = EstimateFapNoise(NoisyTrack(100, 0, 20, kMinNoisePairs));  // kMinNoisePairs - 1 pairs
  EXPECT_FALSE(noise.known(33));
  EXPECT_TRUE(EstimateFapNoise(NoisyTrack(100, 0, 20, kMinNoisePairs + 1)).known(33));
  EXPECT_FALSE(EstimateFapNoise(NoisyTrack(kMinNoisePairs, 0, 20)).known(31));
}

// Sadness at a low activation looks like a neutral face whose lids and inner brows are off by a
// few units: with noise of that size the neutral face explains it as well, so it is none.
TEST(NeutralHypothesis, ValuesWithinTheNoiseAreNoneAndAnExpressionStays) {
  const Recognizer recognizer = MakeRecognizer();
  const Profile& sadness = recognizer.profiles().Primary(kSadness);
  FapFrame slight, apex;
  for (const FapRange& r : sadness.ranges) {
    slight.set(r.fap, static_cast<int32_t>(std::lround(r.mid() / sadness.activation)));  // activation 1
    apex.set(r.fap, static_cast<int32_t>(std::lround(r.mid())));
  }
  FapNoise noise;
  for (const FapRange& r : sadness.ranges) noise.stddev[static_cast<size_t>(r.fap - 1)] = 60;

  const FrameRecognition without = recognizer.Recognize(slight);
  EXPECT_EQ(without.label, kSadness);
  EXPECT_EQ(without.neutral, -1);  // not tested
  const FrameRecognition with = recognizer.Recognize(slight, &noise);
  EXPECT_EQ(with.top, kSadness);  // the belief is the same; the label is not
  EXPECT_DOUBLE_EQ(with.belief[kSadness], without.belief[kSadness]);
  EXPECT_GE(with.neutral, with.belief[kSadness]);
  EXPECT_EQ(with.label, kNone);

  const FrameRecognition strong = recognizer.Recognize(apex, &noise);
  EXPECT_EQ(strong.label, kSadness);
  EXPECT_LT(strong.neutral, 0.5 * strong.belief[kSadness]);

  // Noise 0 (a track that never jitters): any value away from 0 is an expression.
  FapNoise exact;
  for (const FapRange& r : sadness.ranges) exact.stddev[static_cast<size_t>(r.fap - 1)] = 0;
  EXPECT_EQ(recognizer.Recognize(slight, &exact).label, kSadness);
  // Unknown noise on every FAP of the profile: not tested.
  const FapNoise unknown;
  EXPECT_EQ(recognizer.Recognize(slight, &unknown).neutral, -1);
  EXPECT_EQ(recognizer.Recognize(slight, &unknown).label, kSadness);
}

TEST(NeutralHypothesis, RecognizeTrackEstimatesTheNoiseUnlessTurnedOff) {
  // Inner brows raised by noise of 40 units around 30: sadness-like on many frames.
  FapTrack track = NoisyTrack(400, 30, 40);
  for (FapFrame& frame : track.frames) {
    frame.set(32, frame.value(31));
    frame.set(19, 0);
  }
  const TrackRecognition on = RecognizeTrack(track, MakeRecognizer());
  ASSERT_TRUE(on.noise.has_value());
  EXPECT_TRUE(on.noise->known(31));
  const TrackRecognition off = RecognizeTrack(track, MakeRecognizer(false));
  EXPECT_FALSE(off.noise.has_value());
  size_t none_on = 0, none_off = 0;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    none_on += on.frames[i].label == kNone;
    none_off += off.frames[i].label == kNone;
    EXPECT_EQ(off.frames[i].neutral, -1);
    EXPECT_TRUE(on.frames[i].label == kNone || on.frames[i].label == off.frames[i].label);
  }
  EXPECT_GT(none_on, none_off);
  // A noise given by the caller is used as it is.
  FapNoise given;
  given.stddev[30] = given.stddev[31] = 0;
  const TrackRecognition exact = RecognizeTrack(track, MakeRecognizer(), &given);
  EXPECT_EQ(exact.noise->stddev[30], 0);
}

}  // namespace
}  // namespace fba::synthesis
