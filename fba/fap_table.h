// The one table of the 68 MPEG-4 facial animation parameters. Every other part of the
// project (codec, synthesis, rasterizer, CLI) reads FAP facts from here; nothing repeats it.
// Source: ISO/IEC 14496-2 face object as reconstructed in the team's fba-bitstream.md §2-§4.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace fba {

inline constexpr int kNumFaps = 68;            // FAP numbers 1..68
inline constexpr int kFirstLowLevelFap = 3;    // FAPs 1 (viseme) and 2 (expression) are high level
inline constexpr int kNumGroups = 10;          // FAP groups 1..10

// FAP units (fba-bitstream.md §3). Displacement = value * FAPU; AU is 1e-5 rad.
enum class FapUnit : uint8_t { kNone, kIRISD, kES, kENS, kMNS, kMW, kAU };
std::string_view FapUnitName(FapUnit unit);

// Direction a FAP moves its feature point in, in the face's own frame (x to the face's left,
// y up, z forward, as MPEG-4 defines the neutral face). Rotations name their axis.
enum class FapMotion : uint8_t {
  kNone,            // high-level FAPs
  kTranslateX,
  kTranslateY,
  kTranslateZ,
  kRotatePitch,     // about x (jaw, eyeball pitch, head pitch)
  kRotateYaw,       // about y
  kRotateRoll,      // about z
  kScale,           // pupil dilation, tongue roll
};

struct FeaturePointId {
  uint8_t group = 0;  // 2..11
  uint8_t index = 0;  // 1-based within the group
  constexpr bool valid() const { return group != 0; }
  constexpr bool operator==(const FeaturePointId&) const = default;
};

struct FapInfo {
  int number;                 // 1..68
  std::string_view name;      // FBAPs.h names (fba-bitstream.md §2.1)
  int group;                  // 1..10
  FapUnit unit;
  bool bidirectional;         // [memory] Table C-1 U/B column
  std::string_view positive;  // [memory] positive direction, e.g. "down"
  int qp;                     // quantiser step base QP_i (E/D)
  int default_intra_range;    // D's default ±range in quantised units (before /fap_quant), multiple of 60
  int default_p_range;        // same for P planes
  FeaturePointId feature_point;  // [memory] the FDP the FAP moves (Table C-1)
  FapMotion motion;              // [memory] how it moves it
  int sign;                      // +1 if the positive direction is +axis, -1 otherwise
};

// FAP facts by number (1..68). Precondition: 1 <= number <= 68.
const FapInfo& Fap(int number);
std::span<const FapInfo, kNumFaps> AllFaps();
std::optional<int> FapNumberByName(std::string_view name);

struct FapGroupInfo {
  int number;            // 1..10
  std::string_view name;
  int first_fap;         // inclusive FAP number
  int last_fap;          // inclusive FAP number
  constexpr int size() const { return last_fap - first_fap + 1; }
};
const FapGroupInfo& FapGroup(int group);   // 1..10
std::span<const FapGroupInfo, kNumGroups> AllFapGroups();

// Left/right FAP pairs that D mirrors after each plane when only one side is masked (§5.5).
std::span<const std::array<int, 2>> LeftRightFapPairs();

// Viseme and expression numbering (§4).
inline constexpr int kNumVisemes = 15;     // 0..14
inline constexpr int kNumExpressions = 7;  // 0..6
// viseme_blend and expression_intensity1/2 range over 0..kMaxHighLevelWeight (§4.1, §4.2).
inline constexpr int kMaxHighLevelWeight = 63;
std::string_view VisemeName(int viseme);          // "none", "p_b_m", ...
std::string_view ExpressionName(int expression);  // "neutral", "joy", ...
std::optional<int> ExpressionByName(std::string_view name);

}  // namespace fba
