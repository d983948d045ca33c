// The BAP table (fba-bap.md §4-§6): the 186 standard BAPs as rows, one per line as the spec lists
// them; the 110 extension BAPs follow a rule and are generated. Group, position and coding index
// are derived from the group lists (§5), never written twice. Compile-time checks below tie the
// rows, the group lists and the two BQP tables together.
#include "fba/bap_table.h"

#include <array>

namespace fba {
namespace {

constexpr BapKind R = BapKind::kRotation;
constexpr BapKind T = BapKind::kTranslation;

struct Row {
  int number;
  std::string_view name;
  int bqp_reference;
  int bqp_standard;
  int axis;
  BapKind kind;
};

// Columns: number, name, BQP of the reference (compiled) table, BQP of the disabled "standard"
// table, Visage rotation-axis code, kind. Names: Visage FBAPs.h, except BAP 99, which Visage
// spells vt_10_roll (Greta's vt10_roll is used, as in the spec).
constexpr std::array<Row, kNumStandardBaps> kStandardRows = {{
    {1, "sacroiliac_tilt", 170, 64, -1, R},
    {2, "sacroiliac_torsion", 170, 64, 2, R},
    {3, "sacroiliac_roll", 170, 64, 3, R},
    {4, "l_hip_flexion", 170, 128, -1, R},
    {5, "r_hip_flexion", 170, 128, -1, R},
    {6, "l_hip_abduct", 170, 128, 3, R},
    {7, "r_hip_abduct", 170, 128, 3, R},
    {8, "l_hip_twisting", 256, 256, -2, R},
    {9, "r_hip_twisting", 256, 256, -2, R},
    {10, "l_knee_flexion", 170, 128, -1, R},
    {11, "r_knee_flexion", 170, 128, -1, R},
    {12, "l_knee_twisting", 256, 256, -2, R},
    {13, "r_knee_twisting", 256, 256, -2, R},
    {14, "l_ankle_flexion", 170, 128, -1, R},
    {15, "r_ankle_flexion", 170, 128, -1, R},
    {16, "l_ankle_twisting", 256, 256, -2, R},
    {17, "r_ankle_twisting", 256, 256, -2, R},
    {18, "l_subtalar_flexion", 256, 256, 3, R},
    {19, "r_subtalar_flexion", 256, 256, 3, R},
    {20, "l_midtarsal_twisting", 256, 256, 3, R},
    {21, "r_midtarsal_twisting", 256, 256, 3, R},
    {22, "l_metatarsal_flexion", 256, 256, -1, R},
    {23, "r_metatarsal_flexion", 256, 256, -1, R},
    {24, "l_sternoclavicular_abduct", 170, 128, 3, R},
    {25, "r_sternoclavicular_abduct", 170, 128, 3, R},
    {26, "l_sternoclavicular_rotate", 170, 128, 2, R},
    {27, "r_sternoclavicular_rotate", 170, 128, 2, R},
    {28, "l_acromioclavicular_abduct", 170, 128, 3, R},
    {29, "r_acromioclavicular_abduct", 170, 128, 3, R},
    {30, "l_acromioclavicular_rotate", 170, 128, 2, R},
    {31, "r_acromioclavicular_rotate", 170, 128, 2, R},
    {32, "l_shoulder_flexion", 170, 64, -1, R},
    {33, "r_shoulder_flexion", 170, 64, -1, R},
    {34, "l_shoulder_abduct", 170, 64, 3, R},
    {35, "r_shoulder_abduct", 170, 64, 3, R},
    {36, "l_shoulder_twisting", 256, 256, -2, R},
    {37, "r_shoulder_twisting", 256, 256, -2, R},
    {38, "l_elbow_flexion", 170, 64, -1, R},
    {39, "r_elbow_flexion", 170, 64, -1, R},
    {40, "l_elbow_twisting", 256, 256, -2, R},
    {41, "r_elbow_twisting", 256, 256, -2, R},
    {42, "l_wrist_flexion", 170, 128, -3, R},
    {43, "r_wrist_flexion", 170, 128, -3, R},
    {44, "l_wrist_pivot", 170, 128, -1, R},
    {45, "r_wrist_pivot", 170, 128, -1, R},
    {46, "l_wrist_twisting", 256, 256, -2, R},
    {47, "r_wrist_twisting", 256, 256, -2, R},
    {48, "skullbase_roll", 170, 128, 3, R},
    {49, "skullbase_torsion", 170, 128, 2, R},
    {50, "skullbase_tilt", 170, 128, -1, R},
    {51, "vc1_roll", 256, 256, 3, R},
    {52, "vc1_torsion", 256, 256, 2, R},
    {53, "vc1_tilt", 256, 256, -1, R},
    {54, "vc2_roll", 170, 128, 3, R},
    {55, "vc2_torsion", 170, 128, 2, R},
    {56, "vc2_tilt", 170, 128, -1, R},
    {57, "vc3_roll", 256, 256, 3, R},
    {58, "vc3_torsion", 256, 256, 2, R},
    {59, "vc3_tilt", 256, 256, -1, R},
    {60, "vc4_roll", 170, 128, 3, R},
    {61, "vc4_torsion", 170, 128, 2, R},
    {62, "vc4_tilt", 170, 128, -1, R},
    {63, "vc5_roll", 256, 256, 3, R},
    {64, "vc5_torsion", 256, 256, 2, R},
    {65, "vc5_tilt", 256, 256, -1, R},
    {66, "vc6_roll", 256, 256, 3, R},
    {67, "vc6_torsion", 256, 256, 2, R},
    {68, "vc6_tilt", 256, 256, -1, R},
    {69, "vc7_roll", 256, 256, 3, R},
    {70, "vc7_torsion", 256, 256, 2, R},
    {71, "vc7_tilt", 256, 256, -1, R},
    {72, "vt1_roll", 170, 128, 3, R},
    {73, "vt1_torsion", 170, 128, 2, R},
    {74, "vt1_tilt", 170, 128, -1, R},
    {75, "vt2_roll", 256, 256, 3, R},
    {76, "vt2_torsion", 256, 256, 2, R},
    {77, "vt2_tilt", 256, 256, -1, R},
    {78, "vt3_roll", 256, 256, 3, R},
    {79, "vt3_torsion", 256, 256, 2, R},
    {80, "vt3_tilt", 256, 256, -1, R},
    {81, "vt4_roll", 256, 256, 3, R},
    {82, "vt4_torsion", 256, 256, 2, R},
    {83, "vt4_tilt", 256, 256, -1, R},
    {84, "vt5_roll", 256, 256, 3, R},
    {85, "vt5_torsion", 256, 256, 2, R},
    {86, "vt5_tilt", 256, 256, -1, R},
    {87, "vt6_roll", 170, 128, 3, R},
    {88, "vt6_torsion", 170, 128, 2, R},
    {89, "vt6_tilt", 170, 128, -1, R},
    {90, "vt7_roll", 256, 256, 3, R},
    {91, "vt7_torsion", 256, 256, 2, R},
    {92, "vt7_tilt", 256, 256, -1, R},
    {93, "vt8_roll", 256, 256, 3, R},
    {94, "vt8_torsion", 256, 256, 2, R},
    {95, "vt8_tilt", 256, 256, -1, R},
    {96, "vt9_roll", 256, 256, 3, R},
    {97, "vt9_torsion", 256, 256, 2, R},
    {98, "vt9_tilt", 256, 256, -1, R},
    {99, "vt10_roll", 170, 128, 3, R},
    {100, "vt10_torsion", 170, 128, 2, R},
    {101, "vt10_tilt", 170, 128, -1, R},
    {102, "vt11_roll", 256, 256, 3, R},
    {103, "vt11_torsion", 256, 256, 2, R},
    {104, "vt11_tilt", 256, 256, -1, R},
    {105, "vt12_roll", 256, 256, 3, R},
    {106, "vt12_torsion", 256, 256, 2, R},
    {107, "vt12_tilt", 256, 256, -1, R},
    {108, "vl1_roll", 170, 128, 3, R},
    {109, "vl1_torsion", 170, 128, 2, R},
    {110, "vl1_tilt", 170, 128, -1, R},
    {111, "vl2_roll", 256, 256, 3, R},
    {112, "vl2_torsion", 256, 256, 2, R},
    {113, "vl2_tilt", 256, 256, -1, R},
    {114, "vl3_roll", 170, 128, 3, R},
    {115, "vl3_torsion", 170, 128, 2, R},
    {116, "vl3_tilt", 170, 128, -1, R},
    {117, "vl4_roll", 256, 256, 3, R},
    {118, "vl4_torsion", 256, 256, 2, R},
    {119, "vl4_tilt", 256, 256, -1, R},
    {120, "vl5_roll", 170, 128, 3, R},
    {121, "vl5_torsion", 170, 128, 2, R},
    {122, "vl5_tilt", 170, 128, -1, R},
    {123, "l_pinky0_flexion", 512, 512, -1, R},
    {124, "r_pinky0_flexion", 512, 512, -1, R},
    {125, "l_pinky1_flexion", 170, 128, -1, R},
    {126, "r_pinky1_flexion", 170, 128, -1, R},
    {127, "l_pinky1_pivot", 170, 128, 3, R},
    {128, "r_pinky1_pivot", 170, 128, 3, R},
    {129, "l_pinky1_twisting", 256, 256, -2, R},
    {130, "r_pinky1_twisting", 256, 256, -2, R},
    {131, "l_pinky2_flexion", 170, 128, -1, R},
    {132, "r_pinky2_flexion", 170, 128, -1, R},
    {133, "l_pinky3_flexion", 170, 128, -1, R},
    {134, "r_pinky3_flexion", 170, 128, -1, R},
    {135, "l_ring0_flexion", 256, 256, -1, R},
    {136, "r_ring0_flexion", 256, 256, -1, R},
    {137, "l_ring1_flexion", 170, 128, -1, R},
    {138, "r_ring1_flexion", 170, 128, -1, R},
    {139, "l_ring1_pivot", 170, 128, 3, R},
    {140, "r_ring1_pivot", 170, 128, 3, R},
    {141, "l_ring1_twisting", 256, 256, -2, R},
    {142, "r_ring1_twisting", 256, 256, -2, R},
    {143, "l_ring2_flexion", 170, 128, -1, R},
    {144, "r_ring2_flexion", 170, 128, -1, R},
    {145, "l_ring3_flexion", 170, 128, -1, R},
    {146, "r_ring3_flexion", 170, 128, -1, R},
    {147, "l_middle0_flexion", 256, 256, -1, R},
    {148, "r_middle0_flexion", 256, 256, -1, R},
    {149, "l_middle1_flexion", 170, 128, -1, R},
    {150, "r_middle1_flexion", 170, 128, -1, R},
    {151, "l_middle1_pivot", 170, 128, 3, R},
    {152, "r_middle1_pivot", 170, 128, 3, R},
    {153, "l_middle1_twisting", 256, 256, -2, R},
    {154, "r_middle1_twisting", 256, 256, -2, R},
    {155, "l_middle2_flexion", 170, 128, -1, R},
    {156, "r_middle2_flexion", 170, 128, -1, R},
    {157, "l_middle3_flexion", 170, 128, -1, R},
    {158, "r_middle3_flexion", 170, 128, -1, R},
    {159, "l_index0_flexion", 256, 256, -1, R},
    {160, "r_index0_flexion", 256, 256, -1, R},
    {161, "l_index1_flexion", 170, 128, -1, R},
    {162, "r_index1_flexion", 170, 128, -1, R},
    {163, "l_index1_pivot", 170, 128, 3, R},
    {164, "r_index1_pivot", 170, 128, 3, R},
    {165, "l_index1_twisting", 256, 256, -2, R},
    {166, "r_index1_twisting", 256, 256, -2, R},
    {167, "l_index2_flexion", 170, 128, -1, R},
    {168, "r_index2_flexion", 170, 128, -1, R},
    {169, "l_index3_flexion", 170, 128, -1, R},
    {170, "r_index3_flexion", 170, 128, -1, R},
    {171, "l_thumb1_flexion", 170, 128, -1, R},
    {172, "r_thumb1_flexion", 170, 128, -1, R},
    {173, "l_thumb1_pivot", 170, 128, 3, R},
    {174, "r_thumb1_pivot", 170, 128, 3, R},
    {175, "l_thumb1_twisting", 256, 256, -2, R},
    {176, "r_thumb1_twisting", 256, 256, -2, R},
    {177, "l_thumb2_flexion", 170, 128, -1, R},
    {178, "r_thumb2_flexion", 170, 128, -1, R},
    {179, "l_thumb3_flexion", 170, 128, -1, R},
    {180, "r_thumb3_flexion", 170, 128, -1, R},
    {181, "HumanoidRoot_tr_vertical", 2, 64, 5, T},
    {182, "HumanoidRoot_tr_lateral", 2, 64, 4, T},
    {183, "HumanoidRoot_tr_frontal", 2, 64, 6, T},
    {184, "HumanoidRoot_rt_body_turn", 170, 64, 2, R},
    {185, "HumanoidRoot_rt_body_roll", 170, 64, 3, R},
    {186, "HumanoidRoot_rt_body_tilt", 170, 64, 1, R},
}};

// The group lists of the standard BAPs in coding order (E/D's bap_mask_index, §5). Groups 20-24
// are the extension BAPs 187-296, 22 each, ascending; they are appended by MakeCodingOrder().
constexpr std::array<uint16_t, kNumStandardBaps> kStandardCodingOrder = {
    1,   2,   3,                                                                          // 1
    4,   6,   10,  14,                                                                    // 2
    5,   7,   11,  15,                                                                    // 3
    8,   12,  16,  18,  20,  22,                                                          // 4
    9,   13,  17,  19,  21,  23,                                                          // 5
    32,  34,  36,  38,  42,                                                               // 6
    33,  35,  37,  39,  43,                                                               // 7
    24,  26,  28,  30,  40,  44,  46,                                                     // 8
    25,  27,  29,  31,  41,  45,  47,                                                     // 9
    48,  49,  50,  60,  61,  62,  87,  88,  89,  114, 115, 116,                           // 10
    54,  55,  56,  72,  73,  74,  99,  100, 101, 108, 109, 110, 120, 121, 122,            // 11
    57,  58,  59,  66,  67,  68,  81,  82,  83,  93,  94,  95,  105, 106, 107, 117, 118, 119,  // 12
    63,  64,  65,  69,  70,  71,  75,  76,  77,  90,  91,  92,  102, 103, 104, 111, 112, 113,  // 13
    51,  52,  53,  78,  79,  80,  84,  85,  86,  96,  97,  98,                           // 14
    125, 131, 133, 137, 143, 145, 149, 155, 157, 161, 167, 169, 171, 173, 177, 179,       // 15
    126, 132, 134, 138, 144, 146, 150, 156, 158, 162, 168, 170, 172, 174, 178, 180,       // 16
    123, 127, 129, 135, 139, 141, 147, 151, 153, 159, 163, 165, 175,                      // 17
    124, 128, 130, 136, 140, 142, 148, 152, 154, 160, 164, 166, 176,                      // 18
    181, 182, 183, 184, 185, 186,                                                         // 19
};

constexpr std::array<int, kNumBapGroups> kGroupSizes = {3,  4,  4,  6,  6,  5,  5,  7,  7,  12, 15, 18,
                                                        18, 12, 16, 16, 13, 13, 6,  22, 22, 22, 22, 22};

constexpr std::array<std::string_view, kNumBapGroups> kGroupLabels = {
    "pelvis",       "left leg 1",   "right leg 1",  "left leg 2",   "right leg 2",  "left arm 1",
    "right arm 1",  "left arm 2",   "right arm 2",  "spine 1",      "spine 2",      "spine 3",
    "spine 4",      "spine 5",      "left hand 1",  "right hand 1", "left hand 2",  "right hand 2",
    "global positioning (HumanoidRoot)", "extension 1", "extension 2", "extension 3", "extension 4",
    "extension 5"};

constexpr std::array<uint16_t, kNumBaps> MakeCodingOrder() {
  std::array<uint16_t, kNumBaps> order{};
  for (size_t i = 0; i < kStandardCodingOrder.size(); ++i) order[i] = kStandardCodingOrder[i];
  for (int b = kNumStandardBaps + 1; b <= kNumBaps; ++b) order[static_cast<size_t>(b - 1)] = static_cast<uint16_t>(b);
  return order;
}
constexpr std::array<uint16_t, kNumBaps> kCodingOrder = MakeCodingOrder();

// "extensionBap187" .. "extensionBap296", as GPAC's BIFS BAP node names the fields.
constexpr int kExtensionNameLength = 15;
constexpr int kNumExtensionBaps = kNumBaps - kNumStandardBaps;
constexpr std::array<std::array<char, kExtensionNameLength>, kNumExtensionBaps> MakeExtensionNames() {
  std::array<std::array<char, kExtensionNameLength>, kNumExtensionBaps> names{};
  constexpr std::string_view kPrefix = "extensionBap";
  for (int i = 0; i < kNumExtensionBaps; ++i) {
    auto& name = names[static_cast<size_t>(i)];
    for (size_t c = 0; c < kPrefix.size(); ++c) name[c] = kPrefix[c];
    const int number = kNumStandardBaps + 1 + i;
    name[12] = static_cast<char>('0' + number / 100);
    name[13] = static_cast<char>('0' + number / 10 % 10);
    name[14] = static_cast<char>('0' + number % 10);
  }
  return names;
}
constexpr auto kExtensionNames = MakeExtensionNames();

constexpr BapUnit UnitOf(BapKind kind) {
  switch (kind) {
    case BapKind::kRotation: return BapUnit::kAngle;
    case BapKind::kTranslation: return BapUnit::kLength;
    case BapKind::kExtension: return BapUnit::kNone;
  }
  return BapUnit::kNone;
}

constexpr std::array<BapInfo, kNumBaps> MakeTable() {
  std::array<BapInfo, kNumBaps> table{};
  for (int i = 0; i < kNumBaps; ++i) {
    BapInfo& info = table[static_cast<size_t>(i)];
    if (i < kNumStandardBaps) {
      const Row& row = kStandardRows[static_cast<size_t>(i)];
      info = {row.number, row.name, 0, 0, 0, row.bqp_reference, row.bqp_standard, row.axis, row.kind, UnitOf(row.kind)};
    } else {
      const auto& name = kExtensionNames[static_cast<size_t>(i - kNumStandardBaps)];
      info = {i + 1, std::string_view(name.data(), name.size()), 0, 0, 0, 1, 1, 0, BapKind::kExtension,
              BapUnit::kNone};
    }
  }
  int coding_index = 0;
  for (int g = 0; g < kNumBapGroups; ++g) {
    for (int j = 0; j < kGroupSizes[static_cast<size_t>(g)]; ++j, ++coding_index) {
      BapInfo& info = table[kCodingOrder[static_cast<size_t>(coding_index)] - 1u];
      info.group = g + 1;
      info.position = j;
      info.coding_index = coding_index;
    }
  }
  return table;
}
constexpr std::array<BapInfo, kNumBaps> kBaps = MakeTable();

constexpr std::array<BapGroupInfo, kNumBapGroups> MakeGroups() {
  std::array<BapGroupInfo, kNumBapGroups> groups{};
  size_t first = 0;
  for (size_t g = 0; g < groups.size(); ++g) {
    const auto size = static_cast<size_t>(kGroupSizes[g]);
    groups[g] = {static_cast<int>(g) + 1, kGroupLabels[g], static_cast<int>(first),
                 std::span<const uint16_t>(kCodingOrder).subspan(first, size)};
    first += size;
  }
  return groups;
}
constexpr std::array<BapGroupInfo, kNumBapGroups> kGroups = MakeGroups();

constexpr std::array<int, kMaxBapQuant + 1> kPredScale = {0,  1,  2,  3,  5,  7,  9,  11, 14,  17,  20,
                                                          23, 27, 31, 35, 39, 43, 47, 52, 57,  62,  67,
                                                          72, 77, 82, 88, 94, 100, 106, 113, 120, 127};

// --- compile-time checks -------------------------------------------------------------------

constexpr bool RowsAreNumberedInOrder() {
  for (int i = 0; i < kNumBaps; ++i)
    if (kBaps[static_cast<size_t>(i)].number != i + 1) return false;
  return true;
}
static_assert(RowsAreNumberedInOrder(), "BAP rows out of order");

// Every BAP in exactly one group, ascending inside each group (§5: "the list happens to be
// ascending"), and the sizes add up.
constexpr bool CodingOrderIsAPermutation() {
  std::array<bool, kNumBaps + 1> seen{};
  int total = 0;
  for (int size : kGroupSizes) total += size;
  if (total != kNumBaps) return false;
  for (uint16_t b : kCodingOrder) {
    if (b < 1 || b > kNumBaps || seen[b]) return false;
    seen[b] = true;
  }
  for (const BapGroupInfo& g : kGroups)
    for (size_t j = 1; j < g.members.size(); ++j)
      if (g.members[j] <= g.members[j - 1]) return false;
  return true;
}
static_assert(CodingOrderIsAPermutation(), "BAP coding order is not a permutation of 1..296");

constexpr int MarkersPerSet() {
  int markers = 0;
  for (const BapGroupInfo& g : kGroups) markers += g.markers_per_minmax_set();
  return markers;
}
static_assert(MarkersPerSet() == kBapMinMaxMarkersPerSet, "83 markers per min/max set (§2.4)");

// The reference table is the standard one with every 64 and 128 raised to 170, except the
// HumanoidRoot translations 181-183, which get 2; 102 entries differ (§6.1).
constexpr bool BqpTablesAgreeWithTheRule() {
  int differences = 0;
  for (const BapInfo& b : kBaps) {
    const bool translation = b.number >= 181 && b.number <= 183;
    if (translation != (b.kind == BapKind::kTranslation)) return false;
    if (b.is_extension() != (b.number > kNumStandardBaps)) return false;
    int expected = b.bqp_standard;
    if (b.bqp_standard == 64 || b.bqp_standard == 128) expected = translation ? 2 : 170;
    if (b.bqp_reference != expected) return false;
    if (b.bqp_reference != b.bqp_standard) ++differences;
  }
  return differences == 102;
}
static_assert(BqpTablesAgreeWithTheRule(), "BQP tables disagree with fba-bap.md §6.1");

}  // namespace

std::string_view BapKindName(BapKind kind) {
  switch (kind) {
    case BapKind::kRotation: return "rotation";
    case BapKind::kTranslation: return "translation";
    case BapKind::kExtension: return "extension";
  }
  return "?";
}

std::string_view BapUnitName(BapUnit unit) {
  switch (unit) {
    case BapUnit::kAngle: return "angle";
    case BapUnit::kLength: return "length";
    case BapUnit::kNone: return "app";
  }
  return "?";
}

std::string_view BqpTableName(BqpTable table) {
  return table == BqpTable::kReference ? "reference" : "standard";
}

std::optional<BqpTable> BqpTableByName(std::string_view name) {
  for (BqpTable table : kBqpTables)
    if (name == BqpTableName(table)) return table;
  return std::nullopt;
}

const BapInfo& Bap(int number) { return kBaps[static_cast<size_t>(number - 1)]; }
std::span<const BapInfo, kNumBaps> AllBaps() { return kBaps; }

std::optional<int> BapNumberByName(std::string_view name) {
  for (const BapInfo& b : kBaps)
    if (b.name == name) return b.number;
  return std::nullopt;
}

const BapGroupInfo& BapGroup(int group) { return kGroups[static_cast<size_t>(group - 1)]; }
std::span<const BapGroupInfo, kNumBapGroups> AllBapGroups() { return kGroups; }
std::span<const uint16_t, kNumBaps> BapCodingOrder() { return kCodingOrder; }
int BapPredScale(int bap_quant) { return kPredScale[static_cast<size_t>(bap_quant)]; }

}  // namespace fba
