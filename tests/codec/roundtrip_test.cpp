// Encoder -> decoder: identity at quant 0, the quantiser error bound at other quantisers,
// high-level FAPs, masks, ranges and timing.
#include <gtest/gtest.h>

#include "codec_test_util.h"

namespace fba::codec {
namespace {

using testing::EncodeOrDie;
using testing::ExpectSameFaps;
using testing::MaskOf;
using testing::RangeMask;
using testing::SmoothTrack;

FapMask Lips() { return RangeMask(3, 18) | RangeMask(48, 50); }

TEST(RoundTrip, LosslessAtQuantZero) {
  const FapTrack track = SmoothTrack(1, 120, RangeMask(3, 68) | MaskOf({1, 2}), 20);
  for (int period : {1, 7, 1000}) {
    EncoderOptions opt;
    opt.fap_quant = 0;
    opt.intra_period = period;
    const auto bytes = EncodeOrDie(track, opt);
    const DecodeResult dec = DecodeStream(bytes);
    ASSERT_TRUE(dec.error.ok()) << dec.error.message();
    EXPECT_TRUE(dec.end_code);
    ExpectSameFaps(track, dec.track);
  }
}

TEST(RoundTrip, ErrorBoundAtEveryQuantiser) {
  const FapTrack track = SmoothTrack(2, 80, Lips() | RangeMask(19, 42), 300);
  for (int q : {1, 2, 4, 7, 13, 31}) {
    EncoderOptions opt;
    opt.fap_quant = q;
    opt.intra_period = 30;
    const auto bytes = EncodeOrDie(track, opt);
    const DecodeResult dec = DecodeStream(bytes);
    ASSERT_TRUE(dec.error.ok()) << "q " << q << ": " << dec.error.message();
    ASSERT_EQ(dec.track.frames.size(), track.frames.size());
    for (size_t i = 0; i < track.frames.size(); ++i) {
      for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
        if (!track.frames[i].has(fap)) continue;
        const int64_t bound = static_cast<int64_t>(Fap(fap).qp) * q / 2;
        const int64_t err = std::abs(int64_t{dec.track.frames[i].value(fap)} - track.frames[i].value(fap));
        ASSERT_LE(err, bound) << "q " << q << " frame " << i << " FAP " << fap;
      }
    }
  }
}

TEST(RoundTrip, HighLevelFaps) {
  const FapTrack track = SmoothTrack(3, 60, MaskOf({1, 2, 3, 4}), 100);
  for (int q : {0, 1, 3, 4, 9}) {
    EncoderOptions opt;
    opt.fap_quant = q;
    opt.intra_period = 25;
    const auto bytes = EncodeOrDie(track, opt);
    const DecodeResult dec = DecodeStream(bytes);
    ASSERT_TRUE(dec.error.ok()) << dec.error.message();
    for (size_t i = 0; i < track.frames.size(); ++i) {
      const FapFrame& a = track.frames[i];
      const FapFrame& b = dec.track.frames[i];
      EXPECT_EQ(a.viseme.select1, b.viseme.select1);
      EXPECT_EQ(a.viseme.select2, b.viseme.select2);
      EXPECT_EQ(a.viseme.def, b.viseme.def);
      EXPECT_EQ(a.expression.select1, b.expression.select1);
      EXPECT_EQ(a.expression.select2, b.expression.select2);
      EXPECT_EQ(a.expression.init_face, b.expression.init_face);
      EXPECT_EQ(a.expression.def, b.expression.def);
      // Half a step, or a whole one where the nearest level would reconstruct above 63 (the
      // encoder then takes the one below it).
      auto bound = [q](int value) { return value + q / 2 > kMaxHighLevelWeight ? q : q / 2; };
      EXPECT_LE(std::abs(a.viseme.blend - b.viseme.blend), bound(a.viseme.blend)) << "q " << q << " frame " << i;
      EXPECT_LE(std::abs(a.expression.intensity1 - b.expression.intensity1), bound(a.expression.intensity1));
      EXPECT_LE(std::abs(a.expression.intensity2 - b.expression.intensity2), bound(a.expression.intensity2));
    }
  }
}

TEST(RoundTrip, EveryRangeChoiceDecodes) {
  const FapTrack track = SmoothTrack(4, 50, Lips(), 150);
  for (RangeChoice choice : {RangeChoice::kTight, RangeChoice::kFull, RangeChoice::kDefaults}) {
    EncoderOptions opt;
    opt.fap_quant = 2;
    opt.ranges = choice;
    opt.intra_period = 20;
    const auto bytes = EncodeOrDie(track, opt);
    const DecodeResult dec = DecodeStream(bytes);
    ASSERT_TRUE(dec.error.ok()) << dec.error.message();
    ASSERT_EQ(dec.track.frames.size(), track.frames.size());
  }
}

TEST(RoundTrip, TightRangesCostLessThanCode31) {
  const FapTrack track = SmoothTrack(5, 200, Lips(), 150);
  EncoderOptions tight;
  EncoderOptions full;
  full.ranges = RangeChoice::kFull;
  EXPECT_LT(EncodeOrDie(track, tight).size() * 3 / 2, EncodeOrDie(track, full).size());
}

TEST(RoundTrip, MaskChangeForcesIntraPlane) {
  FapTrack a = SmoothTrack(6, 30, Lips(), 50);
  const FapTrack b = SmoothTrack(7, 30, RangeMask(19, 30) | MaskOf({2}), 100);
  a.frames.insert(a.frames.end(), b.frames.begin(), b.frames.end());
  EncoderOptions lossless;
  lossless.fap_quant = 0;
  auto enc = EncodeTrack(a, lossless);
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  ASSERT_EQ(enc->planes.size(), 60u);
  EXPECT_TRUE(enc->planes[0].intra);
  EXPECT_TRUE(enc->planes[30].intra);
  for (size_t i = 1; i < 60; ++i) {
    if (i != 30) {
      EXPECT_FALSE(enc->planes[i].intra) << i;
    }
  }
  const DecodeResult dec = DecodeStream(enc->bytes, {.lr_copy = false});
  ASSERT_TRUE(dec.error.ok()) << dec.error.message();
  ExpectSameFaps(testing::WithHeldValues(a), dec.track);  // FAPs that left the mask are held
  const DecodeResult coded = DecodeStream(enc->bytes, {.lr_copy = false, .output = {.hold_explicit = false}});
  ASSERT_TRUE(coded.error.ok()) << coded.error.message();
  ExpectSameFaps(a, coded.track);  // the coded masks
}

TEST(RoundTrip, ValueBeyondEveryRangeCodeIsAClearError) {
  FapTrack t = SmoothTrack(8, 3, MaskOf({48}), 10);
  t.frames[0].values[47] = 9000;  // head_pitch; lossless intra ranges stop at 1860
  EncoderOptions opt;
  opt.fap_quant = 0;
  opt.source_name = "t.fap";
  auto enc = EncodeTrack(t, opt);
  ASSERT_FALSE(enc.ok());
  EXPECT_EQ(enc.status().code(), StatusCode::kOutOfRange);
  EXPECT_NE(enc.status().message().find("t.fap: frame 0"), std::string::npos) << enc.status().message();
  EXPECT_NE(enc.status().message().find("FAP 48 (head_pitch) value 9000"), std::string::npos) << enc.status().message();
}

TEST(RoundTrip, LargeStepBeyondPredictedRangeStartsAnIntraPlane) {
  FapTrack t = SmoothTrack(9, 10, MaskOf({3}), 10);
  t.frames[5].values[2] = 1800;  // jump of ~1800 at quant 0: P range max is 1860 -> fits
  t.frames[6].values[2] = -1800; // jump of 3600: no P range holds it
  EncoderOptions opt;
  opt.fap_quant = 0;
  auto enc = EncodeTrack(t, opt);
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  EXPECT_FALSE(enc->planes[5].intra);
  EXPECT_TRUE(enc->planes[6].intra);
  const DecodeResult dec = DecodeStream(enc->bytes);
  ASSERT_TRUE(dec.error.ok());
  ExpectSameFaps(t, dec.track);
}

TEST(RoundTrip, FrameRateTimeCodeAndSkips) {
  FapTrack t = SmoothTrack(10, 40, Lips(), 100);
  EncoderOptions opt;
  opt.fps = 30000.0 / 1001.0;
  opt.intra_period = 10;
  opt.start_time_seconds = 3723;  // 01:02:03
  auto enc = Encoder::Create(opt);
  ASSERT_TRUE(enc.ok());
  for (size_t i = 0; i < t.frames.size(); ++i) {
    FrameExtras x;
    x.frames_to_skip = (i == 3) ? 2 : (i == 20 ? 40 : 0);  // 40 = 15 + 15 + 10: chunked
    ASSERT_TRUE(enc->AddFrame(t.frames[i], x).ok());
  }
  ASSERT_TRUE(enc->Finish().ok());
  const auto bytes = enc->TakeBytes();
  const DecodeResult dec = DecodeStream(bytes);
  ASSERT_TRUE(dec.error.ok()) << dec.error.message();
  ASSERT_EQ(dec.frames.size(), 40u);
  EXPECT_NEAR(dec.track.fps, 30000.0 / 1001.0, 1e-9);
  // D's semantics: a plane's skips follow it.
  EXPECT_EQ(dec.frames[3].plane.frame_index, 3);
  EXPECT_EQ(dec.frames[3].plane.frames_skipped, 2);
  EXPECT_EQ(dec.frames[4].plane.frame_index, 6);
  EXPECT_EQ(dec.frames[20].plane.frame_index, 20 + 2);
  EXPECT_EQ(dec.frames[21].plane.frame_index, 21 + 2 + 40);
  // The decoded track: every slot, the skipped ones holding the frame before them.
  ASSERT_EQ(dec.track.frames.size(), 40u + 2 + 40);
  for (const size_t slot : {3, 4, 5}) EXPECT_EQ(dec.track.frames[slot].values, dec.frames[3].frame.values) << slot;
  EXPECT_EQ(dec.track.frames[6].values, dec.frames[4].frame.values);
  for (size_t slot = 22; slot <= 62; ++slot) EXPECT_EQ(dec.track.frames[slot].values, dec.frames[20].frame.values) << slot;
  for (size_t slot = 0; slot < dec.track.frames.size(); ++slot) EXPECT_EQ(dec.track.frames[slot].frame_number, static_cast<int64_t>(slot));
  EXPECT_NEAR(dec.frames[0].plane.time_seconds, 3723.0, 1e-9);
  EXPECT_NEAR(dec.frames[25].plane.time_seconds, 3723.0 + (25 + 42) * 1001.0 / 30000.0, 1e-9);
  EXPECT_TRUE(dec.frames[0].plane.temporal.has_time_code);
  EXPECT_EQ(dec.frames[0].plane.temporal.time_code_hours, 1);
  EXPECT_EQ(dec.frames[0].plane.temporal.time_code_minutes, 2);
  EXPECT_EQ(dec.frames[0].plane.temporal.frequency_offset, 1);
}

TEST(RoundTrip, LeftRightCopyFillsTheMissingSide) {
  const FapTrack t = SmoothTrack(11, 10, MaskOf({6, 19, 20}), 100);  // 6 without 7
  EncoderOptions lossless;
  lossless.fap_quant = 0;
  const auto bytes = EncodeOrDie(t, lossless);
  const DecodeResult on = DecodeStream(bytes);
  ASSERT_TRUE(on.error.ok());
  for (size_t i = 0; i < t.frames.size(); ++i) {
    EXPECT_TRUE(on.frames[i].mirrored.test(6));  // FAP 7
    EXPECT_FALSE(on.frames[i].mirrored.test(19));
    EXPECT_EQ(on.track.frames[i].value(7), on.track.frames[i].value(6));
    EXPECT_TRUE(on.track.frames[i].has(7));
  }
  const DecodeResult off = DecodeStream(bytes, {.lr_copy = false});
  EXPECT_FALSE(off.track.frames[0].has(7));
  ExpectSameFaps(t, off.track);
}

TEST(RoundTrip, MirrorPairsLeavesRightTwinsToTheLeftRightCopy) {
  // A symmetric face: every right FAP equals its left twin.
  FapTrack t = SmoothTrack(12, 60, Lips() | RangeMask(19, 42), 40);
  for (FapFrame& f : t.frames)
    for (const auto& pair : LeftRightFapPairs())
      if (f.has(pair[0]) && f.has(pair[1])) f.values[static_cast<size_t>(pair[1] - 1)] = f.value(pair[0]);
  t.frames[40].values[6] += 5;  // FAP 7 differs once: that period must code it
  EncoderOptions plain;
  plain.fap_quant = 0;
  plain.intra_period = 30;
  EncoderOptions mirror = plain;
  mirror.mirror_pairs = true;
  const auto a = testing::EncodeOrDie(t, plain);
  const auto b = testing::EncodeOrDie(t, mirror);
  EXPECT_LT(b.size() * 4, a.size() * 3);
  const DecodeResult dec = DecodeStream(b);
  ASSERT_TRUE(dec.error.ok()) << dec.error.message();
  ExpectSameFaps(t, dec.track);  // coded mask + copied twins = the input mask
  EXPECT_TRUE(dec.frames[10].mirrored.test(6));  // FAP 7 came from FAP 6
  EXPECT_FALSE(dec.frames[40].mirrored.test(6));
  EXPECT_TRUE(dec.frames[40].plane.intra);  // the unequal frame starts its own period
}

}  // namespace
}  // namespace fba::codec
