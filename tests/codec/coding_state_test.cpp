// The decoder's per-plane reconstruction (LowLevelSymbolsToRecon, its hot loop over mask runs)
// against the one-FAP-at-a-time SymbolToLowLevel it stands for.
#include <gtest/gtest.h>

#include <climits>
#include <cstdint>
#include <cstdio>
#include <random>

#include "codec/coding_state.h"
#include "codec_test_util.h"
#include "test_seed.h"

namespace fba::codec {
namespace {

IntraFaceHeader HeaderFor(const FapMask& mask, int fap_quant) {
  IntraFaceHeader h;
  h.fap_quant = fap_quant;
  h.mask = mask;
  return h;  // no min/max sets: D's default ranges
}

TEST(CodingState, MaskRunsFollowConsecutiveFapNumbers) {
  CodingState st;
  (void)st.ApplyIntraHeader(HeaderFor(testing::MaskOf({3, 4, 5, 10, 47, 48, 68}), 1));
  ASSERT_EQ(st.low.runs.size(), 4u);
  const int expected[4][3] = {{3, 0, 3}, {10, 3, 1}, {47, 4, 2}, {68, 6, 1}};
  for (size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(st.low.runs[r].first_slot, expected[r][0]);
    EXPECT_EQ(st.low.runs[r].first_index, expected[r][1]);
    EXPECT_EQ(st.low.runs[r].length, expected[r][2]);
  }
}

TEST(CodingState, PlaneReconstructionMatchesOneFapAtATime) {
  const uint32_t seed = testing::TestSeed();
  std::printf("coding state seed: %u (FBA_TEST_SEED=%u reproduces)\n", seed, seed);
  std::mt19937 rng(seed);
  for (int round = 0; round < 200; ++round) {
    FapMask mask;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) mask.set(static_cast<size_t>(fap - 1), rng() % 3 != 0);
    const int q = static_cast<int>(rng() % 32);
    CodingState fast;
    (void)fast.ApplyIntraHeader(HeaderFor(mask, q));
    Reconstruction slow = fast.recon;
    for (int plane = 0; plane < 6; ++plane) {
      const bool intra = plane == 0;
      PlaneSymbols symbols;
      for (size_t i = 0; i < fast.low.active.size(); ++i) {
        const int fap = fast.low.active[i];
        const int size = intra ? fast.ranges.intra(fap).size() : fast.ranges.pred(fap).size();
        symbols.low[i] = static_cast<int>(rng() % static_cast<uint32_t>(size));
        ASSERT_TRUE(SymbolToLowLevel(fap, symbols.low[i], intra, fast.ranges, q, slow).ok());
      }
      ASSERT_TRUE(LowLevelSymbolsToRecon(symbols, intra, fast).ok()) << "seed " << seed;
      for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
        ASSERT_EQ(fast.recon.low[static_cast<size_t>(fap)], slow.low[static_cast<size_t>(fap)])
            << "seed " << seed << " round " << round << " plane " << plane << " FAP " << fap;
    }
  }
}

TEST(CodingState, PlaneThatLeavesInt32BelowLeavesEveryValueAsItWas) {
  // FAPs 3..5 in one run; FAP 4 is driven to the bottom of int32, FAP 5 comes after it in the
  // same run and FAP 3 before it.
  CodingState st;
  (void)st.ApplyIntraHeader(HeaderFor(testing::MaskOf({3, 4, 5}), 1));
  st.recon.low[3] = 100;
  st.recon.low[4] = INT32_MIN + 5;
  st.recon.low[5] = -7;
  PlaneSymbols symbols;  // symbol 0 = the most negative predicted level
  const Status error = LowLevelSymbolsToRecon(symbols, /*intra=*/false, st);
  ASSERT_FALSE(error.ok());
  EXPECT_NE(error.message().find("FAP 4 "), std::string::npos) << error.message();
  EXPECT_EQ(st.recon.low[3], 100);
  EXPECT_EQ(st.recon.low[4], INT32_MIN + 5);
  EXPECT_EQ(st.recon.low[5], -7);
}

TEST(CodingState, CopiedModelsCountInTheirOwnStorage) {
  // The encoder saves and restores its state around a trial plane: a copy's adaptive models
  // must not share counts with the original's.
  CodingState original;
  (void)original.ApplyIntraHeader(HeaderFor(testing::MaskOf({3, 4, 1}), 1));
  AcModel& first = original.models.low_pred[0];
  const int size = first.size();
  CodingState copy = original;
  EXPECT_NE(copy.models.low_pred[0].counts(), first.counts());
  EXPECT_NE(copy.models.high_pred[0].counts(), original.models.high_pred[0].counts());
  copy.models.low_pred[0].Update(0);
  copy.models.high_pred[0].Update(1);
  EXPECT_EQ(first.frequency(0), 1u);
  EXPECT_EQ(original.models.high_pred[0].frequency(1), 1u);
  EXPECT_EQ(copy.models.low_pred[0].frequency(0), 2u);
  EXPECT_EQ(copy.models.low_pred[0].total(), static_cast<uint32_t>(size) + 1);
  // Assigning back (as the encoder does after a trial) takes the copy's counts.
  original = copy;
  EXPECT_EQ(original.models.low_pred[0].frequency(0), 2u);
  EXPECT_NE(original.models.low_pred[0].counts(), copy.models.low_pred[0].counts());
  const CodingState moved = std::move(copy);
  EXPECT_EQ(moved.models.high_pred[0].frequency(1), 2u);
}

TEST(AcModelStorage, CopyOfAStandaloneModelOwnsItsCounts) {
  AcModel a;
  a.Reset(5, true);
  AcModel b = a;
  b.Update(2);
  EXPECT_NE(a.counts(), b.counts());
  EXPECT_EQ(a.frequency(2), 1u);
  EXPECT_EQ(b.frequency(2), 2u);
}

}  // namespace
}  // namespace fba::codec
