// The encoder's skip_static (issue 18): frames that would leave every coded value as it is are
// not coded, the plane before them skips them (D's semantics), and the decoder's track holds
// them. It never costs bits and the decoded track stays within the bound.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec_test_util.h"
#include "fba/fap_file.h"
#include "test_support.h"

namespace fba::codec {
namespace {

using testing::RangeMask;
using testing::SmoothTrack;

// SmoothTrack with the values of frame `first` held through `last`.
FapTrack WithHolds(FapTrack t, std::initializer_list<std::pair<size_t, size_t>> holds) {
  for (const auto& [first, last] : holds)
    for (size_t i = first + 1; i <= last && i < t.frames.size(); ++i) {
      const int64_t number = t.frames[i].frame_number;
      t.frames[i] = t.frames[first];
      t.frames[i].frame_number = number;
      t.frames[i].viseme.def = 0;
      t.frames[i].expression.init_face = t.frames[i].expression.def = 0;
    }
  return t;
}

// Decoded (every frame, coded masks, no left/right copies) within max(E, floor(QP q / 2)).
void ExpectEveryFrameWithinBound(const FapTrack& in, const std::vector<uint8_t>& bytes, const EncoderOptions& o,
                                 const std::string& where) {
  const DecodeResult d = DecodeStream(bytes, {.lr_copy = false, .output = {.hold_explicit = false}});
  ASSERT_TRUE(d.error.ok()) << where << ": " << d.error.message();
  ASSERT_EQ(d.track.frames.size(), in.frames.size()) << where;
  for (size_t i = 0; i < in.frames.size(); ++i) {
    ASSERT_EQ(d.track.frames[i].mask, in.frames[i].mask) << where << " frame " << i;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!in.frames[i].has(fap)) continue;
      const int64_t bound = std::max<int64_t>(o.max_error, int64_t{Fap(fap).qp} * o.fap_quant / 2);
      ASSERT_LE(std::llabs(int64_t{d.track.frames[i].value(fap)} - in.frames[i].value(fap)), bound)
          << where << " frame " << i << " FAP " << fap;
    }
    ASSERT_EQ(d.track.frames[i].viseme.select1, in.frames[i].viseme.select1) << where << " frame " << i;
  }
}

void ExpectNeverCostsBits(const FapTrack& track, const std::string& name, std::initializer_list<int> quants,
                          std::initializer_list<int> periods, std::initializer_list<int> errors) {
  for (const int q : quants)
    for (const int period : periods)
      for (const int e : errors) {
        const std::string where = name + " q " + std::to_string(q) + " period " + std::to_string(period) + " E " +
                                  std::to_string(e);
        EncoderOptions o{.fap_quant = q, .intra_period = period, .max_error = e};
        auto skipping = EncodeTrack(track, o);
        o.skip_static = false;
        auto coded_all = EncodeTrack(track, o);
        ASSERT_EQ(skipping.ok(), coded_all.ok()) << where;
        if (!skipping.ok()) continue;  // a range error either way
        EXPECT_LE(skipping->bytes.size(), coded_all->bytes.size()) << where;
        ExpectEveryFrameWithinBound(track, skipping->bytes, o, where);
      }
}

TEST(SkipStatic, IsOnByDefault) { EXPECT_TRUE(EncoderOptions{}.skip_static); }

TEST(SkipStatic, HeldFramesAreSkippedAfterThePlaneBeforeThem) {
  // Lossless, so the decoded track is the input exactly, skipped frames included.
  const FapTrack track = WithHolds(SmoothTrack(21, 80, RangeMask(3, 18) | testing::MaskOf({1}), 60),
                                   {{4, 20}, {30, 60}, {70, 79}});
  EncoderOptions o{.fap_quant = 0, .intra_period = 1000};
  auto enc = Encoder::Create(o);
  ASSERT_TRUE(enc.ok());
  for (const FapFrame& f : track.frames) ASSERT_TRUE(enc->AddFrame(f).ok());
  ASSERT_TRUE(enc->Finish().ok());
  EXPECT_EQ(enc->static_frames_skipped(), 16 + 30 + 9);
  const std::vector<EncodedPlane> planes = enc->planes();
  ASSERT_EQ(planes.size(), 80u - 55);
  for (const EncodedPlane& p : planes) {
    const int64_t want = p.frame == 4 ? 16 : p.frame == 30 ? 30 : p.frame == 70 ? 9 : 0;
    EXPECT_EQ(p.frames_skipped, want) << "plane of frame " << p.frame;
    EXPECT_EQ(p.frame_index, p.frame);  // every frame's own slot
  }
  const std::vector<uint8_t> bytes = enc->TakeBytes();
  const DecodeResult d = DecodeStream(bytes, {.lr_copy = false, .output = {.hold_explicit = false}});
  ASSERT_TRUE(d.error.ok()) << d.error.message();
  ASSERT_EQ(d.frames.size(), planes.size());
  EXPECT_EQ(d.frames[4].plane.frames_skipped, 16);
  testing::ExpectSameFaps(track, d.track);
  for (size_t i = 0; i < track.frames.size(); ++i) EXPECT_EQ(d.track.frames[i].frame_number, static_cast<int64_t>(i));
}

TEST(SkipStatic, OffCodesEveryFrame) {
  const FapTrack track = WithHolds(SmoothTrack(22, 40, RangeMask(3, 12), 60), {{5, 30}});
  auto enc = EncodeTrack(track, {.fap_quant = 1, .skip_static = false});
  ASSERT_TRUE(enc.ok());
  EXPECT_EQ(enc->planes.size(), track.frames.size());
  auto skipping = EncodeTrack(track, {.fap_quant = 1});
  ASSERT_TRUE(skipping.ok());
  EXPECT_LT(skipping->planes.size(), track.frames.size());
  EXPECT_LT(skipping->bytes.size() * 10, enc->bytes.size() * 8);  // a 25-frame hold: well over 20 % fewer bytes
}

TEST(SkipStatic, FlaggedFramesAreCodedAndIntraPlanesStay) {
  // viseme_def / expression_def / init_face belong to the frame that sends them; an intra plane
  // (random access) is never skipped, even in a hold.
  FapTrack track = WithHolds(SmoothTrack(23, 60, RangeMask(3, 8) | testing::MaskOf({1, 2}), 60), {{2, 59}});
  track.frames[10].viseme.def = 1;
  track.frames[20].expression.def = 1;
  track.frames[30].expression.init_face = 1;
  auto enc = EncodeTrack(track, {.fap_quant = 0, .intra_period = 25});
  ASSERT_TRUE(enc.ok());
  std::vector<int64_t> coded;
  for (const EncodedPlane& p : enc->planes) coded.push_back(p.frame);
  // The frame after a flagged one holds its values with the flag 0: skipped again.
  EXPECT_EQ(coded, (std::vector<int64_t>{0, 1, 2, 10, 20, 25, 30, 50}));
  const DecodeResult d = DecodeStream(enc->bytes, {.lr_copy = false, .output = {.hold_explicit = false}});
  ASSERT_TRUE(d.error.ok());
  testing::ExpectSameFaps(track, d.track);
}

TEST(SkipStatic, NeverCostsBitsOnGeneratedTracks) {
  const FapMask face = RangeMask(3, 18) | RangeMask(19, 26) | RangeMask(31, 38) | RangeMask(48, 50);
  const FapTrack holds = WithHolds(SmoothTrack(24, 120, face | testing::MaskOf({1}), 100), {{10, 40}, {60, 100}});
  const FapTrack moving = SmoothTrack(25, 60, face, 100);
  ExpectNeverCostsBits(holds, "holds", {0, 1, 2, 4, 8, 16, 31}, {1, 25, 1000}, {0, 5, 40});
  ExpectNeverCostsBits(moving, "moving", {0, 1, 4, 31}, {25, 1000}, {0, 40});
}

TEST(SkipStatic, NeverCostsBitsOnXface) {
  FBA_REQUIRE_SHARED();
  for (const auto& e : std::filesystem::directory_iterator(fba::testing::CorpusDir() / "fap" / "xface")) {
    auto read = ReadFapFile(e.path().string());
    ASSERT_TRUE(read.ok()) << read.status().message();
    ExpectNeverCostsBits(read->track, e.path().filename().string(), {1, 4, 31}, {25, 1000}, {0, 40});
  }
}

}  // namespace
}  // namespace fba::codec
