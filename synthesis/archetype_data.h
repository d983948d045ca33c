// The paper's data about the six archetypal expressions, transcribed as data:
// Table 1 (FAP vocabularies) and Table 3 (mean and standard deviation of each FAP), from
// A. Raouzaiou, N. Tsapatsoulis, S. Kollias, "Parameterized facial expression synthesis for
// videoconferencing applications". Archetypes are numbered as MPEG-4's expression FAP numbers
// them (fba::ExpressionName): 1 joy, 2 sadness, 3 anger, 4 fear, 5 disgust, 6 surprise.
#pragma once

#include <array>
#include <span>
#include <string_view>
#include <vector>

namespace fba::synthesis {

inline constexpr int kNumArchetypes = 6;
inline constexpr int kJoy = 1, kSadness = 2, kAnger = 3, kFear = 4, kDisgust = 5, kSurprise = 6;

bool IsArchetype(int number);  // 1..6

// One cell of Table 3, exactly as the paper prints it (feature units and signs, before the
// conversion to FAP signs of fap_statistics.h).
enum class CellKind {
  kAbsent,      // '*': the FAP is not in the archetype's vocabulary
  kUnverified,  // '-': in the vocabulary, but the analysis gave no numbers
  kMeasured,    // mean and standard deviation
};
struct Table3Cell {
  CellKind kind = CellKind::kAbsent;
  double mean = 0;
  double stddev = 0;
};

// One row of Table 3. A row can cover several FAPs (the paper's combined rows).
struct Table3Row {
  std::array<int, 4> faps{};  // FAP numbers, 0-padded
  // Cells in the paper's column order: anger, sadness, joy, disgust, fear, surprise.
  std::array<Table3Cell, kNumArchetypes> paper_columns{};
  const Table3Cell& cell(int archetype) const;  // by MPEG-4 archetype number
};
std::span<const Table3Row> Table3Rows();

// The Table 3 cell that applies to one FAP of one archetype. Where rows overlap (F53 and F54
// have their own rows besides the combined stretch_cornerlip row), a measured cell wins over
// '-', and '-' over '*' (synthesis.md §1: the combined row holds for all four FAPs).
Table3Cell Table3CellFor(int archetype, int fap);

// Table 1: the FAP names as listed (typos corrected, see the .cpp), and the FAP numbers that
// may take part in the archetype, ascending.
std::span<const std::string_view> VocabularyNames(int archetype);
std::vector<int> Vocabulary(int archetype);

// Whissell's activation of each archetype (scale about 1..7), as synthesis.md §2 gives them:
// anger 4.2, sadness 3.8, joy 5.4, disgust 5.0, fear 4.9, surprise 6.5. Whissell's emotion-wheel
// table lists "joy/happy" at 5.3 and "joyful" at 5.4; the archetype uses 5.4 (the value the
// independent implementation of the method verified), and the word "happy" keeps 5.3.
double ArchetypeActivation(int archetype);

// Profiles published besides Table 3, as printed (FAP units, MPEG-4 FAP signs, [low, high]).
// Today one: the second surprise profile P_Su^(1) of Karpouzis, Raouzaiou, Drosopoulos, Ioannou,
// Balomenos, Tsapatsoulis, Kollias, "Facial Expression and Gesture Analysis for Emotionally-Rich
// Man-Machine Interaction" (2004), Table 4 (their P_Su^(0) is Table 3's surprise, which is
// DefaultProfile(kSurprise) already). The profile set adds them after the six defaults.
struct PublishedRange {
  int fap = 0;
  double low = 0, high = 0;
};
struct PublishedProfile {
  std::string_view name;
  int archetype = 0;
  std::string_view source;
  std::span<const PublishedRange> ranges;  // ascending FAP number
};
std::span<const PublishedProfile> PublishedProfiles();

// Where the archetypes sit on the emotion wheel, in degrees. Two published sets:
//  * kWhissell: Whissell's own angles of the archetype words (Whissell 1989 as tabulated for
//    the emotion wheel of Cowie et al. 2001): fear 70.3, sadness 108.5, surprise 146.7,
//    disgust 161.3, anger 212, joy 323.7. Same frame as the word angles. The default.
//  * kGrid: the 45-degree grid of the authors' journal version (EURASIP JASP 2002): fear 45,
//    surprise 90, sadness 135, disgust 180, anger 225, joy 315.
enum class AngleSet { kWhissell, kGrid };
double ArchetypeAngle(int archetype, AngleSet set);
std::string_view AngleSetName(AngleSet set);  // "whissell", "grid"

}  // namespace fba::synthesis
