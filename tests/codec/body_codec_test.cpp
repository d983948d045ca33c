// The body side of the codec (fba-bap.md): the worked example of §3.7 byte for byte, body-only
// and face + body round trips within the quantiser's bound, every legal mask type, both BQP
// tables, the range limits of §3.5, the refusals, and the decoder's body errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "body_test_util.h"
#include "codec_test_util.h"
#include "test_seed.h"

namespace fba::codec {
namespace {

BapMask EveryMaskType() {
  // Group 1 full (type 3), groups 2, 6, 19 and 20 partial (type 1), the others absent (type 0).
  return BapMaskRange(1, 3) | BapMaskOf({4, 14, 32, 38, 42, 181, 184, 186, 190, 208});
}

std::string Hex(const std::vector<uint8_t>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < bytes.size(); ++i) {
    if (i % 16 == 0 && i > 0) out += '\n';
    else if (i > 0) out += ' ';
    out += digits[bytes[i] >> 4];
    out += digits[bytes[i] & 15];
  }
  return out;
}

TEST(BodyCodec, WorkedExampleOfSection37) {
  // Body-only, D's table, bap_quant 1, only BAP 184 masked, all four codes 31, no frame rate,
  // no time code, no skip: plane 1 intra 0, plane 2 P 5000 (level 29, reconstruction 4930).
  BapTrack track;
  for (const int32_t v : {0, 5000}) {
    BapFrame f;
    f.set(184, v);
    track.frames.push_back(f);
  }
  EncoderOptions opt;
  opt.bap_quant = 1;
  opt.ranges = RangeChoice::kFull;
  opt.send_frame_rate = false;
  auto enc = EncodeBodyTrack(track, opt);
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  const std::string expected =
      "00 00 01 ba c0 32 49 24 92 49 24 92 51 24 92 1f\n"
      "ff ff ff ff ff ff ff ff ff ff ff ff ff ff ff ff\n"
      "ff ff ff ff ff ff ff ff ff ff ff ff ff ff ff ff\n"
      "ff ff ff ff ff ff ff ff ff ff ff fe ff f4 7e 03\n"
      "00 00 01 b1";
  EXPECT_EQ(Hex(enc->bytes), expected);
  ASSERT_EQ(enc->planes.size(), 2u);
  EXPECT_EQ(enc->planes[0].bits, 460u);
  EXPECT_EQ(enc->planes[1].bits, 17u);
}

TEST(BodyCodec, RoundTripsWithinHalfAStep) {
  const std::vector<BapMask> masks = {EveryMaskType(), BapMaskRange(1, 186), BapMaskRange(1, 296), BapMask{}};
  for (const BapMask& mask : masks) {
    for (const BqpTable table : {BqpTable::kReference, BqpTable::kStandard}) {
      for (const int q : {1, 4, 31}) {
        for (const int period : {1, 25, 1000}) {
          SCOPED_TRACE("mask " + std::to_string(mask.count()) + " table " + std::string(BqpTableName(table)) + " q" +
                       std::to_string(q) + " period " + std::to_string(period));
          // The standard table's BQP 64 holds only about +-1.19 rad: keep within it.
          const BapTrack in = SmoothBody(11, 60, mask, table == BqpTable::kStandard ? 0.5 : 1.0);
          EncoderOptions opt;
          opt.bap_quant = q;
          opt.bqp_table = table;
          opt.intra_period = period;
          auto enc = EncodeBodyTrack(in, opt);
          ASSERT_TRUE(enc.ok()) << enc.status().message();
          DecoderOptions dopt;
          dopt.bqp_table = table;
          const DecodeResult r = DecodeStream(enc->bytes, dopt);
          ASSERT_TRUE(r.error.ok()) << r.error.message();
          EXPECT_TRUE(r.end_code);
          EXPECT_TRUE(r.track.frames.empty());  // no face data
          EXPECT_EQ(r.body_track.fps, 25);
          ExpectWithinStep(in, r.body_track, q, table);
          // One byte at a time gives the same frames (constant-memory streaming).
          StreamDecoder dec(dopt);
          DecodedFrame f;
          size_t frames = 0, pushed = 0;
          for (;;) {
            auto ev = dec.Next(f);
            ASSERT_TRUE(ev.ok()) << ev.status().message();
            if (*ev == DecodeEvent::kEndOfStream) break;
            if (*ev == DecodeEvent::kNeedMoreData) {
              if (pushed < enc->bytes.size()) dec.Push(std::span(enc->bytes).subspan(pushed++, 1));
              else dec.PushEnd();
              continue;
            }
            // Planes come at their frame slots; the track repeats the held frame in the slots
            // skip_static skipped.
            ASSERT_LT(static_cast<size_t>(f.plane.frame_index), r.body_track.frames.size());
            ASSERT_EQ(f.body, r.body_track.frames[static_cast<size_t>(f.plane.frame_index)]) << "plane " << frames;
            ++frames;
          }
          EXPECT_EQ(frames, enc->planes.size());
          EXPECT_EQ(r.body_track.frames.size(), in.frames.size());
        }
      }
    }
  }
}

TEST(BodyCodec, LosslessAtBapQuant0WithinItsRange) {
  // bap_quant 0: unquantised, scaler 1, code 31 holds +-1860 (fba-bap.md §3.3).
  BapTrack in = SmoothBody(5, 40, EveryMaskType(), 0.009);
  EncoderOptions opt;
  opt.bap_quant = 0;
  auto enc = EncodeBodyTrack(in, opt);
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  const DecodeResult r = DecodeStream(enc->bytes);
  ASSERT_TRUE(r.error.ok()) << r.error.message();
  ASSERT_EQ(r.body_track.frames.size(), in.frames.size());
  for (size_t i = 0; i < in.frames.size(); ++i) EXPECT_EQ(r.body_track.frames[i], in.frames[i]) << i;
  // An intra value beyond +-1860 cannot be coded at all at bap_quant 0.
  in.frames[0].set(32, 1861);
  auto refused = EncodeBodyTrack(in, opt);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kOutOfRange);
}

TEST(BodyCodec, TheLimitsOfSection35) {
  // With code 31 the largest intra level is L = trunc(1860 / scaler). The plain quantiser
  // reaches (L + 1) * qstep - 1 - trunc(qstep / 2) (the spec's table); our encoder, which takes
  // either level of a half-step tie, reaches L * qstep + trunc(qstep / 2), one more for an even
  // step, still within trunc(qstep / 2).
  struct Limit {
    int bap;
    int q;
    BqpTable table;
    int32_t plain_max;  // fba-bap.md §3.5
  };
  for (const Limit& l : {Limit{32, 1, BqpTable::kReference, 316284}, Limit{181, 1, BqpTable::kReference, 3720},
                         Limit{123, 1, BqpTable::kReference, 952575}, Limit{200, 8, BqpTable::kReference, 1854},
                         Limit{32, 1, BqpTable::kStandard, 119071}, Limit{4, 31, BqpTable::kStandard, 235711},
                         Limit{33, 31, BqpTable::kReference, 313054}}) {
    SCOPED_TRACE("BAP " + std::to_string(l.bap) + " q" + std::to_string(l.q));
    const int64_t step = BapStep(l.bap, l.q, l.table);
    const int64_t level = 31 * 60 / BapPredScale(l.q);
    EXPECT_EQ((level + 1) * step - 1 - step / 2, l.plain_max);
    const int32_t max = static_cast<int32_t>(level * step + step / 2);
    for (const int sign : {1, -1}) {
      BapTrack t;
      t.frames.resize(1);
      t.frames[0].set(l.bap, sign * max);
      EncoderOptions opt;
      opt.bap_quant = l.q;
      opt.bqp_table = l.table;
      auto ok = EncodeBodyTrack(t, opt);
      ASSERT_TRUE(ok.ok()) << ok.status().message();
      DecoderOptions d;
      d.bqp_table = l.table;
      const DecodeResult r = DecodeStream(ok->bytes, d);
      ASSERT_TRUE(r.error.ok()) << r.error.message();
      EXPECT_LE(std::abs(r.body_track.frames[0].value(l.bap) - sign * max), step / 2);
      t.frames[0].set(l.bap, sign * (max + 1));
      opt.source_name = "big.bap";
      auto refused = EncodeBodyTrack(t, opt);
      ASSERT_FALSE(refused.ok());
      EXPECT_EQ(refused.status().code(), StatusCode::kOutOfRange);
      const std::string& m = refused.status().message();
      EXPECT_NE(m.find("big.bap: frame 0: BAP " + std::to_string(l.bap) + " (" + std::string(Bap(l.bap).name) +
                       ") value " + std::to_string(sign * (max + 1)) + " needs intra level"),
                std::string::npos)
          << m;
      EXPECT_NE(m.find("(no 5-bit range code reaches it at bap_quant " + std::to_string(l.q) + " with the " +
                       std::string(BqpTableName(l.table)) + " BQP table)"),
                std::string::npos)
          << m;
    }
  }
}

TEST(BodyCodec, AJumpNoPredictionCanCarryStartsAnIntraPlane) {
  // VREng's test.bap: 314159 then -296705, a P difference of 610864 (fba-bap.md §3.5).
  BapTrack t;
  for (const int32_t v : {0, 150000, 314159, -296705, -290000}) {
    BapFrame f;
    f.set(184, v);
    t.frames.push_back(f);
  }
  auto enc = EncodeBodyTrack(t, {});
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  ASSERT_EQ(enc->planes.size(), 5u);
  EXPECT_TRUE(enc->planes[0].intra);
  EXPECT_FALSE(enc->planes[2].intra);
  EXPECT_TRUE(enc->planes[3].intra);
  EXPECT_FALSE(enc->planes[4].intra);
  const DecodeResult r = DecodeStream(enc->bytes);
  ASSERT_TRUE(r.error.ok());
  ExpectWithinStep(t, r.body_track, 1, BqpTable::kReference);
}

TEST(BodyCodec, MaskChangesStartIntraPlanes) {
  BapTrack t = SmoothBody(3, 30, BapMaskRange(32, 47));
  for (size_t i = 10; i < 20; ++i) t.frames[i].clear(40);
  t.frames[25] = BapFrame{};  // an empty mask: every group type 0, the segment is "01"
  t.frames[25].frame_number = 25;
  auto enc = EncodeBodyTrack(t, {});
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  for (const size_t intra : {0u, 10u, 20u, 25u, 26u}) EXPECT_TRUE(enc->planes[intra].intra) << intra;
  EXPECT_FALSE(enc->planes[11].intra);
  const DecodeResult r = DecodeStream(enc->bytes);
  ASSERT_TRUE(r.error.ok()) << r.error.message();
  ExpectWithinStep(t, r.body_track, 1, BqpTable::kReference);
  EXPECT_TRUE(r.frames[25].body.mask.none());
  EXPECT_EQ(r.frames[25].plane.active_baps, 0);
}

TEST(BodyCodec, FaceAndBodyInOnePlane) {
  const FapTrack face = testing::SmoothTrack(21, 50, testing::RangeMask(3, 30) | testing::MaskOf({1, 48, 49}));
  const BapTrack body = SmoothBody(22, 50, EveryMaskType());
  for (const int period : {1, 7, 1000}) {
    SCOPED_TRACE("period " + std::to_string(period));
    EncoderOptions opt;
    opt.intra_period = period;
    opt.fap_quant = 2;
    opt.bap_quant = 4;
    auto enc = EncodeTracks(face, body, opt);
    ASSERT_TRUE(enc.ok()) << enc.status().message();
    const DecodeResult r = DecodeStream(enc->bytes);
    ASSERT_TRUE(r.error.ok()) << r.error.message();
    ASSERT_EQ(r.frames.size(), 50u);
    for (const DecodedFrame& f : r.frames) {
      EXPECT_EQ(f.plane.object_mask, kObjectMaskFaceAndBody);
      EXPECT_GT(f.plane.body_bit_offset, f.plane.bit_offset);
      EXPECT_EQ(f.plane.bap_quant, 4);
      EXPECT_EQ(f.plane.fap_quant, 2);
    }
    ExpectWithinStep(body, r.body_track, 4, BqpTable::kReference);
    ASSERT_EQ(r.track.frames.size(), face.frames.size());
    for (size_t i = 0; i < face.frames.size(); ++i) {
      for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
        if (face.frames[i].has(fap)) {
          ASSERT_LE(std::abs(face.frames[i].value(fap) - r.track.frames[i].value(fap)), FapStep(fap, 2) / 2);
        }
      }
    }
  }
}

TEST(BodyCodec, TheOtherTableDecodesScaledAsTheSpecSays) {
  // fba-bap.md §3.7: with the standard table, 5000 is level 78 (BQP 64); D's table reads it
  // as 78 * 170 = 13260.
  BapTrack t;
  for (const int32_t v : {0, 5000}) {
    BapFrame f;
    f.set(184, v);
    t.frames.push_back(f);
  }
  EncoderOptions opt;
  opt.bqp_table = BqpTable::kStandard;
  opt.ranges = RangeChoice::kFull;
  auto enc = EncodeBodyTrack(t, opt);
  ASSERT_TRUE(enc.ok());
  const DecodeResult wrong = DecodeStream(enc->bytes);  // the reference table, the default
  ASSERT_TRUE(wrong.error.ok());
  EXPECT_EQ(wrong.body_track.frames[1].value(184), 13260);
  DecoderOptions d;
  d.bqp_table = BqpTable::kStandard;
  EXPECT_EQ(DecodeStream(enc->bytes, d).body_track.frames[1].value(184), 4992);
}

}  // namespace
}  // namespace fba::codec
