// The arithmetic coder alone: seeded random round trips (adaptive and not), the model
// arithmetic of §6.2, and the stuffing / rewind rules of §6.5.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "codec/arith.h"

namespace fba::codec {
namespace {

// FBA_TEST_SEED reproduces a failing run; otherwise a fresh seed is drawn and printed.
uint32_t TestSeed() {
  if (const char* env = std::getenv("FBA_TEST_SEED")) return static_cast<uint32_t>(std::strtoul(env, nullptr, 10));
  return std::random_device{}();
}

struct Segment {
  std::vector<int> sizes;
  std::vector<bool> adaptive;
  std::vector<int> symbols;  // symbol i uses model i % sizes.size()
};

TEST(ArithCoder, SeededRandomRoundTrip) {
  const uint32_t seed = TestSeed();
  std::printf("arith round trip seed: %u (set FBA_TEST_SEED=%u to reproduce)\n", seed, seed);
  SCOPED_TRACE("FBA_TEST_SEED=" + std::to_string(seed));
  std::mt19937 rng(seed);

  for (int trial = 0; trial < 200; ++trial) {
    // A few segments back to back, each followed by a fixed-length marker byte, like planes.
    std::vector<Segment> segments(1 + rng() % 4);
    for (Segment& seg : segments) {
      const int models = 1 + static_cast<int>(rng() % 6);
      for (int m = 0; m < models; ++m) {
        const int kind = static_cast<int>(rng() % 4);
        seg.sizes.push_back(kind == 0 ? 1 + static_cast<int>(rng() % 3)
                            : kind == 1 ? 1 + static_cast<int>(rng() % 64)
                                        : 1 + static_cast<int>(rng() % 3721));
        seg.adaptive.push_back(rng() % 2 == 0);
      }
      const int count = static_cast<int>(rng() % 3000);
      std::geometric_distribution<int> skewed(0.3);
      for (int i = 0; i < count; ++i) {
        const int n = seg.sizes[static_cast<size_t>(i) % seg.sizes.size()];
        // Skewed symbols (mostly a few values) exercise adaptation and halving; uniform ones
        // exercise large alphabets.
        const int s = (rng() % 2) ? std::min(n - 1, skewed(rng)) : static_cast<int>(rng() % static_cast<uint32_t>(n));
        seg.symbols.push_back(s);
      }
    }

    BitWriter out;
    ArithCoder enc;
    std::vector<std::vector<AcModel>> enc_models(segments.size());
    for (size_t k = 0; k < segments.size(); ++k) {
      for (size_t m = 0; m < segments[k].sizes.size(); ++m) {
        enc_models[k].emplace_back();
        enc_models[k].back().Reset(segments[k].sizes[m], segments[k].adaptive[m]);
      }
      enc.StartEncoding();
      for (size_t i = 0; i < segments[k].symbols.size(); ++i)
        enc.EncodeSymbol(out, enc_models[k][i % segments[k].sizes.size()], segments[k].symbols[i]);
      (void)enc.FinishEncoding(out);
      out.PutBits(0xA5, 8);
    }
    out.PutBits(0xFFFFFFFF, 32);  // trailing bits the last read-ahead may touch

    BitReader in(out.bytes());
    ArithCoder dec;
    for (size_t k = 0; k < segments.size(); ++k) {
      std::vector<AcModel> models(segments[k].sizes.size());
      for (size_t m = 0; m < models.size(); ++m) models[m].Reset(segments[k].sizes[m], segments[k].adaptive[m]);
      dec.StartDecoding(in);
      for (size_t i = 0; i < segments[k].symbols.size(); ++i) {
        const int s = dec.DecodeSymbol(in, models[i % models.size()]);
        ASSERT_EQ(s, segments[k].symbols[i]) << "trial " << trial << " segment " << k << " symbol " << i;
      }
      ASSERT_TRUE(dec.FinishDecoding(in, nullptr)) << "trial " << trial;
      ASSERT_EQ(in.ReadBits(8), 0xA5u) << "trial " << trial << " segment " << k << ": rewind misplaced";
      // Both sides adapted identically.
      for (size_t m = 0; m < models.size(); ++m)
        for (int s = 0; s < models[m].size(); ++s) ASSERT_EQ(models[m].cum(s), enc_models[k][m].cum(s));
    }
    EXPECT_FALSE(in.overrun());
  }
}

TEST(AcModel, UniformInitialisationAndUpdate) {
  AcModel m;
  m.Reset(5, true);
  EXPECT_EQ(m.total(), 5u);
  for (int s = 0; s <= 5; ++s) EXPECT_EQ(m.cum(s), static_cast<uint32_t>(5 - s));
  m.Update(2);  // freq[2] and cum[0..2] grow by one
  EXPECT_EQ(m.frequency(2), 2u);
  EXPECT_EQ(m.cum(0), 6u);
  EXPECT_EQ(m.cum(2), 4u);
  EXPECT_EQ(m.cum(3), 2u);
  // Symbol 0 owns the top of the interval: c in [cum[1], cum[0]) decodes to 0.
  EXPECT_EQ(m.FindSymbol(5), 0);
  EXPECT_EQ(m.FindSymbol(4), 1);
  EXPECT_EQ(m.FindSymbol(3), 2);
  EXPECT_EQ(m.FindSymbol(2), 2);
  EXPECT_EQ(m.FindSymbol(0), 4);
}

TEST(AcModel, HalvesAtMaxFrequencyBeforeCounting) {
  AcModel m;
  m.Reset(3, true);
  while (m.total() < kAcMaxFrequency) m.Update(0);
  EXPECT_EQ(m.frequency(0), kAcMaxFrequency - 2);
  m.Update(1);  // total was 16383: halve (f+1)/2 first, then count symbol 1
  EXPECT_EQ(m.frequency(0), (kAcMaxFrequency - 2 + 1) / 2);
  EXPECT_EQ(m.frequency(1), 1u + 1u);
  EXPECT_EQ(m.frequency(2), 1u);
}

TEST(AcModel, NonAdaptiveStaysUniform) {
  AcModel m;
  m.Reset(7, false);
  m.Update(3);
  EXPECT_EQ(m.total(), 7u);
  for (int c = 0; c < 7; ++c) EXPECT_EQ(m.FindSymbol(static_cast<uint32_t>(c)), 6 - c);
}

TEST(ArithCoder, EmptySegmentIsZeroOne) {
  BitWriter out;
  ArithCoder enc;
  enc.StartEncoding();
  EXPECT_EQ(enc.FinishEncoding(out), 0);
  EXPECT_EQ(out.position(), 2u);
  EXPECT_EQ(out.BitAt(0), 0u);
  EXPECT_EQ(out.BitAt(1), 1u);
}

// A long run of a top-probability symbol in a two-symbol model makes long zero runs; the coded
// bits must never hold 23 zeros in a row, and the decoder must strip the stuffing again.
TEST(ArithCoder, StartCodeEmulationStuffing) {
  BitWriter out;
  ArithCoder enc;
  AcModel m;
  m.Reset(4000, false);
  enc.StartEncoding();
  std::vector<int> symbols;
  for (int i = 0; i < 400; ++i) symbols.push_back(3999);  // the bottom of the interval: zeros
  for (int s : symbols) enc.EncodeSymbol(out, m, s);
  (void)enc.FinishEncoding(out);
  const uint64_t end = out.position();
  int run = 0, longest = 0;
  for (uint64_t i = 0; i < end; ++i) {
    run = out.BitAt(i) ? 0 : run + 1;
    longest = std::max(longest, run);
  }
  EXPECT_EQ(longest, kStuffingZeroRun);
  out.PutBits(0xFFFF, 16);

  BitReader in(out.bytes());
  ArithCoder dec;
  AcModel dm;
  dm.Reset(4000, false);
  dec.StartDecoding(in);
  for (int s : symbols) ASSERT_EQ(dec.DecodeSymbol(in, dm), s);
  ASSERT_TRUE(dec.FinishDecoding(in, nullptr));
  EXPECT_EQ(in.position(), end);
}

TEST(ArithCoder, ZeroWhereStuffingIsDueInsideSegmentIsAnError) {
  // 16 fill bits, all zero, then 7 more zeros: the 23rd zero is inside the segment's own bits
  // only if the segment is long enough. Decode many symbols so the violation is "own".
  std::vector<uint8_t> zeros(16, 0);
  BitReader in(zeros);
  ArithCoder dec;
  AcModel m;
  m.Reset(2, false);
  dec.StartDecoding(in);
  for (int i = 0; i < 40; ++i) (void)dec.DecodeSymbol(in, m);
  uint64_t violation = 0;
  EXPECT_FALSE(dec.FinishDecoding(in, &violation));
  EXPECT_EQ(violation, 22u);  // raw bit 22 is the 23rd zero
}

}  // namespace
}  // namespace fba::codec
