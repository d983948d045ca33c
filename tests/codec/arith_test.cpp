// The arithmetic coder alone: seeded random round trips (adaptive and not), the model
// arithmetic of §6.2, and the stuffing / rewind rules of §6.5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "codec/arith.h"
#include "test_seed.h"

namespace fba::codec {
namespace {

using testing::TestSeed;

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

// ---------------------------------------------------------------------------------------
// A second decoder written straight from the words of §6.2 and §6.5: one bit at a time, the
// model as a plain frequency array, every raw position remembered. The coder under test reads
// ahead, keeps the code value relative to low and shifts whole runs at once; on any bits at all
// (random data with long zero runs, so stuffing, stuffing errors and the end of the data all
// occur) both must agree on every symbol, on the error and on where the segment ends.

struct ReferenceModel {
  std::vector<uint32_t> freq;
  std::vector<uint32_t> cum_table;  // cum[j] = freq[j] + ... + freq[n-1], cum[n] = 0
  bool adaptive = false;

  void Reset(int n, bool adapts) {
    freq.assign(static_cast<size_t>(n), 1);
    adaptive = adapts;
    Rebuild();
  }
  void Rebuild() {
    cum_table.assign(freq.size() + 1, 0);
    for (size_t j = freq.size(); j-- > 0;) cum_table[j] = cum_table[j + 1] + freq[j];
  }
  uint32_t cum(size_t j) const { return cum_table[j]; }
  void Update(size_t s) {
    if (!adaptive) return;
    if (cum(0) == kAcMaxFrequency) {
      for (uint32_t& f : freq) f = (f + 1) / 2;
      Rebuild();
    }
    ++freq[s];
    for (size_t j = 0; j <= s; ++j) ++cum_table[j];
  }
};

class ReferenceDecoder {
 public:
  ReferenceDecoder(const std::vector<uint8_t>& data, uint64_t start) : data_(data), pos_(start) {}

  void StartSegment() {
    low_ = 0;
    high_ = kAcTop;
    code_ = 0;
    zerorun_ = 0;
    after_bit_.clear();
    after_bit_.push_back(pos_);  // "after de-stuffed bit 0" = the segment start
    violation_index_ = 0;
    for (int i = 0; i < kDecoderFillBits; ++i) code_ = 2 * code_ + ReadBit();
  }
  int Symbol(ReferenceModel& m) {
    if (m.freq.size() <= 1) return 0;
    const uint32_t length = high_ - low_ + 1;
    const uint32_t c = ((code_ - low_ + 1) * m.cum(0) - 1) / length;
    size_t k = 1;
    while (m.cum(k) > c) ++k;
    const size_t s = k - 1;
    high_ = low_ - 1 + length * m.cum(s) / m.cum(0);
    low_ = low_ + length * m.cum(s + 1) / m.cum(0);
    int shifts = 0;
    for (;;) {
      if (high_ < kAcQ2) {
      } else if (low_ >= kAcQ2) {
        code_ -= kAcQ2, low_ -= kAcQ2, high_ -= kAcQ2;
      } else if (low_ >= kAcQ1 && high_ < kAcQ3) {
        code_ -= kAcQ1, low_ -= kAcQ1, high_ -= kAcQ1;
      } else {
        break;
      }
      low_ = 2 * low_;
      high_ = 2 * high_ + 1;
      code_ = 2 * code_ + ReadBit();
      ++shifts;
    }
    most_shifts = std::max(most_shifts, shifts);
    m.Update(s);
    return static_cast<int>(s);
  }
  // The rewind of §6.5: false on a stuffing error the rule counts.
  bool EndSegment(ArithCoder::Rewind rewind, uint64_t* violation_bit) {
    const uint64_t read = after_bit_.size() - 1;
    const uint64_t own = read - kDecoderRewindBits;
    const bool reference_d = rewind == ArithCoder::Rewind::kReferenceD;
    if (violation_index_ != 0 && violation_index_ <= (reference_d ? read : own)) {
      *violation_bit = violation_position_;
      return false;
    }
    pos_ = reference_d ? after_bit_[read] - kDecoderRewindBits : after_bit_[own];
    return true;
  }
  uint64_t position() const { return pos_; }
  bool overrun() const { return overrun_; }
  int most_shifts = 0;

 private:
  uint32_t RawBit() {
    if (pos_ >= data_.size() * 8) {
      overrun_ = true;
      return 0;
    }
    const uint32_t bit = (data_[pos_ / 8] >> (7 - pos_ % 8)) & 1u;
    ++pos_;
    return bit;
  }
  uint32_t ReadBit() {
    uint32_t bit = RawBit();
    if (zerorun_ == kStuffingZeroRun) {
      if (bit == 1) {
        zerorun_ = 0;
        bit = RawBit();  // the stuffing '1' is dropped
      } else if (violation_index_ == 0) {
        violation_index_ = after_bit_.size();
        violation_position_ = pos_ - 1;
      }
    }
    zerorun_ = bit ? 0 : zerorun_ + 1;
    after_bit_.push_back(pos_);
    return bit;
  }

  const std::vector<uint8_t>& data_;
  uint64_t pos_;
  uint32_t low_ = 0, high_ = kAcTop, code_ = 0;
  int zerorun_ = 0;
  std::vector<uint64_t> after_bit_;  // raw position after each de-stuffed bit
  uint64_t violation_index_ = 0, violation_position_ = 0;
  bool overrun_ = false;
};

// A model whose total has reached 16383 with one common symbol and every other symbol seen
// once: narrowing to a rare symbol can leave an interval one wide, which takes 16 shifts.
void TrainToMaxTotal(AcModel& m, ReferenceModel& ref) {
  while (m.total() < kAcMaxFrequency) {
    m.Update(0);
    ref.Update(0);
  }
}

TEST(ArithCoder, DecoderAgreesWithBitByBitReferenceOnAnyBits) {
  const uint32_t seed = TestSeed();
  std::printf("arith reference seed: %u (set FBA_TEST_SEED=%u to reproduce); symbol loop: %s\n", seed, seed,
              DecodeSymbolsToUsesBitManipulation() ? "LZCNT/BMI copy and baseline" : "baseline");
  SCOPED_TRACE("FBA_TEST_SEED=" + std::to_string(seed));
  std::mt19937 rng(seed);
  int most_shifts = 0, stuffing_errors = 0, overruns = 0;

  for (int trial = 0; trial < 1000; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    // Random bytes with zero runs of 16..40 bits dropped in: stuffing bits (a 1 after 22
    // zeros), stuffing errors (a 0 there) and stuffing in the read-ahead all come up.
    std::vector<uint8_t> data(1 + rng() % 120);
    for (uint8_t& b : data) b = static_cast<uint8_t>(rng());
    for (int runs = static_cast<int>(rng() % 6); runs > 0; --runs) {
      const uint64_t at = rng() % (data.size() * 8);
      const uint64_t len = 16 + rng() % 25;
      for (uint64_t i = at; i < std::min<uint64_t>(at + len, data.size() * 8); ++i)
        data[i / 8] = static_cast<uint8_t>(data[i / 8] & ~(0x80u >> (i % 8)));
      if (rng() % 2 && at + 22 < data.size() * 8)  // often the stuffing '1' right after 22
        data[(at + 22) / 8] = static_cast<uint8_t>(data[(at + 22) / 8] | (0x80u >> ((at + 22) % 8)));
    }
    const auto rewind = rng() % 3 == 0 ? ArithCoder::Rewind::kReferenceD : ArithCoder::Rewind::kRecommended;

    BitReader in(data);
    ArithCoder dec;
    ReferenceDecoder ref(data, 0);
    for (int segment = 0; segment < 4; ++segment) {
      const int model_count = 1 + static_cast<int>(rng() % 8);
      std::vector<AcModel> models(static_cast<size_t>(model_count));
      std::vector<ReferenceModel> ref_models(models.size());
      for (size_t m = 0; m < models.size(); ++m) {
        const int kind = static_cast<int>(rng() % 4);
        const int n = kind == 0   ? 1 + static_cast<int>(rng() % 3)
                      : kind == 1 ? 1 + static_cast<int>(rng() % 64)
                      : kind == 2 ? 1 + static_cast<int>(rng() % 3721)
                                  : 2000 + static_cast<int>(rng() % 1722);  // trained: many rare symbols
        const bool adaptive = kind == 3 || rng() % 2 == 0;
        models[m].Reset(n, adaptive);
        ref_models[m].Reset(n, adaptive);
        if (kind == 3) TrainToMaxTotal(models[m], ref_models[m]);
      }
      std::vector<uint8_t> which(rng() % 40);
      for (uint8_t& w : which) w = static_cast<uint8_t>(rng() % models.size());

      dec.StartDecoding(in, rewind);
      ref.StartSegment();
      std::vector<int> got(models.size(), -1);
      if (const uint32_t path = rng() % 4; path != 0) {  // the batch path: each model once, in order
        std::vector<int> expected(models.size(), -1);
        for (size_t m = 0; m < models.size(); ++m) expected[m] = ref.Symbol(ref_models[m]);
        // Inlined here, and both copies the decoder may run (see arith_dispatch.cpp).
        const int failed = path == 1   ? dec.DecodeSymbols(in, models, [&](size_t m, int s) { got[m] = s; })
                           : path == 2 ? DecodeSymbolsTo(dec, in, models, got.data())
                                       : DecodeSymbolsToBaseline(dec, in, models, got.data());
        ASSERT_EQ(failed, -1);
        for (size_t m = 0; m < models.size(); ++m) ASSERT_EQ(got[m], expected[m]) << "model " << m << " path " << path;
      } else {
        for (size_t i = 0; i < which.size(); ++i)
          ASSERT_EQ(dec.DecodeSymbol(in, models[which[i]]), ref.Symbol(ref_models[which[i]])) << "symbol " << i;
      }
      uint64_t violation = 0, ref_violation = 0;
      const bool ok = dec.FinishDecoding(in, &violation);
      const bool ref_ok = ref.EndSegment(rewind, &ref_violation);
      ASSERT_EQ(in.overrun(), ref.overrun());
      if (ref.overrun()) {  // truncated: where it ended no longer matters
        ++overruns;
        break;
      }
      ASSERT_EQ(ok, ref_ok);
      if (!ok) {
        ASSERT_EQ(violation, ref_violation);
        ++stuffing_errors;
        break;
      }
      ASSERT_EQ(in.position(), ref.position()) << "segment " << segment << " rewound to a different bit";
      for (size_t m = 0; m < models.size(); ++m)
        for (int s = 0; s <= models[m].size(); ++s) ASSERT_EQ(models[m].cum(s), ref_models[m].cum(static_cast<size_t>(s)));
    }
    most_shifts = std::max(most_shifts, ref.most_shifts);
  }
  // The cases the fast paths must not get wrong did occur.
  EXPECT_EQ(most_shifts, kMaxShiftsPerSymbol);
  EXPECT_GT(stuffing_errors, 0);
  EXPECT_GT(overruns, 0);
}

}  // namespace
}  // namespace fba::codec
