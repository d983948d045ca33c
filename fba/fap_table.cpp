#include "fba/fap_table.h"

namespace fba {
namespace {

using U = FapUnit;
using M = FapMotion;
constexpr bool B = true;   // bidirectional
constexpr bool Un = false; // unidirectional

// Columns: number, name, group, unit, U/B, +dir, QP, default I range, default P range,
// feature point, motion, sign of +dir along the motion axis.
// QP and default ranges: fba-bitstream.md §2.1 (E/D, certain). The default I range of FAP 63
// (680 in D's table) is stored as 720 because D rounds every default up to a multiple of 60.
// U/B, +dir, feature point and motion are [memory] (14496-2 Table C-1) and do not affect coding.
// Axes: x toward the face's own left, y up, z out of the face (toward the viewer).
constexpr std::array<FapInfo, kNumFaps> kFaps = {{
    {1, "viseme", 1, U::kNone, B, "", 1, 0, 0, {}, M::kNone, 1},
    {2, "expression", 1, U::kNone, B, "", 1, 0, 0, {}, M::kNone, 1},
    {3, "open_jaw", 2, U::kMNS, Un, "down", 4, 1080, 360, {2, 1}, M::kTranslateY, -1},
    {4, "lower_t_midlip", 2, U::kMNS, B, "down", 2, 600, 180, {2, 2}, M::kTranslateY, -1},
    {5, "raise_b_midlip", 2, U::kMNS, B, "up", 2, 1860, 600, {2, 3}, M::kTranslateY, 1},
    {6, "stretch_l_cornerlip", 2, U::kMW, B, "left", 2, 600, 180, {2, 4}, M::kTranslateX, 1},
    {7, "stretch_r_cornerlip", 2, U::kMW, B, "right", 2, 600, 180, {2, 5}, M::kTranslateX, -1},
    {8, "lower_t_lip_lm", 2, U::kMNS, B, "down", 2, 600, 180, {2, 6}, M::kTranslateY, -1},
    {9, "lower_t_lip_rm", 2, U::kMNS, B, "down", 2, 600, 180, {2, 7}, M::kTranslateY, -1},
    {10, "raise_b_lip_lm", 2, U::kMNS, B, "up", 2, 1860, 600, {2, 8}, M::kTranslateY, 1},
    {11, "raise_b_lip_rm", 2, U::kMNS, B, "up", 2, 1860, 600, {2, 9}, M::kTranslateY, 1},
    {12, "raise_l_cornerlip", 2, U::kMNS, B, "up", 2, 600, 180, {2, 4}, M::kTranslateY, 1},
    {13, "raise_r_cornerlip", 2, U::kMNS, B, "up", 2, 600, 180, {2, 5}, M::kTranslateY, 1},
    {14, "thrust_jaw", 2, U::kMNS, Un, "forward", 1, 600, 180, {2, 1}, M::kTranslateZ, 1},
    {15, "shift_jaw", 2, U::kMW, B, "right", 1, 1080, 360, {2, 1}, M::kTranslateX, -1},
    {16, "push_b_lip", 2, U::kMNS, B, "forward", 1, 1080, 360, {2, 3}, M::kTranslateZ, 1},
    {17, "push_t_lip", 2, U::kMNS, B, "forward", 1, 1080, 360, {2, 2}, M::kTranslateZ, 1},
    {18, "depress_chin", 2, U::kMNS, B, "up", 1, 420, 180, {2, 10}, M::kTranslateY, 1},
    {19, "close_t_l_eyelid", 3, U::kIRISD, B, "down", 1, 1080, 600, {3, 1}, M::kTranslateY, -1},
    {20, "close_t_r_eyelid", 3, U::kIRISD, B, "down", 1, 1080, 600, {3, 2}, M::kTranslateY, -1},
    {21, "close_b_l_eyelid", 3, U::kIRISD, B, "up", 1, 600, 240, {3, 3}, M::kTranslateY, 1},
    {22, "close_b_r_eyelid", 3, U::kIRISD, B, "up", 1, 600, 240, {3, 4}, M::kTranslateY, 1},
    {23, "yaw_l_eyeball", 3, U::kAU, B, "left", 128, 1200, 420, {3, 5}, M::kRotateYaw, 1},
    {24, "yaw_r_eyeball", 3, U::kAU, B, "left", 128, 1200, 420, {3, 6}, M::kRotateYaw, 1},
    {25, "pitch_l_eyeball", 3, U::kAU, B, "down", 128, 900, 300, {3, 5}, M::kRotatePitch, 1},
    {26, "pitch_r_eyeball", 3, U::kAU, B, "down", 128, 900, 300, {3, 6}, M::kRotatePitch, 1},
    {27, "thrust_l_eyeball", 3, U::kES, B, "forward", 1, 600, 180, {3, 5}, M::kTranslateZ, 1},
    {28, "thrust_r_eyeball", 3, U::kES, B, "forward", 1, 600, 180, {3, 6}, M::kTranslateZ, 1},
    {29, "dilate_l_pupil", 3, U::kIRISD, B, "growing", 1, 420, 120, {3, 5}, M::kScale, 1},
    {30, "dilate_r_pupil", 3, U::kIRISD, B, "growing", 1, 420, 120, {3, 6}, M::kScale, 1},
    {31, "raise_l_i_eyebrow", 4, U::kENS, B, "up", 2, 900, 360, {4, 1}, M::kTranslateY, 1},
    {32, "raise_r_i_eyebrow", 4, U::kENS, B, "up", 2, 900, 360, {4, 2}, M::kTranslateY, 1},
    {33, "raise_l_m_eyebrow", 4, U::kENS, B, "up", 2, 900, 360, {4, 3}, M::kTranslateY, 1},
    {34, "raise_r_m_eyebrow", 4, U::kENS, B, "up", 2, 900, 360, {4, 4}, M::kTranslateY, 1},
    {35, "raise_l_o_eyebrow", 4, U::kENS, B, "up", 2, 900, 360, {4, 5}, M::kTranslateY, 1},
    {36, "raise_r_o_eyebrow", 4, U::kENS, B, "up", 2, 900, 360, {4, 6}, M::kTranslateY, 1},
    {37, "squeeze_l_eyebrow", 4, U::kES, B, "right", 1, 900, 300, {4, 1}, M::kTranslateX, -1},
    {38, "squeeze_r_eyebrow", 4, U::kES, B, "left", 1, 900, 300, {4, 2}, M::kTranslateX, 1},
    {39, "puff_l_cheek", 5, U::kES, B, "left", 2, 900, 300, {5, 1}, M::kTranslateX, 1},
    {40, "puff_r_cheek", 5, U::kES, B, "right", 2, 900, 300, {5, 2}, M::kTranslateX, -1},
    {41, "lift_l_cheek", 5, U::kENS, Un, "up", 2, 600, 180, {5, 3}, M::kTranslateY, 1},
    {42, "lift_r_cheek", 5, U::kENS, Un, "up", 2, 600, 180, {5, 4}, M::kTranslateY, 1},
    {43, "shift_tongue_tip", 6, U::kMW, B, "right", 1, 1080, 420, {6, 1}, M::kTranslateX, -1},
    {44, "raise_tongue_tip", 6, U::kMNS, B, "up", 1, 1080, 420, {6, 1}, M::kTranslateY, 1},
    {45, "thrust_tongue_tip", 6, U::kMW, B, "forward", 1, 1080, 420, {6, 1}, M::kTranslateZ, 1},
    {46, "raise_tongue", 6, U::kMNS, B, "up", 1, 1080, 420, {6, 2}, M::kTranslateY, 1},
    {47, "tongue_roll", 6, U::kAU, Un, "concave up", 512, 1080, 420, {6, 3}, M::kScale, 1},
    {48, "head_pitch", 7, U::kAU, B, "down", 170, 1860, 600, {7, 1}, M::kRotatePitch, 1},
    {49, "head_yaw", 7, U::kAU, B, "left", 170, 1860, 600, {7, 1}, M::kRotateYaw, 1},
    {50, "head_roll", 7, U::kAU, B, "right", 170, 1860, 600, {7, 1}, M::kRotateRoll, 1},
    {51, "lower_t_midlip_o", 8, U::kMNS, B, "down", 2, 600, 180, {8, 1}, M::kTranslateY, -1},
    {52, "raise_b_midlip_o", 8, U::kMNS, B, "up", 2, 1860, 600, {8, 2}, M::kTranslateY, 1},
    {53, "stretch_l_cornerlip_o", 8, U::kMW, B, "left", 2, 600, 180, {8, 3}, M::kTranslateX, 1},
    {54, "stretch_r_cornerlip_o", 8, U::kMW, B, "right", 2, 600, 180, {8, 4}, M::kTranslateX, -1},
    {55, "lower_t_lip_lm_o", 8, U::kMNS, B, "down", 2, 600, 180, {8, 5}, M::kTranslateY, -1},
    {56, "lower_t_lip_rm_o", 8, U::kMNS, B, "down", 2, 600, 180, {8, 6}, M::kTranslateY, -1},
    {57, "raise_b_lip_lm_o", 8, U::kMNS, B, "up", 2, 1860, 600, {8, 7}, M::kTranslateY, 1},
    {58, "raise_b_lip_rm_o", 8, U::kMNS, B, "up", 2, 1860, 600, {8, 8}, M::kTranslateY, 1},
    {59, "raise_l_cornerlip_o", 8, U::kMNS, B, "up", 2, 600, 180, {8, 3}, M::kTranslateY, 1},
    {60, "raise_r_cornerlip_o", 8, U::kMNS, B, "up", 2, 600, 180, {8, 4}, M::kTranslateY, 1},
    {61, "stretch_l_nose", 9, U::kENS, B, "left", 1, 540, 120, {9, 1}, M::kTranslateX, 1},
    {62, "stretch_r_nose", 9, U::kENS, B, "right", 1, 540, 120, {9, 2}, M::kTranslateX, -1},
    {63, "raise_nose", 9, U::kENS, B, "up", 1, 720, 180, {9, 3}, M::kTranslateY, 1},
    {64, "bend_nose", 9, U::kENS, B, "right", 1, 900, 180, {9, 3}, M::kTranslateX, -1},
    {65, "raise_l_ear", 10, U::kENS, B, "up", 1, 900, 240, {10, 1}, M::kTranslateY, 1},
    {66, "raise_r_ear", 10, U::kENS, B, "up", 1, 900, 240, {10, 2}, M::kTranslateY, 1},
    {67, "pull_l_ear", 10, U::kENS, B, "left", 1, 900, 300, {10, 3}, M::kTranslateX, 1},
    {68, "pull_r_ear", 10, U::kENS, B, "right", 1, 900, 300, {10, 4}, M::kTranslateX, -1},
}};

// Group boundaries: E/D's mask_index {0,2,18,30,38,42,47,50,60,64,68} as 1-based FAP numbers.
constexpr std::array<FapGroupInfo, kNumGroups> kGroups = {{
    {1, "visemes_expressions", 1, 2},
    {2, "jaw_chin_inner_lips", 3, 18},
    {3, "eyes", 19, 30},
    {4, "eyebrows", 31, 38},
    {5, "cheeks", 39, 42},
    {6, "tongue", 43, 47},
    {7, "head_rotation", 48, 50},
    {8, "outer_lips", 51, 60},
    {9, "nose", 61, 64},
    {10, "ears", 65, 68},
}};

constexpr std::array<std::array<int, 2>, 23> kLeftRightPairs = {{
    {6, 7},   {8, 9},   {10, 11}, {12, 13}, {19, 20}, {21, 22}, {23, 24}, {25, 26},
    {27, 28}, {29, 30}, {31, 32}, {33, 34}, {35, 36}, {37, 38}, {39, 40}, {41, 42},
    {53, 54}, {55, 56}, {57, 58}, {59, 60}, {61, 62}, {65, 66}, {67, 68},
}};

constexpr std::array<std::string_view, kNumVisemes> kVisemeNames = {
    "none", "p_b_m", "f_v", "th_dh", "t_d", "k_g", "ch_j_sh", "s_z",
    "n_l",  "r",     "a",   "e",     "i",   "q",   "u"};

constexpr std::array<std::string_view, kNumExpressions> kExpressionNames = {
    "neutral", "joy", "sadness", "anger", "fear", "disgust", "surprise"};

// Compile-time checks that the table is ordered and consistent with the group table.
constexpr bool TableIsConsistent() {
  for (int i = 0; i < kNumFaps; ++i) {
    const FapInfo& f = kFaps[i];
    if (f.number != i + 1) return false;
    const FapGroupInfo& g = kGroups[f.group - 1];
    if (f.number < g.first_fap || f.number > g.last_fap) return false;
    if (f.number >= kFirstLowLevelFap && (f.default_intra_range % 60 != 0 || f.default_p_range % 60 != 0))
      return false;
  }
  return true;
}
static_assert(TableIsConsistent(), "FAP table out of order or inconsistent with the groups");

}  // namespace

std::string_view FapUnitName(FapUnit unit) {
  switch (unit) {
    case FapUnit::kNone: return "na";
    case FapUnit::kIRISD: return "IRISD";
    case FapUnit::kES: return "ES";
    case FapUnit::kENS: return "ENS";
    case FapUnit::kMNS: return "MNS";
    case FapUnit::kMW: return "MW";
    case FapUnit::kAU: return "AU";
  }
  return "?";
}

const FapInfo& Fap(int number) { return kFaps[static_cast<size_t>(number - 1)]; }
std::span<const FapInfo, kNumFaps> AllFaps() { return kFaps; }

std::optional<int> FapNumberByName(std::string_view name) {
  for (const FapInfo& f : kFaps)
    if (f.name == name) return f.number;
  return std::nullopt;
}

const FapGroupInfo& FapGroup(int group) { return kGroups[static_cast<size_t>(group - 1)]; }
std::span<const FapGroupInfo, kNumGroups> AllFapGroups() { return kGroups; }
std::span<const std::array<int, 2>> LeftRightFapPairs() { return kLeftRightPairs; }

std::string_view VisemeName(int viseme) {
  return (viseme >= 0 && viseme < kNumVisemes) ? kVisemeNames[static_cast<size_t>(viseme)] : "?";
}
std::string_view ExpressionName(int expression) {
  return (expression >= 0 && expression < kNumExpressions) ? kExpressionNames[static_cast<size_t>(expression)]
                                                           : "?";
}
std::optional<int> ExpressionByName(std::string_view name) {
  for (int i = 0; i < kNumExpressions; ++i)
    if (kExpressionNames[static_cast<size_t>(i)] == name) return i;
  return std::nullopt;
}

}  // namespace fba
