// Every syntax visitor written then read back; field layouts, quantiser, ranges, frame rates.
#include <gtest/gtest.h>

#include <random>

#include "codec/prediction.h"
#include "codec/syntax.h"
#include "test_seed.h"

namespace fba::codec {
namespace {


PlaneHeader RandomHeader(std::mt19937& rng) {
  PlaneHeader h;
  h.is_intra = rng() % 2;
  h.object_mask = kObjectMaskFaps;
  TemporalHeader& t = h.temporal;
  if (h.is_intra) {
    t.has_frame_rate = rng() % 2;
    if (t.has_frame_rate) {
      t.frame_rate = static_cast<int>(rng() % 256);
      t.rate_sixteenths = static_cast<int>(rng() % 16);
      t.frequency_offset = static_cast<int>(rng() % 2);
    }
    t.has_time_code = rng() % 2;
    if (t.has_time_code) {
      t.time_code_hours = static_cast<int>(rng() % 32);
      t.time_code_minutes = static_cast<int>(rng() % 64);
      t.time_code_seconds = static_cast<int>(rng() % 64);
    }
  }
  t.skip_frames = rng() % 2;
  if (t.skip_frames) t.frames_to_skip = static_cast<int64_t>(rng() % 100);  // 0 is legal too
  if (h.is_intra) {
    IntraFaceHeader& f = h.face;
    f.fap_quant = static_cast<int>(rng() % 32);
    for (const FapGroupInfo& g : AllFapGroups()) {
      const int type = static_cast<int>(rng() % 4);
      f.mask_type[static_cast<size_t>(g.number)] = type;
      for (int fap = g.first_fap; fap <= g.last_fap; ++fap)
        f.mask.set(static_cast<size_t>(fap - 1), type == kGroupAll || ((type == 1 || type == 2) && rng() % 2));
    }
    f.suggested_gender = static_cast<int>(rng() % 2);
    for (int k = 0; k < kNumMinMaxSets; ++k) {
      f.minmax.present[static_cast<size_t>(k)] = rng() % 2;
      if (!f.minmax.present[static_cast<size_t>(k)]) continue;
      for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
        if (f.mask.test(static_cast<size_t>(fap - 1)))
          f.minmax.codes[static_cast<size_t>(k)][static_cast<size_t>(fap)] = static_cast<uint8_t>(rng() % 32);
    }
  }
  return h;
}

IntraBodyHeader RandomBodyHeader(std::mt19937& rng) {
  IntraBodyHeader b;
  b.bap_quant = static_cast<int>(rng() % 32);
  for (const BapGroupInfo& g : AllBapGroups()) {
    const int type = std::array{kGroupAbsent, kGroupMask, kGroupAll}[rng() % 3];
    b.mask_type[static_cast<size_t>(g.number)] = type;
    for (const uint16_t bap : g.members) b.mask.set(bap - 1u, type == kGroupAll || (type == kGroupMask && rng() % 2));
  }
  b.suggested_gender = static_cast<int>(rng() % 2);  // stored and ignored
  for (int k = 0; k < kNumMinMaxSets; ++k) {
    b.minmax.present[static_cast<size_t>(k)] = rng() % 2;
    if (!b.minmax.present[static_cast<size_t>(k)]) continue;
    for (int bap = 1; bap <= kNumBaps; ++bap)
      if (b.mask.test(static_cast<size_t>(bap - 1)))
        b.minmax.codes[static_cast<size_t>(k)][static_cast<size_t>(bap)] = static_cast<uint8_t>(rng() % 32);
  }
  return b;
}

TEST(Syntax, RandomPlaneHeadersRoundTrip) {
  const uint32_t seed = testing::TestSeed();
  std::printf("syntax round trip seed: %u (FBA_TEST_SEED=%u reproduces)\n", seed, seed);
  SCOPED_TRACE("FBA_TEST_SEED=" + std::to_string(seed));
  std::mt19937 rng(seed);
  const std::string name = "t";
  for (int i = 0; i < 2000; ++i) {
    PlaneHeader h = RandomHeader(rng);
    if (i % 2 == 1) {  // every other one a body-only plane (mask 2): the body's intra header follows
      h.object_mask = kObjectMaskBaps;
      h.face = {};
      if (h.is_intra) h.body = RandomBodyHeader(rng);
    }
    BitWriter w;
    WriteVisitor wv(w);
    ASSERT_TRUE(VisitPlaneHeader(wv, h).ok());
    const uint64_t written = w.position();
    w.PutBits(0x5A, 8);
    BitReader r(w.bytes());
    ErrorContext ctx{&name, i};
    ReadVisitor rv(r, ctx);
    PlaneHeader back;
    const Status st = VisitPlaneHeader(rv, back);
    ASSERT_TRUE(st.ok()) << st.message();
    EXPECT_EQ(r.position(), written);
    EXPECT_EQ(r.ReadBits(8), 0x5Au);
    ASSERT_EQ(back, h) << "header " << i;
  }
}

TEST(Syntax, BodyHeaderAfterFaceDataRoundTrips) {
  // In a face + body plane the body's intra header is visited on its own, after the face data.
  std::mt19937 rng(7);
  const std::string name = "t";
  for (int i = 0; i < 300; ++i) {
    IntraBodyHeader h = RandomBodyHeader(rng);
    BitWriter w;
    WriteVisitor wv(w);
    ASSERT_TRUE(VisitIntraBodyHeader(wv, h).ok());
    BitReader r(w.bytes());
    ErrorContext ctx{&name, i};
    ReadVisitor rv(r, ctx);
    IntraBodyHeader back;
    ASSERT_TRUE(VisitIntraBodyHeader(rv, back).ok());
    EXPECT_EQ(r.position(), w.position());
    ASSERT_EQ(back, h);
  }
}

uint64_t BitsOf(auto&& visit) {
  BitWriter w;
  WriteVisitor v(w);
  EXPECT_TRUE(visit(v).ok());
  return w.position();
}

TEST(Syntax, SkipFramesChunks) {
  for (const auto& [n, bits] : std::vector<std::pair<int, uint64_t>>{{1, 4}, {14, 4}, {15, 8}, {29, 8}, {30, 12}, {40, 12}}) {
    TemporalHeader t;
    t.skip_frames = true;
    t.frames_to_skip = n;
    EXPECT_EQ(BitsOf([&](WriteVisitor& v) { return VisitTemporalHeader(v, false, t); }), 1 + bits) << n;
  }
  // 15 is "1111 0000": a chunk of 15 always announces another one.
  TemporalHeader t;
  t.skip_frames = true;
  t.frames_to_skip = 15;
  BitWriter w;
  WriteVisitor v(w);
  ASSERT_TRUE(VisitTemporalHeader(v, false, t).ok());
  EXPECT_EQ(w.bytes()[0], 0b11111000);
}

TEST(Syntax, TimeCodeHasItsMarker) {
  TemporalHeader t;
  t.has_time_code = true;
  t.time_code_hours = 1;
  t.time_code_minutes = 2;
  t.time_code_seconds = 3;
  // is_frame_rate 0, is_time_code 1, 5 + 6 + marker + 6, skip_frames 0
  BitWriter w;
  WriteVisitor v(w);
  ASSERT_TRUE(VisitTemporalHeader(v, true, t).ok());
  EXPECT_EQ(w.position(), 1u + 1u + 18u + 1u);
  EXPECT_EQ(w.BitAt(2 + 5 + 6), 1u);  // the marker
}

TEST(Syntax, MinMaxHasAMarkerEveryFourFapsPerGroup) {
  FapMask mask;
  mask.set(2);   // FAP 3
  mask.set(47);  // FAP 48
  MinMaxSets sets;
  sets.present = {true, false, true, false};
  const uint64_t bits = BitsOf([&](WriteVisitor& v) { return VisitMinMax(v, mask, sets); });
  EXPECT_EQ(bits, 4u + 2u * (18u + 2u * 5u));
  // With no FAP masked, a set is its 18 markers alone.
  const uint64_t empty = BitsOf([&](WriteVisitor& v) { return VisitMinMax(v, FapMask{}, sets); });
  EXPECT_EQ(empty, 4u + 2u * 18u);
}

TEST(Syntax, BadFieldsAreNamedWithTheirBitOffset) {
  const std::string name = "x.fba";
  ErrorContext ctx{&name, 4};
  // One byte: intra, mask 1, no frame rate, no time code, no skip; fap_quant needs 5 bits at 6.
  BitWriter t;
  t.PutBits(0b1010'0000, 8);
  BitReader limited(t.bytes());
  ReadVisitor tv(limited, ctx);
  PlaneHeader h;
  const Status trunc = VisitPlaneHeader(tv, h);
  EXPECT_EQ(trunc.code(), StatusCode::kTruncated);
  EXPECT_EQ(trunc.message(), "x.fba: bit 6 (plane 4): stream ends inside fap_quant");
  // The same with mask 2: the body's intra header follows the temporal header.
  BitWriter b;
  b.PutBits(0b1100'0000, 8);
  BitReader body(b.bytes());
  ReadVisitor bv(body, ctx);
  const Status body_trunc = VisitPlaneHeader(bv, h);
  EXPECT_EQ(body_trunc.code(), StatusCode::kTruncated);
  EXPECT_EQ(body_trunc.message(), "x.fba: bit 6 (plane 4): stream ends inside bap_quant");
}

TEST(Syntax, BodyHeaderSizes) {
  // fba-bap.md §2.1: every group type 3 with all four sets costs 5 + 72 + 6 + 4 * (83 + 5 * 296)
  // = 6335 bits; one masked BAP in a type-1 group of 6 (BAP 184, group 19) 441.
  IntraBodyHeader all;
  all.mask_type.fill(kGroupAll);
  all.mask.set();
  all.minmax.present = {true, true, true, true};
  EXPECT_EQ(BitsOf([&](WriteVisitor& v) { return VisitIntraBodyHeader(v, all); }), 6335u);
  EXPECT_EQ(kMaxIntraBodyHeaderBits, 6335u + kNumBaps);
  IntraBodyHeader one;
  one.mask.set(183);
  one.mask_type = ChooseBapMaskTypes(one.mask, false);
  EXPECT_EQ(one.mask_type[19], kGroupMask);
  EXPECT_EQ(one.mask_type[18], kGroupAbsent);
  one.minmax.present = {true, true, true, true};
  EXPECT_EQ(BitsOf([&](WriteVisitor& v) { return VisitIntraBodyHeader(v, one); }), 441u);
  // No set sent: no markers at all.
  one.minmax.present = {};
  EXPECT_EQ(BitsOf([&](WriteVisitor& v) { return VisitIntraBodyHeader(v, one); }), 441u - 4u * 88u);
  // A full group is type 3, or type 1 with every bit when asked.
  BapMask arms;
  for (const uint16_t bap : BapGroup(6).members) arms.set(bap - 1u);
  EXPECT_EQ(ChooseBapMaskTypes(arms, false)[6], kGroupAll);
  EXPECT_EQ(ChooseBapMaskTypes(arms, true)[6], kGroupMask);
}

TEST(Syntax, BodyMinMaxWalksTheGroupsInCodingOrder) {
  // Codes in group order, not BAP-number order: BAPs 10 (group 2, j = 2) and 5 (group 3, j = 0)
  // give BAP 10's code first.
  IntraBodyHeader h;
  h.mask.set(9);
  h.mask.set(4);
  h.mask_type = ChooseBapMaskTypes(h.mask, false);
  h.minmax.present = {true, false, false, false};
  h.minmax.codes[kIntraMax][10] = 0b10101;
  h.minmax.codes[kIntraMax][5] = 0b00011;
  BitWriter w;
  WriteVisitor v(w);
  ASSERT_TRUE(VisitIntraBodyHeader(v, h).ok());
  // bap_quant 5, groups 1-3: 3 + (3 + 4) + (3 + 4), groups 4-24: 21 * 3, gender, coding type, flags.
  const uint64_t set_start = 5 + 3 + 7 + 7 + 21 * 3 + 2 + 4;
  // Group 1: marker; group 2: marker, then BAP 10's code.
  uint32_t first = 0, second = 0;
  for (int b = 0; b < 5; ++b) first = first << 1 | w.BitAt(set_start + 2 + static_cast<uint64_t>(b));
  for (int b = 0; b < 5; ++b) second = second << 1 | w.BitAt(set_start + 2 + 5 + 1 + static_cast<uint64_t>(b));
  EXPECT_EQ(first, 0b10101u);
  EXPECT_EQ(second, 0b00011u);
  EXPECT_EQ(w.position(), set_start + kBapMinMaxMarkersPerSet + 2 * 5u);
}

TEST(Syntax, BodyMaskType2AndDctAreRefused) {
  const std::string name = "b.fba";
  ErrorContext ctx{&name, 0};
  IntraBodyHeader h;
  h.mask_type[3] = kGroupMaskInterpolate;
  BitWriter w;
  WriteVisitor wv(w);
  const Status written = VisitIntraBodyHeader(wv, h);
  EXPECT_EQ(written.code(), StatusCode::kBitstreamError);
  EXPECT_NE(written.message().find("bap_mask_type 2 in group 3 is illegal"), std::string::npos) << written.message();

  // bap_quant 1, group 1 type 0, group 2 type 2: the error points at group 2's type field.
  BitWriter bad;
  bad.PutBits(1, 5);
  bad.PutBits(0b100, 3);
  bad.PutBits(0b110, 3);
  bad.PutBits(0, 16);
  BitReader r(bad.bytes());
  ReadVisitor rv(r, ctx);
  IntraBodyHeader back;
  const Status read = VisitIntraBodyHeader(rv, back);
  EXPECT_EQ(read.code(), StatusCode::kBitstreamError);
  EXPECT_EQ(read.message(),
            "b.fba: bit 9 (plane 0): bap_mask_type 2 in group 2 is illegal (the reference decoder exits); expected 0, 1 "
            "or 3");

  IntraBodyHeader dct;
  dct.coding_type = 1;
  dct.suggested_gender = 1;
  BitWriter d;
  WriteVisitor dv(d);
  EXPECT_EQ(VisitIntraBodyHeader(dv, dct).code(), StatusCode::kUnsupported);
  BitReader dr(d.bytes());
  ReadVisitor drv(dr, ctx);
  const Status dct_read = VisitIntraBodyHeader(drv, back);
  EXPECT_EQ(dct_read.code(), StatusCode::kUnsupported);
  EXPECT_EQ(dct_read.message(),
            "b.fba: bit 78 (plane 0): body coding_type 1 (DCT) is not supported; only predictive coding is");
  EXPECT_EQ(back.suggested_gender, 1);  // read and kept
}

TEST(Syntax, WriterRejectsFieldsThatDoNotFit) {
  TemporalHeader t;
  t.has_frame_rate = true;
  t.frame_rate = 256;
  BitWriter w;
  WriteVisitor v(w);
  EXPECT_EQ(VisitTemporalHeader(v, true, t).code(), StatusCode::kInvalidArgument);
}

TEST(Syntax, FrameRates) {
  TemporalHeader t;
  ASSERT_TRUE(SetFrameRate(25, t).ok());
  EXPECT_EQ(t.frame_rate, 25);
  EXPECT_EQ(t.rate_sixteenths, 0);
  EXPECT_EQ(t.frequency_offset, 0);
  ASSERT_TRUE(SetFrameRate(30000.0 / 1001.0, t).ok());
  EXPECT_EQ(t.frame_rate, 30);
  EXPECT_EQ(t.frequency_offset, 1);
  EXPECT_NEAR(FrameRateOf(t), 29.97002997, 1e-7);  // 1000/1001 in floating point (§10.5)
  ASSERT_TRUE(SetFrameRate(12.5, t).ok());
  EXPECT_EQ(t.frame_rate, 12);
  EXPECT_EQ(t.rate_sixteenths, 8);
  EXPECT_FALSE(SetFrameRate(0, t).ok());
  EXPECT_FALSE(SetFrameRate(300, t).ok());
}

TEST(Quantiser, WorkedExamples) {
  // §5.1: s = 4: 2 -> 0 (dead zone), 3 -> 1, 6 -> 2 (tie rounds up), negative mirrored.
  EXPECT_EQ(Quantise(2, 4), 0);
  EXPECT_EQ(Quantise(3, 4), 1);
  EXPECT_EQ(Quantise(6, 4), 2);
  EXPECT_EQ(Quantise(10, 4), 3);
  EXPECT_EQ(Quantise(-3, 4), -1);
  EXPECT_EQ(Quantise(-2, 4), 0);
  EXPECT_EQ(Quantise(17, 1), 17);
  EXPECT_EQ(Quantise(-9, 0), -9);
  EXPECT_EQ(Dequantise(-3, 4), -12);
  EXPECT_EQ(Dequantise(-3, 0), -3);
}

TEST(Ranges, CodesAndSmallestCode) {
  EXPECT_EQ(RangeFromCode(31, 0), 1860);
  EXPECT_EQ(RangeFromCode(31, 1), 1860);
  EXPECT_EQ(RangeFromCode(1, 4), 15);
  EXPECT_EQ(RangeFromCode(1, 31), 1);   // trunc(60 / 31)
  EXPECT_EQ(RangeFromCode(7, 31), 13);  // trunc(420 / 31)
  EXPECT_EQ(SmallestRangeCode(0, 1), 0);
  EXPECT_EQ(SmallestRangeCode(60, 1), 1);
  EXPECT_EQ(SmallestRangeCode(61, 1), 2);
  EXPECT_EQ(SmallestRangeCode(14, 31), 8);  // 7 gives 13, 8 gives 15
  EXPECT_EQ(SmallestRangeCode(1861, 0), -1);
}

TEST(Ranges, DefaultReloadAndHighLevelBound) {
  RangeState r;
  EXPECT_EQ(r.high_level_bound(), 63);
  EXPECT_TRUE(r.BeginIntraPlane(2));  // FAP 4 starts at 0/0
  EXPECT_EQ(r.intra(3).max, 540);    // 1080 / 2
  EXPECT_EQ(r.pred(5).min, -300);    // 600 / 2
  EXPECT_EQ(r.intra(63).max, 360);   // D's 680 rounded up to 720, / 2
  EXPECT_EQ(r.high_level_bound(), 32);  // (63 + 1) / 2
  // FAP 4 sent as I 0/0: the next intra plane reloads everything.
  MinMaxSets s;
  s.present = {true, true, false, false};
  FapMask mask;
  mask.set(3);  // FAP 4
  mask.set(2);  // FAP 3, codes 0/0 as well
  r.ApplyMinMax(s, mask, 2);
  EXPECT_EQ(r.intra(3).max, 0);
  EXPECT_EQ(r.pred(3).max, 180);  // P sets not sent: unchanged
  EXPECT_TRUE(r.BeginIntraPlane(4));
  EXPECT_EQ(r.intra(3).max, 270);
  EXPECT_EQ(r.high_level_bound(), 16);
  // Not 0/0 any more: a new fap_quant keeps the old, unscaled ranges; q = 0 keeps M.
  EXPECT_FALSE(r.BeginIntraPlane(1));
  EXPECT_EQ(r.intra(3).max, 270);
  EXPECT_EQ(r.high_level_bound(), 63);
  EXPECT_FALSE(r.BeginIntraPlane(0));
  EXPECT_EQ(r.high_level_bound(), 63);
  EXPECT_FALSE(r.BeginIntraPlane(8));
  EXPECT_EQ(r.high_level_bound(), 8);  // (63 + 4) / 8
  EXPECT_FALSE(r.BeginIntraPlane(0));
  EXPECT_EQ(r.high_level_bound(), 8);  // fap_quant 0 leaves M as it was (§4.3, §10.7)
}

TEST(Syntax, MaskTypeChoice) {
  FapMask mask;
  for (int fap = 3; fap <= 18; ++fap) mask.set(static_cast<size_t>(fap - 1));  // group 2 full
  mask.set(18);                                                                   // FAP 19 of group 3
  const auto types = ChooseMaskTypes(mask, kGroupMask, false);
  EXPECT_EQ(types[1], kGroupAbsent);
  EXPECT_EQ(types[2], kGroupAll);
  EXPECT_EQ(types[3], kGroupMask);
  EXPECT_EQ(ChooseMaskTypes(mask, kGroupMaskInterpolate, true)[2], kGroupMaskInterpolate);
}

}  // namespace
}  // namespace fba::codec
