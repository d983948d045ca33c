// From an emotion name (or a wheel angle) and an activation to the profile to animate
// (paper §4, synthesis.md §3):
//  * an archetype name gives that archetype's primary profile;
//  * a word with a category (worry, terror -> fear; disdain, repulsion -> disgust; ...) gets the
//    category's profile scaled by a_word / a_archetype (paper §4.1), whatever its angle;
//  * any other word, or a bare angle, is placed on the emotion wheel: within +-11.25 degrees of
//    an archetype it is in that category (same rule); otherwise it blends its two neighbouring
//    archetypes by angular distance (the authors' journal version, EURASIP JASP 2002).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fba/status.h"
#include "synthesis/archetype_data.h"
#include "synthesis/emotion_words.h"
#include "synthesis/profile.h"

namespace fba::synthesis {

inline constexpr double kCategoryHalfBand = 11.25;  // degrees either side of an archetype
inline constexpr double kMaxActivation = 10;        // Whissell's scale is about 1..7

struct EmotionRequest {
  std::string name;                  // archetype, profile, word or "neutral"; empty for a bare angle
  std::optional<double> angle;       // degrees; only without a name
  std::optional<double> activation;  // replaces the word's (or profile's) own activation
};

// How much of an archetype a resolved emotion holds: weight x activation ratio. Drives FAP 2.
struct ArchetypeShare {
  int archetype = 0;  // 0 = none
  double amount = 0;
};

struct ResolvedEmotion {
  std::string label;      // what the user asked for, e.g. "worry" or "angle 100"
  std::string rule;       // how it was resolved, one line, for `fba profiles`
  double activation = 0;  // the activation the profile stands for
  Profile profile;        // the ranges to animate (empty for neutral)
  std::array<ArchetypeShare, 2> shares{};
};

struct EmotionContext {
  const ProfileSet& profiles;
  const WordTable& words;
  AngleSet angles = AngleSet::kWhissell;
};

// Where an angle sits among the archetypes on the wheel: the nearest archetype, and the archetypes
// just below and just above it (counter-clockwise distances in degrees).
struct WheelPlacement {
  double angle = 0;  // wrapped to [0, 360)
  int nearest = 0, below = 0, above = 0;
  double nearest_distance = 0, below_distance = 0, above_distance = 0;
  bool in_band() const { return nearest_distance <= kCategoryHalfBand; }
};
WheelPlacement PlaceOnWheel(double angle, AngleSet angles);

// The archetype categories a word stands for, by the rule ResolveEmotion applies: its own category,
// else the archetype whose half-band holds its angle, else the two neighbours it blends (the one
// below its angle first). {0, 0} for a word with neither category nor angle.
struct WordCategories {
  int primary = 0;
  int secondary = 0;  // 0 unless the word is a wheel blend
};
WordCategories CategoriesOf(const EmotionWord& word, AngleSet angles);

Result<ResolvedEmotion> ResolveEmotion(const EmotionRequest& request, const EmotionContext& context);

// Every name ResolveEmotion accepts (archetypes, profiles, words), for suggestions and listings.
std::vector<std::string> KnownEmotionNames(const EmotionContext& context);

}  // namespace fba::synthesis
