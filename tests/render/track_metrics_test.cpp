// FAP-domain error between two tracks (fba/track_metrics.h).
#include <gtest/gtest.h>

#include <cmath>

#include "fba/track_metrics.h"

namespace fba {
namespace {

FapTrack Ramp(int frames) {
  FapTrack t;
  for (int i = 0; i < frames; ++i) {
    FapFrame f;
    f.frame_number = i;
    f.set(3, 10 * i);
    f.set(19, i % 2 ? 1024 : 0);
    t.frames.push_back(f);
  }
  return t;
}

TEST(TrackMetrics, IdenticalTracksHaveNoError) {
  const FapTrack a = Ramp(10);
  const TrackError e = CompareTracks(a, a);
  EXPECT_TRUE(e.identical());
  EXPECT_EQ(e.frames_compared, 10u);
  EXPECT_EQ(e.active_faps, 2);
  EXPECT_TRUE(e.per_fap[2].active);
  EXPECT_FALSE(e.per_fap[3].active);
}

TEST(TrackMetrics, PerFapMaxAndRmsInFapUnits) {
  const FapTrack a = Ramp(4);
  FapTrack b = a;
  b.frames[1].set(3, b.frames[1].value(3) + 6);  // one frame off by 6
  b.frames[2].set(19, b.frames[2].value(19) - 8);
  const TrackError e = CompareTracks(a, b);
  EXPECT_FALSE(e.identical());
  EXPECT_DOUBLE_EQ(e.per_fap[2].max_abs, 6);
  EXPECT_DOUBLE_EQ(e.per_fap[2].rms, std::sqrt(36.0 / 4));
  EXPECT_DOUBLE_EQ(e.per_fap[18].max_abs, 8);
  EXPECT_DOUBLE_EQ(e.max_abs, 8);
  EXPECT_DOUBLE_EQ(e.rms, std::sqrt((36.0 + 64.0) / (4 * 2)));
  ASSERT_EQ(e.frame_rms.size(), 4u);
  EXPECT_DOUBLE_EQ(e.frame_rms[0], 0);
  EXPECT_DOUBLE_EQ(e.frame_rms[1], std::sqrt(36.0 / 2));
}

TEST(TrackMetrics, AbsentFapsHoldTheirLastValue) {
  // b sends FAP 3 only on the first frame; a decoder holds it, so it matches a constant a.
  FapTrack a, b;
  for (int i = 0; i < 5; ++i) {
    FapFrame fa, fb;
    fa.set(3, 40);
    if (i == 0) fb.set(3, 40);
    else fb.set(4, 0);
    a.frames.push_back(fa);
    b.frames.push_back(fb);
  }
  const TrackError e = CompareTracks(a, b);
  EXPECT_DOUBLE_EQ(e.per_fap[2].max_abs, 0);
  EXPECT_TRUE(e.per_fap[3].active);  // FAP 4 is active (in b's mask), and equal (0 vs 0)
  EXPECT_DOUBLE_EQ(e.max_abs, 0);
}

TEST(TrackMetrics, DifferentLengthsCompareTheCommonFrames) {
  const TrackError e = CompareTracks(Ramp(7), Ramp(5));
  EXPECT_EQ(e.frames_a, 7u);
  EXPECT_EQ(e.frames_b, 5u);
  EXPECT_EQ(e.frames_compared, 5u);
  EXPECT_DOUBLE_EQ(e.max_abs, 0);
  EXPECT_FALSE(e.identical());
}

TEST(TrackMetrics, HighLevelFieldsAreCountedPerFrame) {
  FapTrack a, b;
  for (int i = 0; i < 3; ++i) {
    FapFrame f;
    f.mask.set(1);
    f.expression.select1 = 1;
    f.expression.intensity1 = 40;
    a.frames.push_back(f);
    if (i == 2) f.expression.intensity1 = 41;
    b.frames.push_back(f);
  }
  const TrackError e = CompareTracks(a, b);
  EXPECT_EQ(e.expression_mismatches, 1);
  EXPECT_EQ(e.viseme_mismatches, 0);
  EXPECT_EQ(e.active_faps, 0);
}

}  // namespace
}  // namespace fba
