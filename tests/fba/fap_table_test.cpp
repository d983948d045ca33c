#include "fba/fap_table.h"

#include <gtest/gtest.h>

namespace fba {
namespace {

TEST(FapTable, NumbersGroupsAndCounts) {
  int low_level = 0;
  for (const FapInfo& f : AllFaps()) {
    EXPECT_EQ(&Fap(f.number), &f);
    if (f.number >= kFirstLowLevelFap) ++low_level;
  }
  EXPECT_EQ(low_level, 66);
  const int sizes[kNumGroups] = {2, 16, 12, 8, 4, 5, 3, 10, 4, 4};
  for (int g = 1; g <= kNumGroups; ++g) EXPECT_EQ(FapGroup(g).size(), sizes[g - 1]) << "group " << g;
}

TEST(FapTable, SpotValuesFromTheSpec) {
  EXPECT_EQ(Fap(3).name, "open_jaw");
  EXPECT_EQ(Fap(3).qp, 4);
  EXPECT_EQ(Fap(3).default_intra_range, 1080);
  EXPECT_EQ(Fap(3).default_p_range, 360);
  EXPECT_EQ(Fap(23).qp, 128);
  EXPECT_EQ(Fap(47).qp, 512);
  EXPECT_EQ(Fap(48).qp, 170);
  EXPECT_EQ(Fap(63).default_intra_range, 720);  // 680 rounded up to a multiple of 60
  EXPECT_EQ(Fap(19).unit, FapUnit::kIRISD);
  EXPECT_EQ(Fap(68).name, "pull_r_ear");
  EXPECT_EQ(FapNumberByName("head_yaw"), 49);
  EXPECT_FALSE(FapNumberByName("no_such_fap").has_value());
}

TEST(FapTable, UnidirectionalFapsAreTheFiveOfTheStandard) {
  std::vector<int> uni;
  for (const FapInfo& f : AllFaps())
    if (f.number >= kFirstLowLevelFap && !f.bidirectional) uni.push_back(f.number);
  EXPECT_EQ(uni, (std::vector<int>{3, 14, 41, 42, 47}));
}

TEST(FapTable, LeftRightPairsAreAdjacentSameGroup) {
  EXPECT_EQ(LeftRightFapPairs().size(), 23u);
  for (const auto& p : LeftRightFapPairs()) {
    EXPECT_EQ(p[1], p[0] + 1);
    EXPECT_EQ(Fap(p[0]).group, Fap(p[1]).group);
    EXPECT_EQ(Fap(p[0]).unit, Fap(p[1]).unit);
  }
}

TEST(FapTable, VisemesAndExpressions) {
  EXPECT_EQ(ExpressionName(3), "anger");
  EXPECT_EQ(ExpressionByName("surprise"), 6);
  EXPECT_EQ(VisemeName(1), "p_b_m");
  EXPECT_EQ(VisemeName(99), "?");
}

}  // namespace
}  // namespace fba
