// Error-bounded mode (EncoderOptions::max_error, codec/README.md): the stated bound holds for
// every decoded value, the stream is standard (the normal decoder, D's rewind rule and the
// streaming decoder all read it), encoding is deterministic, and at the plain quantiser's own
// error bound it never costs more bytes on the tracks checked here.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/level_choice.h"
#include "codec/prediction.h"
#include "codec_test_util.h"
#include "fba/fap_file.h"
#include "test_support.h"

namespace fba::codec {
namespace {

using testing::EncodeOrDie;
using testing::RangeMask;
using testing::SmoothTrack;

DecodeResult DecodeOrDie(const std::vector<uint8_t>& bytes, ArithCoder::Rewind rewind = ArithCoder::Rewind::kRecommended) {
  DecoderOptions options;
  options.lr_copy = false;  // compare the coded values themselves
  options.rewind = rewind;
  DecodeResult r = DecodeStream(bytes, options);
  EXPECT_TRUE(r.error.ok()) << r.error.message();
  return r;
}

// Distance from x to the nearest multiple of step: the smallest error any level can give.
int64_t GridDistance(int64_t x, int64_t step) {
  if (step == 0) return 0;
  const int64_t r = ((x % step) + step) % step;
  return std::min(r, step - r);
}

// The documented guarantee, value by value: |decoded - input| <= max(E, the nearest level's
// error) <= max(E, floor(QP_i * fap_quant / 2)). Returns how many values are farther from the
// input than the plain quantiser could ever put them (the freedom E gives, used).
int64_t ExpectWithinBound(const FapTrack& input, const FapTrack& decoded, int fap_quant, int max_error,
                          const std::string& where) {
  EXPECT_EQ(decoded.frames.size(), input.frames.size()) << where;
  int64_t widened = 0;
  for (size_t i = 0; i < input.frames.size() && i < decoded.frames.size(); ++i) {
    const FapFrame& x = input.frames[i];
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!x.has(fap)) continue;
      const int64_t step = FapStep(fap, fap_quant);
      const int64_t error = std::abs(int64_t{decoded.frames[i].value(fap)} - x.value(fap));
      const int64_t bound = std::max<int64_t>(max_error, GridDistance(x.value(fap), step));
      if (error > bound || error > std::max<int64_t>(max_error, step / 2)) {
        ADD_FAILURE() << where << ": frame " << i << " FAP " << fap << " value " << x.value(fap) << " decoded "
                      << decoded.frames[i].value(fap) << ", error " << error << " > bound " << bound;
        return widened;
      }
      if (error > step / 2) ++widened;
    }
  }
  return widened;
}

EncoderOptions Options(int fap_quant, int max_error, int intra_period) {
  EncoderOptions o;
  o.fap_quant = fap_quant;
  o.max_error = max_error;
  o.intra_period = intra_period;
  return o;
}

// FAPs 3..50: steps QP 1, 2, 4, 128, 170 and 512 times fap_quant, so E is above some plain
// bounds and below others.
FapTrack MixedStepTrack(uint32_t seed, int frames = 120) { return SmoothTrack(seed, frames, RangeMask(3, 50)); }
// FAPs 3..22 (QP 1, 2 and 4) within the lossless ranges (fap_quant 0 codes values themselves).
FapTrack SmallStepTrack(uint32_t seed, int frames = 120) { return SmoothTrack(seed, frames, RangeMask(3, 22)); }

TEST(MaxError, EveryValueStaysWithinTheStatedBound) {
  const FapTrack mixed = MixedStepTrack(11), small = SmallStepTrack(11);
  for (int q : {0, 1, 3, 8})
    for (int e : {1, 5, 40, 300})
      for (int period : {1, 25, 1000}) {
        const FapTrack& track = q == 0 ? small : mixed;
        const std::string where = "q " + std::to_string(q) + " E " + std::to_string(e) + " period " + std::to_string(period);
        const auto bytes = EncodeOrDie(track, Options(q, e, period));
        const int64_t widened = ExpectWithinBound(track, DecodeOrDie(bytes).track, q, e, where);
        // The encoder does use the freedom: values land farther than the plain quantiser
        // would ever put them.
        if (e >= 40) {
          EXPECT_GT(widened, 0) << where;
        }
      }
}

TEST(MaxError, ZeroIsThePlainQuantiserAndLosslessAtQuantZero) {
  const FapTrack track = SmallStepTrack(12);
  for (int q : {0, 4}) {
    EncoderOptions plain;
    plain.fap_quant = q;
    EXPECT_EQ(EncodeOrDie(track, Options(q, 0, plain.intra_period)), EncodeOrDie(track, plain)) << "q " << q;
  }
  const DecodeResult lossless = DecodeOrDie(EncodeOrDie(track, Options(0, 0, 25)));
  testing::ExpectSameFaps(track, lossless.track);
}

TEST(MaxError, RejectsABoundOutsideItsRange) {
  EXPECT_FALSE(Encoder::Create(Options(2, -1, 25)).ok());
  EXPECT_FALSE(Encoder::Create(Options(2, kMaxErrorBound + 1, 25)).ok());
  EXPECT_TRUE(Encoder::Create(Options(2, kMaxErrorBound, 25)).ok());
}

TEST(MaxError, StreamReadsTheSameWithEveryDecoderRule) {
  const FapTrack track = MixedStepTrack(13, 200);
  const auto bytes = EncodeOrDie(track, Options(1, 20, 25));
  const DecodeResult recommended = DecodeOrDie(bytes);
  const DecodeResult reference = DecodeOrDie(bytes, ArithCoder::Rewind::kReferenceD);
  testing::ExpectSameFaps(recommended.track, reference.track);
  // Byte by byte through the streaming decoder.
  DecoderOptions options;
  options.lr_copy = false;
  StreamDecoder stream(options);
  FapTrack streamed;
  DecodedFrame frame;
  size_t next = 0;
  for (;;) {
    auto ev = stream.Next(frame);
    ASSERT_TRUE(ev.ok()) << ev.status().message();
    if (*ev == DecodeEvent::kEndOfStream) break;
    if (*ev == DecodeEvent::kFrame) {
      streamed.frames.push_back(frame.frame);
    } else if (next < bytes.size()) {
      stream.Push(std::span<const uint8_t>(&bytes[next++], 1));
    } else {
      stream.PushEnd();
    }
  }
  testing::ExpectSameFaps(recommended.track, streamed);
}

TEST(MaxError, DeterministicAndTheSameFrameAtATime) {
  const FapTrack track = MixedStepTrack(14, 150);
  const EncoderOptions options = Options(2, 12, 40);
  const auto once = EncodeOrDie(track, options);
  EXPECT_EQ(once, EncodeOrDie(track, options));
  EXPECT_EQ(testing::EncodeFrameAtATime(track, options), once);
}

TEST(MaxError, HoldsUnderEveryRangeChoiceAndStreamOption) {
  const FapTrack track = SmoothTrack(15, 90, RangeMask(3, 22), /*amplitude=*/150);
  for (const RangeChoice ranges : {RangeChoice::kTight, RangeChoice::kFull, RangeChoice::kDefaults})
    for (const bool start_codes : {false, true})
      for (const bool mirror : {false, true}) {
        EncoderOptions o = Options(2, 9, 20);
        o.ranges = ranges;
        o.plane_start_codes = start_codes;
        o.mirror_pairs = mirror;
        const std::string where = "ranges " + std::to_string(static_cast<int>(ranges)) + " start codes " +
                                  std::to_string(start_codes) + " mirror " + std::to_string(mirror);
        auto enc = EncodeTrack(track, o);
        ASSERT_TRUE(enc.ok()) << where << ": " << enc.status().message();
        DecoderOptions d;
        d.lr_copy = mirror;  // mirror_pairs leaves right FAPs to D's copy
        const DecodeResult r = DecodeStream(enc->bytes, d);
        ASSERT_TRUE(r.error.ok()) << where << ": " << r.error.message();
        ExpectWithinBound(track, r.track, 2, 9, where);
      }
}

// A period of held values gives 6-bit P planes (when they are coded: skip_static off);
// whichever ends inside D's peek window before the end code gets an empty skip_frames field
// (5 bits) and still decodes. With skip_static the held frames are skipped instead and the
// decoded track still has every frame.
TEST(MaxError, ShortLastPlanesArePaddedNotDropped) {
  int padded = 0;
  for (int frames = 2; frames <= 24; ++frames) {
    FapTrack track;
    for (int i = 0; i < frames; ++i) {
      FapFrame f;
      f.frame_number = i;
      f.set(3, 100 + i % 2);
      f.set(19, 40);
      track.frames.push_back(f);
    }
    for (const int e : {0, 3}) {
      EncoderOptions coded_all = Options(2, e, 1000);
      coded_all.skip_static = false;
      auto skipping = EncodeTrack(track, Options(2, e, 1000));
      ASSERT_TRUE(skipping.ok());
      const DecodeResult s = DecodeOrDie(skipping->bytes, ArithCoder::Rewind::kReferenceD);
      ASSERT_EQ(s.track.frames.size(), track.frames.size()) << frames << " frames, E " << e;
      ExpectWithinBound(track, s.track, 2, e, std::to_string(frames) + " frames, skipping");
      auto enc = Encoder::Create(coded_all);
      ASSERT_TRUE(enc.ok());
      for (const FapFrame& f : track.frames) ASSERT_TRUE(enc->AddFrame(f).ok());
      ASSERT_TRUE(enc->Finish().ok());
      padded += enc->padded_planes();
      const auto bytes = enc->TakeBytes();
      const DecodeResult r = DecodeOrDie(bytes, ArithCoder::Rewind::kReferenceD);
      ASSERT_EQ(r.track.frames.size(), track.frames.size()) << frames << " frames, E " << e;
      EXPECT_EQ(r.frames.back().plane.frame_index, frames - 1);
      for (const DecodedFrame& d : r.frames) EXPECT_FALSE(d.plane.intra && d.plane.plane > 0) << frames;
      ExpectWithinBound(track, r.track, 2, e, std::to_string(frames) + " frames");
    }
  }
  EXPECT_GT(padded, 0);
}

// The plain quantiser's bound over a track: max over its FAPs of floor(QP_i * q / 2).
int64_t PlainBound(const FapTrack& track, int q) {
  FapMask used;
  for (const FapFrame& f : track.frames) used |= f.mask;
  int64_t bound = 0;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
    if (used.test(static_cast<size_t>(fap - 1))) bound = std::max<int64_t>(bound, FapStep(fap, q) / 2);
  return bound;
}

// Checked on these inputs before asserting (the encoder falls back to the plain levels per FAP
// and period when they cost no more, which is close to, not exactly, a guarantee).
void ExpectNoLargerThanPlain(const FapTrack& track, const std::string& name) {
  for (int q : {1, 2, 4, 8, 16, 31})
    for (int period : {25, 1000}) {
      const int bound = static_cast<int>(PlainBound(track, q));
      const std::string where = name + " q " + std::to_string(q) + " period " + std::to_string(period);
      const auto plain = EncodeOrDie(track, Options(q, 0, period));
      const auto bounded = EncodeOrDie(track, Options(q, bound, period));
      EXPECT_LE(bounded.size(), plain.size()) << where;
      ExpectWithinBound(track, DecodeOrDie(bounded).track, q, bound, where);
    }
}

TEST(MaxError, NoLargerThanThePlainQuantiserAtItsOwnBound) {
  for (uint32_t seed : {21u, 22u, 23u}) ExpectNoLargerThanPlain(MixedStepTrack(seed, 100), "seed " + std::to_string(seed));
}

TEST(MaxError, XfaceCorpus) {
  FBA_REQUIRE_SHARED();
  const auto dir = fba::testing::CorpusDir() / "fap" / "xface";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".fap") continue;
    auto read = ReadFapFile(entry.path().string());
    ASSERT_TRUE(read.ok()) << read.status().message();
    ExpectNoLargerThanPlain(read->track, entry.path().filename().string());
    for (int e : {4, 32}) {
      const auto bytes = EncodeOrDie(read->track, Options(1, e, 25));
      ExpectWithinBound(read->track, DecodeOrDie(bytes).track, 1, e, entry.path().filename().string());
    }
    ++files;
  }
  EXPECT_GE(files, 8);
}

}  // namespace
}  // namespace fba::codec
