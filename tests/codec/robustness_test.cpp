// Hostile streams (GitHub issue 7): inputs built to make the decoder loop, allocate, overflow
// or disagree with itself. Each must end cleanly (frames, or an error naming bit and plane),
// with memory bounded by the bits actually present, never by what the stream claims, and with
// streaming decoding giving exactly what whole-buffer decoding gives.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <utility>
#include <random>
#include <string>
#include <vector>

#include "codec/bit_io.h"
#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec_test_util.h"
#include "conformance/vector_defs.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "robustness_util.h"

namespace fba::codec {
namespace {

using testing::AsBytes;
using testing::DecodeInChunks;
using testing::ExpectStreamedEqualsWhole;
using testing::RangeMask;
using testing::SmoothTrack;

DecoderOptions Named(const std::string& name, bool resync = false) {
  DecoderOptions o;
  o.source_name = name;
  o.resync = resync;
  return o;
}

std::vector<uint8_t> StartCodeThen(size_t count, uint8_t fill) {
  std::vector<uint8_t> s = {0x00, 0x00, 0x01, 0xBA};
  s.resize(4 + count, fill);
  return s;
}

// Object start code, then an intra plane header up to its skip_frames flag (set), then
// `chunks` chunks of 15 and a final chunk `last` (< 15; none if last < 0); then zeros.
std::vector<uint8_t> SkipChainStream(uint64_t chunks, int last, size_t zero_tail_bytes) {
  BitWriter w;
  w.PutBits(kObjectStartCode, 32);
  w.PutBits(0b1'01'0'0'1, 6);  // is_intra, object mask 1, no frame rate, no time code, skip_frames
  for (uint64_t i = 0; i < chunks; ++i) w.PutBits(15, 4);
  if (last >= 0) w.PutBits(static_cast<uint32_t>(last), 4);
  for (size_t i = 0; i < zero_tail_bytes; ++i) w.PutBits(0, 8);
  return w.bytes();
}

// ---- skip chains ----------------------------------------------------------------------------

TEST(HostileStream, EndlessSkipChainStopsAtTheSkipLimit) {
  // 1.5 M chunks of 15 (6 Mbit) and no end: the chain exceeds kMaxFramesToSkip after
  // 1 118 482 chunks and must stop right there, whatever follows.
  const uint64_t limit_chunks = kMaxFramesToSkip / 15 + 1;
  const std::vector<uint8_t> stream = SkipChainStream(1'500'000, -1, 0);
  const DecodeResult whole = DecodeStream(stream, Named("skip.fba"));
  ASSERT_FALSE(whole.error.ok());
  const std::string& msg = whole.error.message();
  EXPECT_EQ(msg, "skip.fba: bit " + std::to_string(38 + 4 * limit_chunks) +
                     " (plane 0): number_of_frames_to_skip exceeds 16777216")
      << msg;
  EXPECT_TRUE(whole.frames.empty());

  // Streaming buffers the chain (input really sent, not claimed), and at most half as much
  // again while it waits for the chain to end, never the whole megabyte of a longer chain.
  const size_t chain_bytes = (38 + 4 * limit_chunks) / 8 + 1;
  const std::vector<uint8_t> longer = SkipChainStream(2'000'000, -1, 0);
  for (const size_t chunk : {size_t{4096}, size_t{1}}) {
    SCOPED_TRACE(chunk);
    const auto s = DecodeInChunks(longer, chunk, Named("skip.fba"));
    EXPECT_EQ(s.error.message(), msg);
    EXPECT_LE(s.bytes_pushed, chain_bytes * 3 / 2 + chunk + 16);
    EXPECT_LE(s.peak_buffered, chain_bytes * 3 / 2 + chunk + 16);
  }
}

TEST(HostileStream, SkipChainOfMoreThanTheLimitIsRefusedExactlyAtTheLimit) {
  // Exactly the limit (1 118 481 x 15 + 1 = 2^24) is legal; one frame more is not.
  const uint64_t full = kMaxFramesToSkip / 15;
  const int rest = static_cast<int>(kMaxFramesToSkip - 15 * static_cast<int64_t>(full));
  std::vector<uint8_t> at_limit = SkipChainStream(full, rest, 64);
  const DecodeResult a = DecodeStream(at_limit, Named("s.fba"));
  ASSERT_FALSE(a.error.ok());
  // The header parses; what fails is the (zero) data after it, not the skip count.
  EXPECT_EQ(a.error.message().find("number_of_frames_to_skip"), std::string::npos) << a.error.message();
  const DecodeResult b = DecodeStream(SkipChainStream(full, rest + 1, 64), Named("s.fba"));
  ASSERT_FALSE(b.error.ok());
  EXPECT_NE(b.error.message().find("number_of_frames_to_skip exceeds 16777216"), std::string::npos)
      << b.error.message();
}

TEST(HostileStream, LargestSkipsKeepFrameIndexAndTimeExact) {
  // Two maximal skips in a real stream: the frame index and time are exact int64 / double
  // arithmetic, far from any overflow (an index grows by at most 2^24 per 4.5 Mbit of input).
  FapTrack track = SmoothTrack(7, 6, testing::MaskOf({3, 4, 5, 14, 15, 16}), 50);
  auto enc = Encoder::Create(EncoderOptions{.fap_quant = 0, .intra_period = 3, .fps = 25.0});
  ASSERT_TRUE(enc.ok());
  for (size_t i = 0; i < track.frames.size(); ++i) {
    FrameExtras x;
    x.frames_to_skip = (i == 1 || i == 4) ? kMaxFramesToSkip : (i == 3 ? 1000 : 0);
    ASSERT_TRUE(enc->AddFrame(track.frames[i], x).ok());
  }
  ASSERT_TRUE(enc->Finish().ok());
  const std::vector<uint8_t> bytes = enc->TakeBytes();
  auto other = Encoder::Create({});
  ASSERT_TRUE(other.ok());
  EXPECT_FALSE(other->AddFrame(track.frames[0], {.frames_to_skip = kMaxFramesToSkip + 1}).ok());

  DecoderOptions gaps = Named("big-skip.fba");
  gaps.output.fill_skipped = false;
  const DecodeResult r = DecodeStream(bytes, gaps);
  ASSERT_TRUE(r.error.ok()) << r.error.message();
  ASSERT_EQ(r.frames.size(), 6u);
  constexpr int64_t kMax = kMaxFramesToSkip;
  // The skips of frames 1, 3 and 4 follow them (D's semantics).
  const int64_t expected_index[] = {0, 1, 2 + kMax, 3 + kMax, 4 + kMax + 1000, 5 + 2 * kMax + 1000};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(r.frames[i].plane.frame_index, expected_index[i]) << i;
    EXPECT_EQ(r.frames[i].frame.frame_number, expected_index[i]) << i;
    EXPECT_DOUBLE_EQ(r.frames[i].plane.time_seconds, static_cast<double>(expected_index[i]) / 25.0) << i;
  }
  testing::ExpectSameFaps(track, r.track);
  ExpectStreamedEqualsWhole(bytes, gaps, {4096});
  // Filled, these skips would be 33 M frames: the track builder stops with a clear error.
  const DecodeResult filled = DecodeStream(bytes, Named("big-skip.fba"));
  EXPECT_EQ(filled.error.code(), StatusCode::kOutOfRange);
  EXPECT_NE(filled.error.message().find("big-skip.fba: filling the 16777216 frames skipped"), std::string::npos)
      << filled.error.message();
  EXPECT_NE(filled.error.message().find("--keep-gaps"), std::string::npos);
  EXPECT_LE(filled.track.frames.size(), static_cast<size_t>(kMaxFilledTrackFrames));
}

// ---- the largest alphabets ------------------------------------------------------------------

FapTrack ExtremeTrack(uint32_t seed, int frames) {
  // Every low-level FAP, values at and near +-1860 (the largest lossless range code), P
  // deltas as large as the P range allows.
  std::mt19937 rng(seed);
  FapTrack t;
  t.fps = 25;
  for (int i = 0; i < frames; ++i) {
    FapFrame f;
    f.frame_number = i;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      const int v = (i + fap) % 2 ? 1860 - static_cast<int>(rng() % 4) : -1860 + static_cast<int>(rng() % 4);
      f.set(fap, v);
    }
    t.frames.push_back(f);
  }
  return t;
}

TEST(HostileStream, LargestAlphabetsAtQuantZeroStayBounded) {
  const FapTrack track = ExtremeTrack(3, 40);
  for (const int period : {1, 1000}) {
    SCOPED_TRACE(period);
    EncoderOptions opt;
    opt.fap_quant = 0;
    opt.intra_period = period;
    opt.ranges = RangeChoice::kFull;  // code 31 for every set: 3721-symbol I and P alphabets
    const std::vector<uint8_t> bytes = testing::EncodeOrDie(track, opt);
    const DecodeResult r = DecodeStream(bytes);
    ASSERT_TRUE(r.error.ok()) << r.error.message();
    testing::ExpectSameFaps(track, r.track);
    for (const size_t chunk : {size_t{1}, size_t{5}}) {
      const auto s = DecodeInChunks(bytes, chunk, {});
      ASSERT_TRUE(s.error.ok()) << s.error.message();
      ASSERT_EQ(s.frames.size(), track.frames.size());
      // A maximal plane is about 1.6 kbit; the decoder keeps a few of them at most.
      EXPECT_LT(s.peak_buffered, 8192u);
    }
  }
}

TEST(HostileStream, RandomDataBehindMaximalHeadersEndsCleanly) {
  // A valid intra header with every FAP masked and code 31 everywhere, then random bits: the
  // arithmetic decoder runs over the largest models on garbage. Every run ends with frames or
  // an error naming bit and plane, and streaming agrees with whole-buffer decoding.
  std::mt19937 rng(99);
  for (int trial = 0; trial < 24; ++trial) {
    SCOPED_TRACE(trial);
    conformance::RawStream s;
    FapMask mask = RangeMask(3, kNumFaps);
    if (trial % 3 == 1) mask |= testing::MaskOf({1, 2});
    PlaneHeader h = conformance::IntraHeader(trial % 2 ? 0 : 31, mask);
    h.face.minmax.present = {true, true, true, true};
    for (auto& set : h.face.minmax.codes) set.fill(kMaxRangeCode);
    s.Header(h);
    for (int i = 0; i < 400; ++i) s.bits().PutBits(rng() & 0xFF, 8);
    const std::vector<uint8_t> bytes = s.Finish();
    const DecodeResult r = DecodeStream(bytes, Named("rand.fba"));
    if (!r.error.ok()) {
      EXPECT_EQ(r.error.message().rfind("rand.fba: bit ", 0), 0u) << r.error.message();
      EXPECT_NE(r.error.message().find("(plane "), std::string::npos) << r.error.message();
    }
    ExpectStreamedEqualsWhole(bytes, Named("rand.fba"), {1, 7});
    ExpectStreamedEqualsWhole(bytes, Named("rand.fba", true), {3});
  }
}

// ---- constant bytes ---------------------------------------------------------------------------

TEST(HostileStream, ZerosAndOnesGiveTheirErrorAtBitZero) {
  for (const uint8_t fill : {uint8_t{0x00}, uint8_t{0xFF}}) {
    for (const size_t len : {size_t{0}, size_t{1}, size_t{3}, size_t{4}, size_t{5}, size_t{100}}) {
      SCOPED_TRACE(std::to_string(fill) + " x " + std::to_string(len));
      const std::vector<uint8_t> bytes(len, fill);
      for (const bool resync : {false, true}) {
        const DecodeResult r = DecodeStream(bytes, Named("c.fba", resync));
        ASSERT_FALSE(r.error.ok());  // resync never applies before the object start code
        if (len < 4) {
          EXPECT_EQ(r.error.message(), "c.fba: bit 0: stream ends before the 32-bit fba_object_start_code (" +
                                           std::to_string(len) + " bytes)");
        } else {
          EXPECT_EQ(r.error.message(), std::string("c.fba: bit 0: bad start code ") +
                                           (fill ? "0xFFFFFFFF" : "0x00000000") +
                                           ", expected fba_object_start_code 0x000001BA (or the old 0x00000101)");
        }
        ExpectStreamedEqualsWhole(bytes, Named("c.fba", resync), {1, 3});
      }
    }
  }
}

TEST(HostileStream, MegabyteOfZerosOrOnesAfterTheStartCode) {
  struct Case {
    uint8_t fill;
    const char* error;
    size_t read;  // what streaming reads before failing
  };
  // All ones: an intra face + body plane whose skip_frames chain of 15s runs until its sum
  // passes the cap (2^24 frames, 4473964 bits): a plane that long is buffered whole.
  const Case cases[] = {
      {0x00, "c.fba: bit 33 (plane 0): fba_object_mask 0: a plane with neither FAPs nor BAPs", 8192},
      {0xFF, "c.fba: bit 4473997 (plane 0): number_of_frames_to_skip exceeds 16777216", 561152},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.error);
    const std::vector<uint8_t> bytes = StartCodeThen(1u << 20, c.fill);
    const DecodeResult strict = DecodeStream(bytes, Named("c.fba"));
    EXPECT_EQ(strict.error.message(), c.error);
    // Streaming reads only what it needs before failing.
    const auto s = DecodeInChunks(bytes, 4096, Named("c.fba"));
    EXPECT_EQ(s.error.message(), c.error);
    EXPECT_LE(s.bytes_pushed, c.read);

    // With resync the decoder scans the megabyte for a plane start code, finds none and ends
    // with a warning; it keeps only a few bytes while scanning.
    const DecodeResult loose = DecodeStream(bytes, Named("c.fba", true));
    EXPECT_TRUE(loose.error.ok()) << loose.error.message();
    EXPECT_TRUE(loose.frames.empty());
    ASSERT_EQ(loose.warnings.size(), 2u);
    EXPECT_EQ(loose.warnings[0], std::string(c.error) + "; resynchronising at the next plane start code");
    EXPECT_EQ(loose.warnings[1], "c.fba: no plane start code after the error; stream ends");
    const auto sl = DecodeInChunks(bytes, 4096, Named("c.fba", true));
    EXPECT_TRUE(sl.error.ok());
    EXPECT_EQ(sl.warnings, loose.warnings);
    EXPECT_EQ(sl.bytes_pushed, bytes.size());
    EXPECT_LE(sl.peak_buffered, std::max<size_t>(c.read, 2 * 4096u) + 16);
  }
}

// ---- start codes where they do not belong -------------------------------------------------------

TEST(HostileStream, StartCodeStormWithResyncKeepsMemoryBounded) {
  // 30 000 plane start codes back to back: each "plane" (the first one after the object start
  // code too) is the next start code, which parses as a P plane with object mask 0. With resync
  // every one is an error and a skip to the next; the buffer must not hold the storm, and the
  // warnings must not grow with it.
  std::vector<uint8_t> bytes = {0x00, 0x00, 0x01, 0xBA};
  for (int i = 0; i < 30000; ++i) bytes.insert(bytes.end(), {0x00, 0x00, 0x01, 0xBB});
  const DecodeResult whole = DecodeStream(bytes, Named("storm.fba", true));
  EXPECT_TRUE(whole.frames.empty());
  EXPECT_LE(whole.warnings.size(), 1000u);
  const auto s = DecodeInChunks(bytes, 4096, Named("storm.fba", true));
  EXPECT_EQ(s.resyncs, 30001);
  EXPECT_EQ(s.warnings.size(), whole.warnings.size());
  EXPECT_LE(s.peak_buffered, 3 * 4096u);
}

TEST(HostileStream, WarningsDoNotGrowWithTheStream) {
  // 5 000 valid intra planes, each with a frame rate of 0 (ignored, with a warning) and an old
  // plane start code (accepted, with a warning): the stream decodes, and the decoder keeps a
  // bounded number of warnings, the last of which says that more were left out.
  conformance::RawStream s;
  const FapMask mask = testing::MaskOf({3});
  codec::AcModel model = conformance::Uniform(2 * (Fap(3).default_intra_range / 31) + 1);
  for (int i = 0; i < 5000; ++i) {
    s.bits().StuffToByteBoundary();
    s.bits().PutBits(kOldPlaneStartCode, 32);
    PlaneHeader h = conformance::IntraHeader(31, mask);
    h.temporal.has_frame_rate = true;  // frame_rate 0
    s.Header(h);
    s.Segment({{&model, i % 7}});
  }
  const std::vector<uint8_t> bytes = s.Finish();
  const DecodeResult r = DecodeStream(bytes, Named("w.fba"));
  ASSERT_TRUE(r.error.ok()) << r.error.message();
  EXPECT_EQ(r.frames.size(), 5000u);
  EXPECT_LE(r.warnings.size(), 1000u);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings.back().find("more warnings"), std::string::npos) << r.warnings.back();
  ExpectStreamedEqualsWhole(bytes, Named("w.fba"), {4096});
}

TEST(HostileStream, PlaneThatLeavesInt32DoesNotReachTheHeldOutput) {
  // FAPs 3 and 47 at fap_quant 31. Every P plane adds one step (4 * 31) to FAP 3 and 60 steps
  // (60 * 512 * 31) to FAP 47, which leaves the 32-bit range in P plane 2256 after FAP 3 was
  // already reconstructed. With resync the next plane is an intra plane without FAP 3: its
  // held output must be the last good plane's, 2255 steps, not the failed plane's.
  conformance::RawStream s;
  codec::PlaneHeader h = conformance::IntraHeader(31, testing::MaskOf({3, 47}));
  h.face.minmax.present = {true, true, true, true};
  h.face.minmax.codes[codec::kPredMax][3] = 1;  // P range [0, 1]
  h.face.minmax.codes[codec::kPredMax][47] = 31;  // P range [0, 60]
  s.Header(h);
  codec::AcModel intra = conformance::Uniform(1);
  s.Segment({{&intra, 0}, {&intra, 0}});
  codec::AcModel pred3, pred47;
  pred3.Reset(2, true);
  pred47.Reset(61, true);
  const codec::PlaneHeader p;
  for (int i = 0; i < 2256; ++i) {
    s.Header(p);
    s.Segment({{&pred3, 1}, {&pred47, 60}});
  }
  s.bits().StuffToByteBoundary();
  s.bits().PutBits(codec::kPlaneStartCode, 32);
  s.Header(conformance::IntraHeader(31, testing::MaskOf({47})));
  s.Segment({{&intra, 0}});
  const std::vector<uint8_t> bytes = s.Finish();

  const DecodeResult plain = DecodeStream(bytes, Named("o.fba"));
  ASSERT_EQ(plain.frames.size(), 2256u);  // the intra plane and 2255 P planes
  EXPECT_NE(plain.error.message().find("FAP 47 (tongue_roll) leaves the 32-bit range"), std::string::npos)
      << plain.error.message();
  const int32_t step3 = Fap(3).qp * 31;
  EXPECT_EQ(plain.frames.back().frame.value(3), 2255 * step3);

  const DecodeResult resynced = DecodeStream(bytes, Named("o.fba", true));
  ASSERT_TRUE(resynced.error.ok()) << resynced.error.message();
  ASSERT_EQ(resynced.frames.size(), 2257u);
  EXPECT_FALSE(resynced.frames.back().frame.has(3));
  EXPECT_EQ(resynced.frames.back().frame.value(3), 2255 * step3);
}

// ---- high-level values ----------------------------------------------------------------------

TEST(HostileStream, VisemeNumberDriftingOutOfRangeIsAnError) {
  // An intra plane with viseme_select1 = 14, then a P plane whose difference adds 14 more:
  // 28 is no viseme (no encoder can code it), so the plane is corrupt.
  conformance::RawStream s;
  s.Header(conformance::IntraHeader(1, testing::MaskOf({1})));
  AcModel select = conformance::Uniform(kNumVisemes), blend = conformance::Uniform(64);
  s.Segment({{&select, 14}, {&select, 3}, {&blend, 10}});
  s.bits().PutBits(0, 1);  // viseme_def
  s.Segment({});            // the (empty) low-level segment
  PlaneHeader p;            // P plane, FAPs only, no skip
  s.Header(p);
  AcModel select_diff, blend_diff;
  select_diff.Reset(2 * kNumVisemes - 1, true);
  blend_diff.Reset(2 * 63 + 1, true);
  s.Segment({{&select_diff, 28}, {&select_diff, 14}, {&blend_diff, 63}});
  s.bits().PutBits(0, 1);
  s.Segment({});
  const std::vector<uint8_t> bytes = s.Finish();
  const DecodeResult r = DecodeStream(bytes, Named("v.fba"));
  ASSERT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.frames[0].frame.viseme.select1, 14);
  EXPECT_EQ(r.error.message(), "v.fba: bit " + std::to_string(r.frames[0].plane.bit_offset + r.frames[0].plane.bits) +
                                   " (plane 1): viseme_select1 = 28 is outside 0..14");
}

// A track whose blend and intensities sit at 0 and 63 and in between.
FapTrack WeightsTrack() {
  FapTrack t;
  t.fps = 25;
  for (int i = 0; i < 64; ++i) {
    FapFrame f;
    f.frame_number = i;
    f.mask.set(0);
    f.mask.set(1);
    f.set(3, 10 * i);
    const int w = i % 3 == 0 ? 0 : i % 3 == 1 ? 63 : i;
    f.viseme = {i % kNumVisemes, 2, w, 0};
    f.expression = {i % kNumExpressions, w, 1, 63 - w, 0, 0};
    t.frames.push_back(f);
  }
  return t;
}

TEST(HostileStream, OurStreamsNeverReconstructAWeightAbove63) {
  // With M = (63 + q/2) / q the top level reconstructs to 64 (q = 2, 4, 8, 16), 65 (5, 13) or
  // 66 (6, 11). The encoder takes the level nearest the value within 0..63 instead, so D's own
  // output of our streams, DecodedFrame, stays a valid weight.
  const FapTrack t = WeightsTrack();
  for (int q = 1; q <= 16; ++q) {
    SCOPED_TRACE(q);
    for (const int period : {1, 4, 1000}) {
      auto enc = EncodeTrack(t, {.fap_quant = q, .intra_period = period});
      ASSERT_TRUE(enc.ok()) << enc.status().message();
      const DecodeResult r = DecodeStream(enc->bytes);
      ASSERT_TRUE(r.error.ok()) << r.error.message();
      ASSERT_EQ(r.frames.size(), t.frames.size());
      for (size_t i = 0; i < t.frames.size(); ++i) {
        const FapFrame& d = r.frames[i].frame;
        const FapFrame& in = t.frames[i];
        const std::pair<int, int> weights[] = {{d.viseme.blend, in.viseme.blend},
                                               {d.expression.intensity1, in.expression.intensity1},
                                               {d.expression.intensity2, in.expression.intensity2}};
        for (const auto& [got, want] : weights) {
          ASSERT_GE(got, 0) << i;
          ASSERT_LE(got, kMaxHighLevelWeight) << i;
          // Within one step of the value, and within half a step wherever the top level fits.
          ASSERT_LE(std::abs(got - want), q) << i;
          if (want - q / 2 >= 0 && want + q / 2 <= kMaxHighLevelWeight) {
            ASSERT_LE(std::abs(got - want), q / 2) << i;
          }
        }
        ASSERT_EQ(d.viseme.select1, in.viseme.select1) << i;
        ASSERT_EQ(d.expression.select1, in.expression.select1) << i;
      }
      for (size_t i = 0; i < r.frames.size(); ++i) {
        ASSERT_EQ(r.track.frames[i].viseme, r.frames[i].frame.viseme) << i;  // nothing left to cap
        ASSERT_EQ(r.track.frames[i].expression, r.frames[i].frame.expression) << i;
      }
    }
  }
  // At q = 2 the value 63 codes as 62, the nearest reconstruction that a .fap file can hold.
  auto enc = EncodeTrack(t, {.fap_quant = 2, .intra_period = 1});
  ASSERT_TRUE(enc.ok());
  EXPECT_EQ(DecodeStream(enc->bytes).frames[1].frame.viseme.blend, 62);
}

TEST(HostileStream, DecodedFrameKeepsDsWeightsAndTheFapOutputCapsThem) {
  // Another encoder's intra plane at fap_quant q with every weight at its top level M: D
  // reconstructs M * q, which DecodedFrame keeps; the .fap track caps it at 63.
  for (const auto& [q, top] : {std::pair{2, 64}, {4, 64}, {5, 65}, {6, 66}, {8, 64}, {11, 66}, {13, 65}, {16, 64}}) {
    SCOPED_TRACE(q);
    const int m = HighLevelBound(q);
    ASSERT_EQ(m * q, top);
    conformance::RawStream s;
    s.Header(conformance::IntraHeader(q, testing::MaskOf({1, 2})));
    AcModel select = conformance::Uniform(kNumVisemes), weight = conformance::Uniform(m + 1);
    s.Segment({{&select, 3}, {&select, 4}, {&weight, m}});
    s.bits().PutBits(0, 1);  // viseme_def
    AcModel expression = conformance::Uniform(kNumExpressions);
    s.Segment({{&expression, 1}, {&weight, m}, {&expression, 2}, {&weight, m}});
    s.bits().PutBits(0, 2);  // init_face, expression_def
    s.Segment({});
    const DecodeResult r = DecodeStream(s.Finish(), Named("top.fba"));
    ASSERT_TRUE(r.error.ok()) << r.error.message();
    ASSERT_EQ(r.frames.size(), 1u);
    EXPECT_EQ(r.frames[0].frame.viseme.blend, top);
    EXPECT_EQ(r.frames[0].frame.expression.intensity1, top);
    EXPECT_EQ(r.frames[0].frame.expression.intensity2, top);
    const FapFrame out = FrameForOutput(r.frames[0]);
    EXPECT_EQ(out.viseme.blend, kMaxHighLevelWeight);
    EXPECT_EQ(out.expression.intensity1, kMaxHighLevelWeight);
    EXPECT_EQ(r.track.frames[0].expression.intensity2, kMaxHighLevelWeight);
    auto reread = ReadFapText(WriteFapText(r.track));
    EXPECT_TRUE(reread.ok()) << reread.status().message();
  }
}

// Byte offsets of the byte-aligned 00 00 01 prefixes in `bytes`.
std::vector<size_t> PrefixOffsets(const std::vector<uint8_t>& bytes) {
  std::vector<size_t> out;
  for (auto at = FindStartCodePrefix(bytes, 0); at; at = FindStartCodePrefix(bytes, *at + 1)) out.push_back(*at);
  return out;
}

TEST(HostileStream, EncodedDataNeverEmulatesAStartCode) {
  // A resyncing decoder trusts every byte-aligned 00 00 01: the encoder's output may hold one
  // only at the real start codes. Tracks built to produce long zero runs: constant values (zero
  // P deltas at the middle of the alphabet), values at the bottom of the largest alphabets, and
  // visemes/expressions whose fixed-length flags sit between segments.
  std::vector<std::pair<FapTrack, EncoderOptions>> cases;
  {
    FapTrack t = SmoothTrack(5, 120, RangeMask(3, 68) | testing::MaskOf({1, 2}), 0);
    for (FapFrame& f : t.frames) {
      f.viseme = {0, 0, 0, 0};
      f.expression = {0, 0, 0, 0, 0, 0};
    }
    cases.push_back({t, {.fap_quant = 0, .intra_period = 30, .plane_start_codes = true}});
    cases.push_back({t, {.fap_quant = 0, .intra_period = 30, .ranges = RangeChoice::kFull}});
  }
  {
    FapTrack t;
    for (int i = 0; i < 30; ++i) {
      FapFrame f;
      f.frame_number = i;
      for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) f.set(fap, -1860);
      t.frames.push_back(f);
    }
    cases.push_back({t, {.fap_quant = 0, .intra_period = 1, .ranges = RangeChoice::kFull}});
    cases.push_back({t, {.fap_quant = 0, .intra_period = 7, .plane_start_codes = true, .ranges = RangeChoice::kFull}});
  }
  for (uint32_t seed = 0; seed < 12; ++seed)
    cases.push_back({SmoothTrack(100 + seed, 80, RangeMask(3, 20) | testing::MaskOf({1, 48}), 30),
                     {.fap_quant = static_cast<int>(seed % 4), .intra_period = 10, .plane_start_codes = seed % 2 == 0}});

  for (size_t c = 0; c < cases.size(); ++c) {
    SCOPED_TRACE("case " + std::to_string(c));
    auto enc = EncodeTrack(cases[c].first, cases[c].second);
    ASSERT_TRUE(enc.ok()) << enc.status().message();
    std::vector<size_t> expected = {0};
    for (const EncodedPlane& p : enc->planes)
      if (p.start_code) expected.push_back(static_cast<size_t>(p.bit_offset / 8 + 1));  // after the stuffing
    expected.push_back(enc->bytes.size() - 4);
    EXPECT_EQ(PrefixOffsets(enc->bytes), expected);
  }
}

TEST(HostileStream, ZeroRunInsideCodedDataIsAStuffingError) {
  // Clearing 3 bytes inside an arithmetic-coded segment makes at least 23 zeros in a row
  // there; the de-stuffing reader must call that out (bit offset and plane), not decode on.
  const FapTrack track = SmoothTrack(8, 12, RangeMask(3, 68), 80);
  const std::vector<uint8_t> clean = testing::EncodeOrDie(track, {.fap_quant = 0, .intra_period = 4});
  const DecodeResult ref = DecodeStream(clean);
  ASSERT_TRUE(ref.error.ok());
  int stuffing_errors = 0;
  for (size_t p = 0; p < ref.frames.size(); ++p) {
    const PlaneInfo& info = ref.frames[p].plane;
    // The low-level segment fills the last part of the plane; clear 3 bytes in its middle.
    const uint64_t at_bit = info.bit_offset + info.bits * 2 / 3;
    std::vector<uint8_t> bad = clean;
    for (int k = 0; k < 3; ++k) bad[at_bit / 8 + static_cast<uint64_t>(k)] = 0;
    const DecodeResult r = DecodeStream(bad, Named("z.fba"));
    ASSERT_FALSE(r.error.ok()) << "plane " << p;
    const std::string& msg = r.error.message();
    EXPECT_EQ(msg.rfind("z.fba: bit ", 0), 0u) << msg;
    if (msg.find("start-code emulation: 23 zeros") != std::string::npos) {
      ++stuffing_errors;
      EXPECT_NE(msg.find("(plane " + std::to_string(p) + ")"), std::string::npos) << msg;
    }
    EXPECT_LE(r.frames.size(), p + 1);
  }
  EXPECT_GE(stuffing_errors, static_cast<int>(ref.frames.size()) / 2);
}

// ---- streaming equals whole-buffer decoding ---------------------------------------------------

TEST(StreamingEqualsWhole, EveryConformanceVectorInEveryChunking) {
  for (const conformance::Vector& v : conformance::BuildVectors()) {
    SCOPED_TRACE(v.name);
    for (const bool resync : {false, true}) ExpectStreamedEqualsWhole(v.bytes, Named(v.name, resync), {1, 3, 4, 64});
  }
}

TEST(StreamingEqualsWhole, ResyncLandingOnAPartlyBufferedPlane) {
  // A resync that finds a plane start code whose plane is not yet fully buffered must pick
  // that plane up again when more input arrives (found by the stream_decoder fuzz target:
  // with 4-byte chunks the decoder lost the start code and misparsed the plane).
  const FapTrack track = SmoothTrack(31, 40, RangeMask(3, 26) | RangeMask(48, 50), 80);
  const std::vector<uint8_t> clean =
      testing::EncodeOrDie(track, {.fap_quant = 1, .intra_period = 10, .plane_start_codes = true});
  for (size_t byte = 40; byte < clean.size() - 8; byte += 23) {
    SCOPED_TRACE(byte);
    std::vector<uint8_t> bad = clean;
    bad[byte] ^= 0x5A;
    ExpectStreamedEqualsWhole(bad, Named("r.fba", true), {1, 4, 13});
  }
}

TEST(StreamingEqualsWhole, FuzzFoundResyncCrasher) {
  // The minimized input of tests/fuzz/crashers/stream_decoder/: flags byte 0x83 (resync,
  // 4-byte chunks), then the stream.
  const std::string path = std::string(FBA_SOURCE_DIR) + "/tests/fuzz/crashers/stream_decoder/resync_chunked_stream";
  const auto file = ReadWholeFile(path);
  ASSERT_TRUE(file.ok()) << file.status().message();
  ASSERT_GT(file->size(), 1u);
  const std::string stream = file->substr(1);
  const DecodeResult whole = DecodeStream(stream, Named("f.fba", true));
  EXPECT_EQ(whole.frames.size(), 20u);
  ExpectStreamedEqualsWhole(AsBytes(stream), Named("f.fba", true), {4, 1, 2, 3, 5, 8, 64});
}

}  // namespace
}  // namespace fba::codec
