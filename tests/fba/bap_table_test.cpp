// The BAP table against fba-bap.md: §4 rows spot-checked, §5 groups and coding order, both §6
// BQP tables by the spec's own ranges, the §3.3 pred-scale table.
#include "fba/bap_table.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace fba {
namespace {

// A closed range of BAP numbers, as §6.1 lists them ("4–7, 10–11, ...").
struct Span {
  int first;
  int last;
};

std::set<int> Expand(std::initializer_list<Span> spans) {
  std::set<int> out;
  for (const Span& s : spans)
    for (int b = s.first; b <= s.last; ++b) out.insert(b);
  return out;
}

std::set<int> BapsWithBqp(BqpTable table, int bqp) {
  std::set<int> out;
  for (const BapInfo& b : AllBaps())
    if (b.bqp(table) == bqp) out.insert(b.number);
  return out;
}

TEST(BapTable, NumbersNamesAndKinds) {
  ASSERT_EQ(AllBaps().size(), 296u);
  int rotations = 0, translations = 0, extensions = 0;
  for (const BapInfo& b : AllBaps()) {
    EXPECT_EQ(&Bap(b.number), &b);
    EXPECT_FALSE(b.name.empty()) << b.number;
    EXPECT_EQ(BapNumberByName(b.name), b.number) << b.name;  // names are unique
    rotations += b.kind == BapKind::kRotation;
    translations += b.kind == BapKind::kTranslation;
    extensions += b.kind == BapKind::kExtension;
  }
  EXPECT_EQ(rotations, 183);
  EXPECT_EQ(translations, 3);
  EXPECT_EQ(extensions, 110);
  EXPECT_EQ(Bap(1).name, "sacroiliac_tilt");
  EXPECT_EQ(Bap(38).name, "l_elbow_flexion");
  EXPECT_EQ(Bap(99).name, "vt10_roll");  // Visage spells it vt_10_roll; the spec uses Greta's
  EXPECT_EQ(Bap(181).name, "HumanoidRoot_tr_vertical");
  EXPECT_EQ(Bap(186).name, "HumanoidRoot_rt_body_tilt");
  EXPECT_EQ(Bap(187).name, "extensionBap187");
  EXPECT_EQ(Bap(296).name, "extensionBap296");
  EXPECT_EQ(Bap(181).kind, BapKind::kTranslation);
  EXPECT_EQ(Bap(181).unit, BapUnit::kLength);
  EXPECT_EQ(Bap(184).kind, BapKind::kRotation);
  EXPECT_EQ(Bap(184).unit, BapUnit::kAngle);
  EXPECT_EQ(Bap(200).unit, BapUnit::kNone);
  EXPECT_TRUE(Bap(187).is_extension());
  EXPECT_FALSE(Bap(186).is_extension());
  // Axis codes (§4 column "axis"): HumanoidRoot 181-186 = 5 4 6 2 3 1; extensions 0.
  EXPECT_EQ(Bap(181).axis, 5);
  EXPECT_EQ(Bap(182).axis, 4);
  EXPECT_EQ(Bap(186).axis, 1);
  EXPECT_EQ(Bap(1).axis, -1);
  EXPECT_EQ(Bap(42).axis, -3);
  EXPECT_EQ(Bap(250).axis, 0);
  EXPECT_FALSE(BapNumberByName("no_such_bap").has_value());
}

TEST(BapTable, GroupAndPositionOfSpecRows) {
  // (BAP, group, j) from the spec's §4 table.
  const int rows[][3] = {{1, 1, 0},    {4, 2, 0},    {14, 2, 3},   {23, 5, 5},    {24, 8, 0},    {40, 8, 4},
                         {47, 9, 6},   {48, 10, 0},  {51, 14, 0},  {99, 11, 6},   {116, 10, 11}, {119, 12, 17},
                         {123, 17, 0}, {175, 17, 12}, {180, 16, 15}, {184, 19, 3}, {187, 20, 0},  {208, 20, 21},
                         {209, 21, 0}, {296, 24, 21}};
  for (const auto& r : rows) {
    SCOPED_TRACE(r[0]);
    EXPECT_EQ(Bap(r[0]).group, r[1]);
    EXPECT_EQ(Bap(r[0]).position, r[2]);
  }
}

TEST(BapTable, GroupsAndCodingOrder) {
  const int sizes[kNumBapGroups] = {3, 4, 4, 6, 6, 5, 5, 7, 7, 12, 15, 18, 18, 12, 16, 16, 13, 13, 6, 22, 22, 22, 22, 22};
  const int markers[kNumBapGroups] = {1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 4, 5, 5, 3, 4, 4, 4, 4, 2, 6, 6, 6, 6, 6};
  int total_markers = 0;
  for (int g = 1; g <= kNumBapGroups; ++g) {
    const BapGroupInfo& group = BapGroup(g);
    EXPECT_EQ(group.number, g);
    EXPECT_EQ(group.size(), sizes[g - 1]) << "group " << g;
    EXPECT_EQ(group.markers_per_minmax_set(), markers[g - 1]) << "group " << g;
    total_markers += group.markers_per_minmax_set();
    for (int j = 0; j < group.size(); ++j) {
      const BapInfo& b = Bap(group.members[static_cast<size_t>(j)]);
      EXPECT_EQ(b.group, g);
      EXPECT_EQ(b.position, j);
      EXPECT_EQ(b.coding_index, group.first_coding_index + j);
      EXPECT_EQ(BapCodingOrder()[static_cast<size_t>(b.coding_index)], b.number);
    }
  }
  EXPECT_EQ(total_markers, kBapMinMaxMarkersPerSet);
  EXPECT_EQ(total_markers, 83);

  // §5's member lists where the groups interleave.
  EXPECT_EQ(std::vector<int>(BapGroup(2).members.begin(), BapGroup(2).members.end()), (std::vector<int>{4, 6, 10, 14}));
  EXPECT_EQ(std::vector<int>(BapGroup(8).members.begin(), BapGroup(8).members.end()),
            (std::vector<int>{24, 26, 28, 30, 40, 44, 46}));
  EXPECT_EQ(std::vector<int>(BapGroup(11).members.begin(), BapGroup(11).members.end()),
            (std::vector<int>{54, 55, 56, 72, 73, 74, 99, 100, 101, 108, 109, 110, 120, 121, 122}));
  EXPECT_EQ(std::vector<int>(BapGroup(17).members.begin(), BapGroup(17).members.end()),
            (std::vector<int>{123, 127, 129, 135, 139, 141, 147, 151, 153, 159, 163, 165, 175}));
  EXPECT_EQ(BapGroup(19).members.front(), 181);
  EXPECT_EQ(BapGroup(24).members.back(), 296);

  // The flattened order of §5 starts 1-3 · 4 6 10 14 · 5 7 11 15 · 8 12 ... and is a permutation.
  const std::vector<int> head = {1, 2, 3, 4, 6, 10, 14, 5, 7, 11, 15, 8, 12, 16, 18, 20, 22, 9, 13, 17, 19, 21, 23,
                                 32, 34, 36, 38, 42, 33, 35, 37, 39, 43, 24};
  for (size_t i = 0; i < head.size(); ++i) EXPECT_EQ(BapCodingOrder()[i], head[i]) << i;
  EXPECT_EQ(std::set<int>(BapCodingOrder().begin(), BapCodingOrder().end()).size(), 296u);
  EXPECT_EQ(Bap(184).coding_index, 183);  // the §3.7 example's BAP: group 19 starts at 180
  EXPECT_EQ(BapGroup(19).first_coding_index, 180);
  EXPECT_EQ(BapGroup(20).first_coding_index, 186);
}

TEST(BapTable, ReferenceBqpTableMatchesSpec61) {
  const BqpTable t = BqpTable::kReference;
  EXPECT_EQ(BapsWithBqp(t, 1), Expand({{187, 296}}));
  EXPECT_EQ(BapsWithBqp(t, 2), Expand({{181, 183}}));
  EXPECT_EQ(BapsWithBqp(t, 512), Expand({{123, 124}}));
  EXPECT_EQ(BapsWithBqp(t, 170),
            Expand({{1, 7},     {10, 11},   {14, 15},   {24, 35},   {38, 39},   {42, 45},   {48, 50},
                    {54, 56},   {60, 62},   {72, 74},   {87, 89},   {99, 101},  {108, 110}, {114, 116},
                    {120, 122}, {125, 128}, {131, 134}, {137, 140}, {143, 146}, {149, 152}, {155, 158},
                    {161, 164}, {167, 174}, {177, 180}, {184, 186}}));
  EXPECT_EQ(BapsWithBqp(t, 256).size(), 82u);
  EXPECT_EQ(BapsWithBqp(t, 64).size() + BapsWithBqp(t, 128).size(), 0u);
}

TEST(BapTable, StandardBqpTableMatchesSpec61) {
  const BqpTable t = BqpTable::kStandard;
  EXPECT_EQ(BapsWithBqp(t, 1), Expand({{187, 296}}));
  EXPECT_EQ(BapsWithBqp(t, 512), Expand({{123, 124}}));
  EXPECT_EQ(BapsWithBqp(t, 64), Expand({{1, 3}, {32, 35}, {38, 39}, {181, 186}}));
  EXPECT_EQ(BapsWithBqp(t, 128),
            Expand({{4, 7},     {10, 11},   {14, 15},   {24, 31},   {42, 45},   {48, 50},   {54, 56},
                    {60, 62},   {72, 74},   {87, 89},   {99, 101},  {108, 110}, {114, 116}, {120, 122},
                    {125, 128}, {131, 134}, {137, 140}, {143, 146}, {149, 152}, {155, 158}, {161, 164},
                    {167, 174}, {177, 180}}));
  EXPECT_EQ(BapsWithBqp(t, 256),
            Expand({{8, 9},     {12, 13},   {16, 23},   {36, 37},   {40, 41},   {46, 47},   {51, 53},
                    {57, 59},   {63, 71},   {75, 86},   {90, 98},   {102, 107}, {111, 113}, {117, 119},
                    {129, 130}, {135, 136}, {141, 142}, {147, 148}, {153, 154}, {159, 160}, {165, 166},
                    {175, 176}}));
  EXPECT_EQ(BapsWithBqp(t, 256), BapsWithBqp(BqpTable::kReference, 256));
  EXPECT_EQ(BapsWithBqp(t, 2).size() + BapsWithBqp(t, 170).size(), 0u);
}

TEST(BapTable, TheTablesDifferIn102Baps) {
  int to170_from128 = 0, to170_from64 = 0, to2_from64 = 0, other = 0;
  for (const BapInfo& b : AllBaps()) {
    if (b.bqp_reference == b.bqp_standard) continue;
    if (b.bqp_reference == 170 && b.bqp_standard == 128) ++to170_from128;
    else if (b.bqp_reference == 170 && b.bqp_standard == 64) ++to170_from64;
    else if (b.bqp_reference == 2 && b.bqp_standard == 64) ++to2_from64;
    else ++other;
  }
  EXPECT_EQ(to170_from128, 87);
  EXPECT_EQ(to170_from64, 12);
  EXPECT_EQ(to2_from64, 3);
  EXPECT_EQ(other, 0);
  EXPECT_EQ(Bap(38).bqp(BqpTable::kReference), 170);
  EXPECT_EQ(Bap(38).bqp(BqpTable::kStandard), 64);
  EXPECT_EQ(BqpTableByName("reference"), BqpTable::kReference);
  EXPECT_EQ(BqpTableByName("standard"), BqpTable::kStandard);
  EXPECT_EQ(BqpTableName(BqpTable::kStandard), "standard");
  EXPECT_FALSE(BqpTableByName("iso").has_value());
}

TEST(BapTable, PredScaleAndSteps) {
  const int scale[32] = {0,  1,  2,  3,  5,  7,  9,  11, 14, 17, 20, 23,  27,  31,  35,  39,
                         43, 47, 52, 57, 62, 67, 72, 77, 82, 88, 94, 100, 106, 113, 120, 127};
  for (int q = 0; q <= kMaxBapQuant; ++q) EXPECT_EQ(BapPredScale(q), scale[q]) << q;
  EXPECT_EQ(BapStep(184, 1, BqpTable::kReference), 170);  // §3.7: level 29 of 5000 is 4930
  EXPECT_EQ(BapStep(181, 1, BqpTable::kReference), 2);
  EXPECT_EQ(BapStep(181, 1, BqpTable::kStandard), 64);
  EXPECT_EQ(BapStep(123, 31, BqpTable::kReference), 512 * 127);
  EXPECT_EQ(BapStep(200, 8, BqpTable::kReference), 14);
  EXPECT_EQ(BapStep(33, 0, BqpTable::kReference), 0);  // bap_quant 0: unquantised
}

TEST(BapTable, KindAndUnitNames) {
  EXPECT_EQ(BapKindName(BapKind::kTranslation), "translation");
  EXPECT_EQ(BapUnitName(BapUnit::kAngle), "angle");  // the track's angle unit (fba/bap_track.h)
  EXPECT_EQ(BapUnitName(BapUnit::kLength), "length");
}

}  // namespace
}  // namespace fba
