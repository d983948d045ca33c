#include "synthesis/archetype_data.h"

#include <algorithm>

#include "fba/fap_table.h"

namespace fba::synthesis {
namespace {

constexpr Table3Cell kStar{CellKind::kAbsent, 0, 0};
constexpr Table3Cell kDash{CellKind::kUnverified, 0, 0};
constexpr Table3Cell M(double mean, double stddev) { return {CellKind::kMeasured, mean, stddev}; }

// Table 3 of the paper, row by row, columns in the paper's order:
//                    anger        sadness        joy            disgust        fear          surprise
// A blank StD cell under a '-' mean (F20/F22 anger, F36 sadness, F54 surprise) is read as '-'.
constexpr Table3Row kTable3[] = {
    {{3}, {kStar, kStar, kDash, kDash, M(291, 189), M(885, 316)}},           // open_jaw
    {{4}, {M(73, 51), kStar, M(-271, 110), M(-234, 109), kDash, kStar}},     // lower_t_midlip
    {{5}, {kStar, kStar, kDash, M(-177, 108), M(218, 135), M(543, 203)}},    // raise_b_midlip
    {{6, 53, 7, 54}, {kStar, kStar, M(234, 98), kStar, kStar, M(-82, 39)}},  // stretch_*_cornerlip(_o)
    {{8}, {kStar, kStar, kStar, kDash, kStar, kStar}},                       // lower_t_lip_lm
    {{9}, {kStar, kStar, kStar, kDash, kStar, kStar}},                       // lower_t_lip_rm
    {{10}, {kStar, kStar, kStar, kDash, kStar, kStar}},                      // raise_b_lip_lm
    {{11}, {kStar, kStar, kStar, kDash, kStar, kStar}},                      // raise_b_lip_rm
    {{19, 21}, {kDash, M(-153, 112), M(-254, 133), M(-203, 148), M(244, 126), M(254, 83)}},  // f12, left eye
    {{20, 22}, {kDash, M(-161, 109), M(-242, 122), M(-211, 145), M(249, 128), M(252, 81)}},  // f13, right eye
    {{31}, {M(-83, 48), M(85, 55), kStar, kStar, M(104, 69), M(224, 103)}},                  // raise_l_i_eyebrow
    {{32}, {M(-85, 51), M(80, 54), kStar, kStar, M(111, 72), M(211, 97)}},                   // raise_r_i_eyebrow
    {{33}, {M(-149, 40), kDash, M(24, 22), M(-80, 53), M(72, 58), M(144, 64)}},              // raise_l_m_eyebrow
    {{34}, {M(-144, 39), kDash, M(25, 22), M(-82, 54), M(75, 60), M(142, 62)}},              // raise_r_m_eyebrow
    {{35}, {M(-66, 35), kDash, kStar, kStar, kDash, M(54, 31)}},                             // raise_l_o_eyebrow
    {{36}, {M(-70, 38), kDash, kStar, kStar, kDash, M(55, 31)}},                             // raise_r_o_eyebrow
    {{37}, {M(57, 28), kStar, kStar, kStar, kDash, kDash}},                                  // squeeze_l_eyebrow
    {{38}, {M(58, 31), kStar, kStar, kStar, kDash, kDash}},                                  // squeeze_r_eyebrow
    {{41}, {kStar, kStar, kDash, kStar, kStar, kStar}},                                      // lift_l_cheek
    {{42}, {kStar, kStar, kDash, kStar, kStar, kStar}},                                      // lift_r_cheek
    {{53}, {kStar, kStar, kDash, kStar, kStar, kDash}},  // stretch_l_cornerlip_o
    {{54}, {kStar, kStar, kStar, kStar, kStar, kDash}},  // stretch_r_cornerlip_o
    {{55}, {kStar, kStar, kStar, kDash, kStar, kStar}},  // lower_t_lip_lm_o
    {{56}, {kStar, kStar, kStar, kDash, kStar, kStar}},  // lower_t_lip_rm_o
    {{57}, {kStar, kStar, kStar, kDash, kStar, kStar}},  // raise_b_lip_lm_o
    {{58}, {kStar, kStar, kStar, kDash, kStar, kStar}},  // raise_b_lip_rm_o
    {{59}, {kStar, kStar, kStar, kDash, kStar, kStar}},  // raise_l_cornerlip_o
    {{60}, {kStar, kStar, kStar, kDash, kStar, kStar}},  // raise_r_cornerlip_o
};

// MPEG-4 archetype number -> the paper's Table 3 column (anger, sadness, joy, disgust, fear, surprise).
constexpr std::array<int, kNumArchetypes + 1> kPaperColumn = {-1, 2, 1, 0, 4, 3, 5};

// Table 1 of the paper, by FAP name, in MPEG-4 archetype order. Two typos of the printed
// table are corrected here:
//  * Joy lists stretch_l_cornerlip, stretch_l_cornerlip_o and stretch_r_cornerlip_o but not
//    stretch_r_cornerlip; the left/right symmetry and Table 3's combined row (which covers
//    F6, F7, F53, F54 for joy) make the missing one stretch_r_cornerlip.
//  * Fear lists lower_t_midlip twice; the second is read as raise_b_midlip, the only mouth
//    FAP for which Table 3 has fear numbers (218 / 135).
constexpr std::string_view kJoyVocabulary[] = {"close_t_l_eyelid",      "close_t_r_eyelid",
                                               "close_b_l_eyelid",      "close_b_r_eyelid",
                                               "stretch_l_cornerlip",   "stretch_r_cornerlip",
                                               "stretch_l_cornerlip_o", "stretch_r_cornerlip_o",
                                               "raise_l_m_eyebrow",     "raise_r_m_eyebrow",
                                               "lower_t_midlip",        "lift_r_cheek",
                                               "lift_l_cheek",          "open_jaw",
                                               "raise_b_midlip"};
constexpr std::string_view kSadnessVocabulary[] = {
    "raise_l_i_eyebrow", "raise_r_i_eyebrow", "close_t_l_eyelid",  "close_t_r_eyelid", "raise_l_m_eyebrow",
    "raise_r_m_eyebrow", "raise_l_o_eyebrow", "raise_r_o_eyebrow", "close_b_l_eyelid", "close_b_r_eyelid"};
constexpr std::string_view kAngerVocabulary[] = {
    "squeeze_l_eyebrow", "squeeze_r_eyebrow", "lower_t_midlip",   "raise_b_midlip",   "raise_l_i_eyebrow",
    "raise_r_i_eyebrow", "close_t_r_eyelid",  "close_t_l_eyelid", "close_b_r_eyelid", "close_b_l_eyelid"};
constexpr std::string_view kFearVocabulary[] = {
    "raise_l_o_eyebrow", "raise_r_o_eyebrow", "raise_l_m_eyebrow", "raise_r_m_eyebrow", "raise_l_i_eyebrow",
    "raise_r_i_eyebrow", "squeeze_l_eyebrow", "squeeze_r_eyebrow", "open_jaw",          "close_t_l_eyelid",
    "close_t_r_eyelid",  "lower_t_midlip",    "raise_b_midlip"};
constexpr std::string_view kDisgustVocabulary[] = {
    "close_t_l_eyelid", "close_t_r_eyelid", "close_b_l_eyelid",    "close_b_r_eyelid",
    "lower_t_midlip",   "open_jaw",         "lower_t_lip_lm",      "raise_b_lip_lm",
    "lower_t_lip_lm_o", "raise_b_lip_lm_o", "raise_l_cornerlip_o", "lower_t_lip_rm",
    "raise_b_lip_rm",   "lower_t_lip_rm_o", "raise_b_lip_rm_o",    "raise_r_cornerlip_o"};
constexpr std::string_view kSurpriseVocabulary[] = {"raise_l_o_eyebrow", "raise_r_o_eyebrow", "raise_l_m_eyebrow",
                                                    "raise_r_m_eyebrow", "raise_l_i_eyebrow", "raise_r_i_eyebrow",
                                                    "open_jaw",          "squeeze_l_eyebrow", "squeeze_r_eyebrow"};

// P_Su^(1), the chapter's Table 4, FAP by FAP as printed ("F6 = F7", "F10 = F11", "F53 = F54" are
// written out). Unlike Table 3 these are FAP values, not Table 2 features: the eyelids are already
// in the FAP sign (negative: the lid opens) and per lid, so no conversion applies; the lower lip
// (F5, F10, F11) drops with the wide-open jaw.
constexpr PublishedRange kSurpriseOpen[] = {
    {3, 1150, 1252},  {5, -792, -700},  {6, -141, -101},  {7, -141, -101},  {10, -530, -470},
    {11, -530, -470}, {19, -350, -324}, {20, -346, -320}, {21, -350, -324}, {22, -346, -320},
    {31, 314, 340},   {32, 295, 321},   {33, 195, 221},   {34, 191, 217},   {35, 72, 98},
    {36, 73, 99},     {53, -141, -101}, {54, -141, -101},
};

constexpr PublishedProfile kPublishedProfiles[] = {
    {"surprise_open", kSurprise, "Karpouzis et al. 2004, Table 4, P_Su^(1)", kSurpriseOpen},
};

}  // namespace

std::span<const PublishedProfile> PublishedProfiles() { return kPublishedProfiles; }

std::span<const std::string_view> VocabularyNames(int archetype) {
  switch (archetype) {
    case kJoy: return kJoyVocabulary;
    case kSadness: return kSadnessVocabulary;
    case kAnger: return kAngerVocabulary;
    case kFear: return kFearVocabulary;
    case kDisgust: return kDisgustVocabulary;
    case kSurprise: return kSurpriseVocabulary;
    default: return {};
  }
}

namespace {

int Precedence(CellKind kind) {
  switch (kind) {
    case CellKind::kAbsent: return 0;
    case CellKind::kUnverified: return 1;
    case CellKind::kMeasured: return 2;
  }
  return 0;
}

}  // namespace

bool IsArchetype(int number) { return number >= 1 && number <= kNumArchetypes; }

const Table3Cell& Table3Row::cell(int archetype) const {
  return paper_columns[static_cast<size_t>(kPaperColumn[static_cast<size_t>(archetype)])];
}

std::span<const Table3Row> Table3Rows() { return kTable3; }

Table3Cell Table3CellFor(int archetype, int fap) {
  Table3Cell best = kStar;
  if (!IsArchetype(archetype)) return best;
  for (const Table3Row& row : kTable3) {
    if (std::find(row.faps.begin(), row.faps.end(), fap) == row.faps.end()) continue;
    const Table3Cell& cell = row.cell(archetype);
    if (Precedence(cell.kind) > Precedence(best.kind)) best = cell;
  }
  return best;
}

std::vector<int> Vocabulary(int archetype) {
  std::vector<int> faps;
  for (std::string_view name : VocabularyNames(archetype))
    if (const auto number = FapNumberByName(name)) faps.push_back(*number);
  std::sort(faps.begin(), faps.end());
  faps.erase(std::unique(faps.begin(), faps.end()), faps.end());
  return faps;
}

double ArchetypeActivation(int archetype) {
  // Indexed by MPEG-4 archetype number; see the header for the source of each value.
  constexpr std::array<double, kNumArchetypes + 1> kActivation = {0, 5.4, 3.8, 4.2, 4.9, 5.0, 6.5};
  return IsArchetype(archetype) ? kActivation[static_cast<size_t>(archetype)] : 0.0;
}

double ArchetypeAngle(int archetype, AngleSet set) {
  constexpr std::array<double, kNumArchetypes + 1> kWhissellAngle = {0, 323.7, 108.5, 212, 70.3, 161.3, 146.7};
  constexpr std::array<double, kNumArchetypes + 1> kGridAngle = {0, 315, 135, 225, 45, 180, 90};
  if (!IsArchetype(archetype)) return 0.0;
  return (set == AngleSet::kGrid ? kGridAngle : kWhissellAngle)[static_cast<size_t>(archetype)];
}

std::string_view AngleSetName(AngleSet set) { return set == AngleSet::kGrid ? "grid" : "whissell"; }

}  // namespace fba::synthesis
