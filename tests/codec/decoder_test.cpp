// Decoder robustness: truncation at every length, corruption, resync, constant memory, the
// encoder's streaming output and the guards against D's byte-aligned peeks.
#include <gtest/gtest.h>

#include <random>

#include "codec_test_util.h"

namespace fba::codec {
namespace {

using testing::ExpectSameFaps;
using testing::MaskOf;
using testing::RangeMask;
using testing::SmoothTrack;

FapMask Face() { return RangeMask(3, 26) | RangeMask(31, 38) | RangeMask(48, 50); }

std::string AsString(const std::vector<uint8_t>& b) { return std::string(b.begin(), b.end()); }

TEST(Decoder, TruncationAtEveryLengthIsACleanError) {
  const FapTrack track = SmoothTrack(21, 25, Face(), 100);
  EncoderOptions opt;
  opt.intra_period = 10;
  const std::string stream = AsString(testing::EncodeOrDie(track, opt));
  const DecodeResult full = DecodeStream(stream);
  ASSERT_TRUE(full.error.ok());
  for (size_t len = 0; len < stream.size(); ++len) {
    SCOPED_TRACE(len);
    DecoderOptions d;
    d.source_name = "cut.fba";
    const DecodeResult r = DecodeStream(std::string_view(stream).substr(0, len), d);
    ASSERT_FALSE(r.error.ok());
    const std::string& msg = r.error.message();
    EXPECT_EQ(msg.rfind("cut.fba: bit ", 0), 0u) << msg;
    if (len >= 4) {
      EXPECT_NE(msg.find("(plane "), std::string::npos) << msg;
    }
    ASSERT_LE(r.track.frames.size(), full.track.frames.size());
    for (size_t i = 0; i < r.track.frames.size(); ++i) ASSERT_EQ(r.track.frames[i], full.track.frames[i]);
  }
}

TEST(Decoder, CorruptedStreamsNeverCrash) {
  const FapTrack track = SmoothTrack(22, 30, Face() | MaskOf({1, 2}), 100);
  EncoderOptions opt;
  opt.intra_period = 8;
  opt.plane_start_codes = true;
  const std::string stream = AsString(testing::EncodeOrDie(track, opt));
  std::mt19937 rng(12345);
  int errors = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string bad = stream;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < flips; ++i) bad[rng() % bad.size()] ^= static_cast<char>(1u << (rng() % 8));
    for (bool resync : {false, true}) {
      DecoderOptions d;
      d.resync = resync;
      const DecodeResult r = DecodeStream(bad, d);
      if (!r.error.ok()) {
        ++errors;
        EXPECT_NE(r.error.message().find("bit "), std::string::npos) << r.error.message();
      }
    }
  }
  EXPECT_GT(errors, 100);  // most corruption is caught (markers, start codes, range checks)
}

TEST(Decoder, ResyncSkipsToTheNextPlaneStartCode) {
  const FapTrack track = SmoothTrack(23, 60, Face(), 50);
  EncoderOptions opt;
  opt.intra_period = 10;
  opt.plane_start_codes = true;
  opt.fap_quant = 0;
  std::string stream = AsString(testing::EncodeOrDie(track, opt));
  // Make plane 10's fba_object_mask 0 (a plane with nothing in it): bit 2 of the plane after its
  // start code.
  size_t found = 0, code_at = 0;
  for (size_t i = 4; i + 3 < stream.size() && found < 2; ++i)
    if (stream[i] == 0 && stream[i + 1] == 0 && stream[i + 2] == 1 && static_cast<uint8_t>(stream[i + 3]) == 0xBB) {
      ++found;
      code_at = i;
    }
  ASSERT_EQ(found, 2u);
  stream[code_at + 4] = static_cast<char>(stream[code_at + 4] & ~0x20);

  const DecodeResult strict = DecodeStream(stream, {.source_name = "r.fba"});
  ASSERT_FALSE(strict.error.ok());
  EXPECT_NE(strict.error.message().find("(plane 10)"), std::string::npos) << strict.error.message();
  EXPECT_EQ(strict.track.frames.size(), 10u);

  const DecodeResult resync = DecodeStream(stream, {.source_name = "r.fba", .resync = true});
  ASSERT_TRUE(resync.error.ok()) << resync.error.message();
  ASSERT_EQ(resync.track.frames.size(), 50u);  // planes 10..19 lost
  ASSERT_FALSE(resync.warnings.empty());
  EXPECT_NE(resync.warnings[0].find("resynchronising"), std::string::npos);
  FapTrack expected = track;
  expected.frames.erase(expected.frames.begin() + 10, expected.frames.begin() + 20);
  ExpectSameFaps(expected, resync.track);
}

TEST(Decoder, StreamingUsesBoundedMemory) {
  const FapTrack track = SmoothTrack(24, 5000, Face(), 100);
  const std::string stream = AsString(testing::EncodeOrDie(track, EncoderOptions{}));
  StreamDecoder dec;
  size_t fed = 0, frames = 0, peak = 0;
  DecodedFrame f;
  for (;;) {
    auto ev = dec.Next(f);
    ASSERT_TRUE(ev.ok()) << ev.status().message();
    if (*ev == DecodeEvent::kEndOfStream) break;
    if (*ev == DecodeEvent::kFrame) ++frames;
    if (*ev == DecodeEvent::kNeedMoreData) {
      if (fed < stream.size()) {
        const size_t n = std::min<size_t>(333, stream.size() - fed);
        dec.Push(std::string_view(stream).substr(fed, n));
        fed += n;
      } else {
        dec.PushEnd();
      }
    }
    peak = std::max(peak, dec.buffered_bytes());
  }
  EXPECT_EQ(frames, 5000u);
  EXPECT_GT(stream.size(), 50000u);
  EXPECT_LT(peak, 16384u);
}

TEST(Encoder, StreamedBytesEqualTheWholeStreamAndAreDeterministic) {
  const FapTrack track = SmoothTrack(25, 300, Face() | MaskOf({2}), 100);
  EncoderOptions opt;
  opt.intra_period = 50;
  const std::vector<uint8_t> streamed = testing::EncodeFrameAtATime(track, opt);
  ASSERT_FALSE(streamed.empty());
  EXPECT_EQ(streamed, testing::EncodeOrDie(track, opt));
  EXPECT_EQ(testing::EncodeOrDie(track, opt), testing::EncodeOrDie(track, opt));
}

// Constant values at fap_quant 31 make P planes of 6 bits. Such a plane before a start code or
// the end code would sit inside D's peek window and be skipped; the encoder must avoid that.
TEST(Encoder, ShortPlanesBeforeStartAndEndCodesSurvive) {
  FapTrack track;
  for (int i = 0; i < 47; ++i) {
    FapFrame f;
    f.frame_number = i;
    f.set(3, 100);
    f.set(48, -300);
    track.frames.push_back(f);
  }
  for (bool start_codes : {false, true}) {
    EncoderOptions opt;
    opt.fap_quant = 31;
    opt.intra_period = 10;
    opt.plane_start_codes = start_codes;
    auto enc = EncodeTrack(track, opt);
    ASSERT_TRUE(enc.ok());
    const DecodeResult r = DecodeStream(enc->bytes);
    ASSERT_TRUE(r.error.ok()) << r.error.message();
    ASSERT_EQ(r.track.frames.size(), track.frames.size()) << "start codes " << start_codes;
    for (const EncodedPlane& p : enc->planes) EXPECT_EQ(p.start_code, start_codes && p.intra && p.frame % 10 == 0);
  }
}

TEST(Decoder, PlaneInfoCountsEveryBit) {
  const FapTrack track = SmoothTrack(26, 40, Face(), 100);
  EncoderOptions opt;
  opt.plane_start_codes = true;
  opt.intra_period = 15;
  const auto bytes = testing::EncodeOrDie(track, opt);
  const DecodeResult r = DecodeStream(bytes);
  ASSERT_TRUE(r.error.ok());
  uint64_t sum = 32;
  for (const DecodedFrame& f : r.frames) {
    EXPECT_EQ(f.plane.bit_offset, sum);
    sum += f.plane.bits;
  }
  EXPECT_LE(bytes.size() * 8 - sum, 40u);  // stuffing + end code
  EXPECT_GE(bytes.size() * 8 - sum, 33u);
  EXPECT_TRUE(r.frames[15].plane.start_code && r.frames[15].plane.intra);
}

}  // namespace
}  // namespace fba::codec
