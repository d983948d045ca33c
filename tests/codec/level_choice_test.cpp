// The encoder's level rules (codec/level_choice.h) one by one, and the plain mode's use of
// them: a value exactly half a step from two levels may take either, at no cost in error.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/level_choice.h"
#include "codec/prediction.h"
#include "codec_test_util.h"

namespace fba::codec {
namespace {

const LevelRange kWide{-100, 100};

// Closed-loop reconstruction of a level sequence (intra level first), as the decoder does it.
std::vector<int64_t> Reconstruct(const std::vector<int64_t>& levels, int64_t step) {
  std::vector<int64_t> out;
  int64_t recon = 0;
  for (size_t i = 0; i < levels.size(); ++i) {
    recon = (i == 0 ? 0 : recon) + Dequantise(levels[i], step);
    out.push_back(recon);
  }
  return out;
}

TEST(LevelRules, NearestIsThePlainClosedLoopQuantiser) {
  const std::vector<int64_t> values = {37, 41, 20, -13, -13, 90};
  const int64_t step = 6;
  const auto levels = RuleLevels(LevelRule::kNearest, values, step, step / 2, kWide, kWide);
  ASSERT_TRUE(levels.has_value());
  int64_t recon = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    const int64_t want = Quantise(values[i] - (i == 0 ? 0 : recon), step);
    EXPECT_EQ((*levels)[i], want) << "value " << i;
    recon = (i == 0 ? 0 : recon) + Dequantise(want, step);
  }
}

TEST(LevelRules, EveryRuleStaysWithinTheBound) {
  const std::vector<int64_t> values = {5, 9, 2, 2, 14, -7, -8, 3, 3, 3, 11};
  for (const int64_t bound : {2, 3, 7}) {
    for (const LevelRule rule : {LevelRule::kTowardZero, LevelRule::kHoldPrevious, LevelRule::kCommonest}) {
      const auto levels = RuleLevels(rule, values, 4, bound, kWide, kWide);
      ASSERT_TRUE(levels.has_value()) << "bound " << bound;
      const std::vector<int64_t> recon = Reconstruct(*levels, 4);
      for (size_t i = 0; i < values.size(); ++i)
        EXPECT_LE(std::abs(recon[i] - values[i]), bound) << "bound " << bound << " value " << i;
    }
  }
}

TEST(LevelRules, TiesAndWindowsGoWhereEachRuleSays) {
  // Step 2, bound 1: every odd value is a tie between two levels.
  const std::vector<int64_t> values = {1, 2, 3, 2, 3};
  const auto zero = RuleLevels(LevelRule::kTowardZero, values, 2, 1, kWide, kWide);
  ASSERT_TRUE(zero.has_value());
  EXPECT_EQ(*zero, (std::vector<int64_t>{0, 1, 0, 0, 0}));
  // A ramp of 2 per frame, step 2, bound 3: the intra level leans toward the next value (1),
  // the first P value is reached with level 0 (the start of the hold), then level 1 is held.
  const auto hold = RuleLevels(LevelRule::kHoldPrevious, std::vector<int64_t>{0, 4, 6, 8, 10}, 2, 3, kWide, kWide);
  ASSERT_TRUE(hold.has_value());
  EXPECT_EQ(*hold, (std::vector<int64_t>{1, 0, 1, 1, 1}));
}

TEST(LevelRules, RefusesWhatTheLimitsCannotHold) {
  const std::vector<int64_t> values = {0, 50, 100};
  const LevelRange narrow{-5, 5};
  for (const LevelRule rule : {LevelRule::kNearest, LevelRule::kTowardZero, LevelRule::kHoldPrevious, LevelRule::kCommonest})
    EXPECT_FALSE(RuleLevels(rule, values, 1, 0, kWide, narrow).has_value());
  EXPECT_FALSE(RuleLevels(LevelRule::kNearest, std::vector<int64_t>{}, 1, 0, kWide, kWide).has_value());
}

TEST(LevelRules, CodeLengthRewardsRepeatedSymbols) {
  const LevelRange range{-15, 15};
  const std::vector<int64_t> steady(60, 0);
  std::vector<int64_t> busy;
  for (int i = 0; i < 60; ++i) busy.push_back(i % 7 - 3);
  EXPECT_LT(PeriodCodeLength(range, 0, range, steady), PeriodCodeLength(range, 0, range, busy));
  // A one-symbol P alphabet codes nothing: only the intra level's log2(31) bits.
  EXPECT_NEAR(PeriodCodeLength(range, 3, LevelRange{0, 0}, steady), 4.954, 1e-3);
}

// Plain mode at an even step: a value 1.5 steps from the last reconstruction is as near to
// one step as to two, and the plain quantiser would round it to two. A FAP that moves by one
// step (0, 4, 0, 4, ...) and then by 1.5 steps (0, 6, 0, 6, ...) at step 4 can be coded with
// single steps only, two symbols instead of four, at the same error.
TEST(PlainQuantiser, HalfStepTiesTakeTheCheaperLevel) {
  int fap = 0;
  for (int n = kFirstLowLevelFap; n <= kNumFaps && fap == 0; ++n)
    if (Fap(n).qp == 1) fap = n;
  ASSERT_NE(fap, 0);
  FapTrack track;
  track.fps = 25;
  for (int f = 0; f < 60; ++f) {
    FapFrame frame;
    frame.frame_number = f;
    frame.mask.set(static_cast<size_t>(fap - 1));
    frame.values[static_cast<size_t>(fap - 1)] = f % 2 == 0 ? 0 : (f < 30 ? 4 : 6);
    track.frames.push_back(frame);
  }
  EncoderOptions options;
  options.fap_quant = 4;  // step 4 for a QP 1 FAP, error bound 2
  options.intra_period = 1000;
  auto stream = EncodeTrack(track, options);
  ASSERT_TRUE(stream.ok()) << stream.status().message();
  DecoderOptions decoder;
  decoder.lr_copy = false;
  const DecodeResult decoded = DecodeStream(stream->bytes, decoder);
  ASSERT_TRUE(decoded.error.ok()) << decoded.error.message();
  ASSERT_EQ(decoded.frames.size(), track.frames.size());
  for (size_t f = 0; f < track.frames.size(); ++f) {
    const int32_t got = decoded.frames[f].frame.value(fap);
    EXPECT_LE(std::abs(got - track.frames[f].value(fap)), 2) << "frame " << f;
    if (f > 0) {
      EXPECT_EQ(std::abs(got - decoded.frames[f - 1].frame.value(fap)), 4) << "frame " << f;
    }
  }
}

}  // namespace
}  // namespace fba::codec
