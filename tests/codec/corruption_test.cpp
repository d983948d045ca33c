// Corruption resilience (GitHub issue 7): streams with plane start codes and a short intra
// period, damaged deterministically at a few hundred places (bit flips, deleted bytes, cuts).
// Every decode must end cleanly; errors and resync warnings name a bit offset and a plane;
// frames that end well before the damage are untouched; and with resync every frame from the
// first plane start code after the damage on decodes exactly as in the clean stream.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec_test_util.h"
#include "fba/fap_file.h"
#include "robustness_util.h"
#include "test_support.h"

namespace fba::codec {
namespace {

using testing::MaskOf;
using testing::RangeMask;
using testing::SmoothTrack;

// Plane bits past a plane's end that its decoding may still look at: the 14-bit read-ahead is
// inside the plane's count; D's byte-aligned peek for the end or a start code reads up to 40.
constexpr uint64_t kLookAheadBits = 48;

struct Damage {
  enum Kind { kFlip, kDelete, kCut } kind;
  uint64_t bit = 0;    // first damaged bit (kFlip: the flipped bit; others: byte * 8)
  size_t bytes = 0;    // kDelete: how many bytes were removed
  std::string Label() const {
    static constexpr const char* kNames[] = {"flip bit", "delete bytes at bit", "cut at bit"};
    return std::string(kNames[kind]) + " " + std::to_string(bit) + (kind == kDelete ? " x" + std::to_string(bytes) : "");
  }
};

std::vector<uint8_t> Apply(const std::vector<uint8_t>& clean, const Damage& d) {
  std::vector<uint8_t> out = clean;
  switch (d.kind) {
    case Damage::kFlip:
      out[d.bit / 8] = static_cast<uint8_t>(out[d.bit / 8] ^ (0x80u >> (d.bit % 8)));
      break;
    case Damage::kDelete:
      out.erase(out.begin() + static_cast<ptrdiff_t>(d.bit / 8), out.begin() + static_cast<ptrdiff_t>(d.bit / 8 + d.bytes));
      break;
    case Damage::kCut:
      out.resize(d.bit / 8);
      break;
  }
  return out;
}

// Where a clean bit position lands in the damaged stream (bytes after a deletion move up).
uint64_t Moved(uint64_t clean_bit, const Damage& d) {
  if (d.kind == Damage::kDelete && clean_bit >= d.bit) return clean_bit - 8 * d.bytes;
  return clean_bit;
}

// A few hundred deterministic damages spread over the whole stream.
std::vector<Damage> Damages(size_t stream_bytes) {
  std::vector<Damage> out;
  const uint64_t bits = stream_bytes * 8;
  const uint64_t flip_step = std::max<uint64_t>(1, bits / 300);
  for (uint64_t b = 5; b < bits; b += flip_step) out.push_back({Damage::kFlip, b, 0});
  const uint64_t byte_step = std::max<uint64_t>(1, stream_bytes / 80);
  for (uint64_t B = 1; B + 6 < stream_bytes; B += byte_step) {
    out.push_back({Damage::kDelete, B * 8, 1 + static_cast<size_t>(B % 5)});
    out.push_back({Damage::kCut, B * 8, 0});
  }
  return out;
}

// For failure messages: where the damaged decode put its frames, and its warnings.
std::string Summary(const DecodeResult& r) {
  std::string out = std::to_string(r.frames.size()) + " frames at bits";
  for (const DecodedFrame& f : r.frames) out += " " + std::to_string(f.plane.bit_offset) + (f.plane.start_code ? "*" : "");
  for (const std::string& w : r.warnings) out += "\n  warning: " + w;
  if (!r.error.ok()) out += "\n  error: " + r.error.message();
  return out;
}

// The plane start code of a plane that begins at `plane_bit` with next_start_code stuffing:
// the next byte boundary, or a whole byte on when already aligned.
uint64_t StartCodeBit(uint64_t plane_bit) { return (plane_bit / 8 + 1) * 8; }

bool NamesBitAndPlane(const std::string& message) {
  return message.find(": bit ") != std::string::npos && message.find("(plane ") != std::string::npos;
}

// Runs every damage on one clean stream and checks the properties above.
void CheckResilience(const std::vector<uint8_t>& clean, const std::string& name) {
  const DecodeResult ref = DecodeStream(clean);
  ASSERT_TRUE(ref.error.ok()) << ref.error.message();
  ASSERT_GE(ref.frames.size(), 20u);
  int start_code_planes = 0;
  for (const DecodedFrame& f : ref.frames) start_code_planes += f.plane.start_code;
  ASSERT_GE(start_code_planes, 2);

  int recoveries_checked = 0, strict_errors = 0;
  for (const Damage& d : Damages(clean.size())) {
    SCOPED_TRACE(name + ": " + d.Label());
    const std::vector<uint8_t> bad = Apply(clean, d);

    // Frames whose bits (and look-ahead) end before the damage decode as before, in both modes.
    size_t untouched = 0;
    while (untouched < ref.frames.size() &&
           ref.frames[untouched].plane.bit_offset + ref.frames[untouched].plane.bits + kLookAheadBits <= d.bit)
      ++untouched;

    for (const bool resync : {false, true}) {
      SCOPED_TRACE(resync ? "resync" : "strict");
      DecoderOptions opt;
      opt.source_name = "bad.fba";
      opt.resync = resync;
      const DecodeResult r = DecodeStream(bad, opt);
      if (!r.error.ok()) {
        ASSERT_EQ(r.error.message().rfind("bad.fba: bit ", 0), 0u) << r.error.message();
        if (d.bit >= 32) {
          EXPECT_PRED1(NamesBitAndPlane, r.error.message());
        }
        strict_errors += !resync;
      }
      for (const std::string& w : r.warnings)
        if (w.find("resynchronising") != std::string::npos) {
          EXPECT_PRED1(NamesBitAndPlane, w);
        }
      if (d.bit >= 32) {
        ASSERT_GE(r.frames.size(), untouched);
      }
      for (size_t i = 0; i < untouched && i < r.frames.size(); ++i)
        ASSERT_EQ(FrameForOutput(r.frames[i]), FrameForOutput(ref.frames[i])) << "untouched frame " << i;
      if (!resync || d.kind == Damage::kCut || d.bit < 32) continue;

      // The first clean plane with a start code lying wholly after the damage.
      size_t recovery = untouched;
      while (recovery < ref.frames.size() &&
             !(ref.frames[recovery].plane.start_code && ref.frames[recovery].plane.bit_offset > d.bit + 8 * d.bytes))
        ++recovery;
      if (recovery == ref.frames.size()) continue;
      const uint64_t at = Moved(ref.frames[recovery].plane.bit_offset, d);
      // Matched by the start code itself: the stuffing before it may have been read from a
      // different bit when the plane before was damaged (or skipped by resync).
      const uint64_t code_at = StartCodeBit(at);
      const auto hit = std::find_if(r.frames.begin(), r.frames.end(), [&](const DecodedFrame& f) {
        return f.plane.start_code && (StartCodeBit(f.plane.bit_offset) == code_at || f.plane.bit_offset == code_at);
      });
      ASSERT_NE(hit, r.frames.end()) << "no frame decoded at the plane start code at bit " << at << "; "
                                     << Summary(r);
      ASSERT_TRUE(hit->plane.start_code && hit->plane.intra);
      const size_t first = static_cast<size_t>(hit - r.frames.begin());
      ASSERT_EQ(r.frames.size() - first, ref.frames.size() - recovery) << "frames after the recovery point";
      for (size_t k = 0; first + k < r.frames.size(); ++k) {
        const DecodedFrame& got = r.frames[first + k];
        const DecodedFrame& want = ref.frames[recovery + k];
        // Aligned by the time the temporal headers give (time codes in every intra plane).
        ASSERT_EQ(got.plane.time_seconds, want.plane.time_seconds) << "frame " << recovery + k;
        if (k > 0) {
          ASSERT_EQ(got.plane.bit_offset, Moved(want.plane.bit_offset, d)) << "frame " << recovery + k;
        }
        ASSERT_EQ(FrameForOutput(got).mask, FrameForOutput(want).mask) << "frame " << recovery + k;
        ASSERT_EQ(FrameForOutput(got).values, FrameForOutput(want).values) << "frame " << recovery + k;
        ASSERT_EQ(got.frame.viseme, want.frame.viseme) << "frame " << recovery + k;
        ASSERT_EQ(got.frame.expression, want.frame.expression) << "frame " << recovery + k;
      }
      EXPECT_TRUE(r.end_code);
      ++recoveries_checked;
    }
  }
  EXPECT_GT(recoveries_checked, 100);
  EXPECT_GT(strict_errors, 100);  // most damage is caught even without resync
}

// 10 frames/s with an intra plane (and its plane start code) every 10 frames: every intra
// plane is on a whole second, so it carries a time code and recovered frames have exact times.
EncoderOptions ResilientOptions(int quant) {
  EncoderOptions o;
  o.fap_quant = quant;
  o.intra_period = 10;
  o.plane_start_codes = true;
  o.fps = 10;
  return o;
}

std::vector<uint8_t> EncodeAt10Fps(FapTrack track, int quant, RangeChoice ranges = RangeChoice::kTight) {
  track.fps = 10;
  EncoderOptions options = ResilientOptions(quant);
  options.ranges = ranges;
  auto enc = EncodeTrack(track, options);
  EXPECT_TRUE(enc.ok()) << enc.status().message();
  return enc.ok() ? enc->bytes : std::vector<uint8_t>{};
}

TEST(Corruption, FaceTrackRecoversAtTheNextPlaneStartCode) {
  CheckResilience(EncodeAt10Fps(SmoothTrack(41, 60, RangeMask(3, 26) | RangeMask(31, 38) | RangeMask(48, 50), 90), 1),
                  "face q1");
}

TEST(Corruption, LosslessTrackWithVisemesAndExpressionsRecovers) {
  CheckResilience(EncodeAt10Fps(SmoothTrack(42, 50, MaskOf({1, 2}) | RangeMask(3, 18) | RangeMask(61, 68), 40), 0),
                  "visemes q0");
}

TEST(Corruption, CoarseTrackWithOneSidedPairsRecovers) {
  // One side of several left/right pairs: D's copies must come back exactly too.
  CheckResilience(EncodeAt10Fps(SmoothTrack(43, 70, MaskOf({3, 6, 8, 10, 19, 21, 31, 33, 48, 49}), 200), 7),
                  "pairs q7");
}

TEST(Corruption, DefaultRangeTrackRecovers) {
  // No min/max sets at all: every intra plane relies on D's default ranges, so whatever a
  // damaged plane left in the range state must not survive the resync.
  CheckResilience(
      EncodeAt10Fps(SmoothTrack(45, 60, RangeMask(3, 18) | RangeMask(48, 50), 60), 2, RangeChoice::kDefaults),
      "defaults q2");
}

TEST(Corruption, CorpusTrackRecovers) {
  FBA_REQUIRE_SHARED();
  auto read = ReadFapFile((fba::testing::CorpusDir() / "fap" / "xface" / "anger.fap").string());
  ASSERT_TRUE(read.ok()) << read.status().message();
  FapTrack track = read->track;
  if (track.frames.size() > 80) track.frames.resize(80);
  CheckResilience(EncodeAt10Fps(track, 2), "anger.fap q2");
}

TEST(Corruption, DamagedStreamsStreamLikeWholeBuffers) {
  // The same damages, fed in small chunks: the streaming decoder must agree with itself.
  const std::vector<uint8_t> clean =
      EncodeAt10Fps(SmoothTrack(44, 40, RangeMask(3, 18) | MaskOf({1, 48}), 60), 1);
  const std::vector<Damage> damages = Damages(clean.size());
  for (size_t i = 0; i < damages.size(); i += 4) {
    SCOPED_TRACE(damages[i].Label());
    DecoderOptions opt;
    opt.resync = true;
    testing::ExpectStreamedEqualsWhole(Apply(clean, damages[i]), opt, {4, 9});
  }
}

}  // namespace
}  // namespace fba::codec
