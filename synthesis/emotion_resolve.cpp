#include "synthesis/emotion_resolve.h"

#include <cmath>
#include <cstdio>

#include "fba/fap_table.h"
#include "synthesis/text_lines.h"

namespace fba::synthesis {
namespace {

std::string FormatNumber(double value, int decimals = 2) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

double Wrap360(double degrees) {
  double wrapped = std::fmod(degrees, 360.0);
  if (wrapped < 0) wrapped += 360.0;
  return wrapped;
}

Status CheckActivation(double activation, const std::string& label) {
  if (!(activation > 0) || activation > kMaxActivation)
    return InvalidArgument("activation " + FormatNumber(activation) + " for '" + label +
                           "' is outside (0, 10] (Whissell's scale runs about 1..7)");
  return Status::Ok();
}

// The paper's same-category rule: the category's primary profile scaled by a / a_X.
ResolvedEmotion SameCategory(const std::string& label, int archetype, double activation,
                             const EmotionContext& context, const std::string& why) {
  const Profile& base = context.profiles.Primary(archetype);
  const double factor = activation / base.activation;
  ResolvedEmotion resolved;
  resolved.label = label;
  resolved.activation = activation;
  resolved.profile = ScaleProfile(base, factor);
  resolved.profile.name = label;
  resolved.shares[0] = {archetype, factor};
  resolved.rule = why + ": profile '" + base.name + "' x " + FormatNumber(activation) + "/" +
                  FormatNumber(base.activation) + " = " + FormatNumber(factor, 3);
  return resolved;
}

ResolvedEmotion PlaceByAngle(const std::string& label, double angle, double activation,
                             const EmotionContext& context) {
  const WheelPlacement place = PlaceOnWheel(angle, context.angles);
  const double theta = place.angle;
  const int nearest = place.nearest, below = place.below, above = place.above;
  const double below_distance = place.below_distance, above_distance = place.above_distance;
  const std::string where =
      "at " + FormatNumber(theta, 1) + " deg (" + std::string(AngleSetName(context.angles)) + " angles)";
  if (place.in_band())
    return SameCategory(label, nearest, activation, context,
                        where + " within 11.25 deg of " + std::string(ExpressionName(nearest)));

  // Outside both half-bands, so the span exceeds 22.5 degrees and 0 < w_secondary < 1.
  const double span = below_distance + above_distance;
  const double w_secondary = (below_distance - kCategoryHalfBand) / (span - 2 * kCategoryHalfBand);
  const double w_primary = 1.0 - w_secondary;
  const Profile& primary = context.profiles.Primary(below);
  const Profile& secondary = context.profiles.Primary(above);
  const double f_primary = activation / primary.activation;
  const double f_secondary = activation / secondary.activation;
  ResolvedEmotion resolved;
  resolved.label = label;
  resolved.activation = activation;
  resolved.profile = BlendProfiles(ScaleProfile(primary, f_primary), w_primary,
                                   ScaleProfile(secondary, f_secondary), w_secondary);
  resolved.profile.name = label;
  resolved.profile.activation = activation;
  resolved.profile.source = "wheel blend";
  resolved.shares[0] = {below, w_primary * f_primary};
  resolved.shares[1] = {above, w_secondary * f_secondary};
  if (resolved.shares[1].amount > resolved.shares[0].amount) std::swap(resolved.shares[0], resolved.shares[1]);
  resolved.rule = where + " between " + std::string(ExpressionName(below)) + " and " +
                  std::string(ExpressionName(above)) + ": " + FormatNumber(w_primary, 3) + " x '" + primary.name +
                  "' x " + FormatNumber(f_primary, 3) + " + " + FormatNumber(w_secondary, 3) + " x '" +
                  secondary.name + "' x " + FormatNumber(f_secondary, 3);
  return resolved;
}

}  // namespace

WheelPlacement PlaceOnWheel(double angle, AngleSet angles) {
  WheelPlacement place;
  place.angle = Wrap360(angle);
  place.nearest_distance = place.below_distance = place.above_distance = 1e9;
  for (int archetype = 1; archetype <= kNumArchetypes; ++archetype) {
    const double at = ArchetypeAngle(archetype, angles);
    const double ccw_from = Wrap360(place.angle - at);  // how far the angle lies past the archetype
    const double ccw_to = Wrap360(at - place.angle);    // how far the archetype lies past the angle
    const double distance = std::min(ccw_from, ccw_to);
    if (distance < place.nearest_distance) place.nearest = archetype, place.nearest_distance = distance;
    if (ccw_from < place.below_distance) place.below = archetype, place.below_distance = ccw_from;
    if (ccw_to < place.above_distance) place.above = archetype, place.above_distance = ccw_to;
  }
  return place;
}

WordCategories CategoriesOf(const EmotionWord& word, AngleSet angles) {
  if (word.category) return {word.category, 0};
  if (!word.angle) return {};
  const WheelPlacement place = PlaceOnWheel(*word.angle, angles);
  if (place.in_band()) return {place.nearest, 0};
  return {place.below, place.above};
}

std::vector<std::string> KnownEmotionNames(const EmotionContext& context) {
  std::vector<std::string> names = {"neutral"};
  for (const Profile& profile : context.profiles.all()) names.push_back(profile.name);
  for (const EmotionWord& word : context.words.all()) names.push_back(word.word);
  return names;
}

Result<ResolvedEmotion> ResolveEmotion(const EmotionRequest& request, const EmotionContext& context) {
  if (request.activation) FBA_RETURN_IF_ERROR(CheckActivation(*request.activation, request.name));
  if (request.name.empty()) {
    if (!request.angle) return InvalidArgument("an emotion needs a name or an angle");
    if (!std::isfinite(*request.angle)) return InvalidArgument("angle is not a finite number");
    const std::string label = "angle " + FormatNumber(Wrap360(*request.angle), 1);
    if (!request.activation)
      return InvalidArgument("'" + label + "' needs an activation (Whissell scale, about 1..7)");
    return PlaceByAngle(label, *request.angle, *request.activation, context);
  }
  if (request.angle)
    return InvalidArgument("give either an emotion name or an angle, not both ('" + request.name + "')");

  const std::string name = Lowercase(request.name);
  if (name == "neutral") {
    ResolvedEmotion neutral;
    neutral.label = "neutral";
    neutral.rule = "neutral: no FAP moves";
    neutral.profile.name = "neutral";
    return neutral;
  }
  // Archetype names and profile names first: "joy" is the archetype, not Whissell's "joy" row.
  if (const auto expression = ExpressionByName(name); expression && IsArchetype(*expression)) {
    const Profile& profile = context.profiles.Primary(*expression);
    const double activation = request.activation.value_or(profile.activation);
    return SameCategory(name, *expression, activation, context, "archetype " + name);
  }
  if (const Profile* profile = context.profiles.Find(name)) {
    const double activation = request.activation.value_or(profile->activation);
    const double factor = activation / profile->activation;
    ResolvedEmotion resolved;
    resolved.label = name;
    resolved.activation = activation;
    resolved.profile = ScaleProfile(*profile, factor);
    resolved.shares[0] = {profile->archetype, factor};
    resolved.rule = "profile '" + name + "' (" + std::string(ExpressionName(profile->archetype)) + ", " +
                    profile->source + ") x " + FormatNumber(factor, 3);
    return resolved;
  }
  const EmotionWord* word = context.words.Find(name);
  if (!word) {
    const std::vector<std::string> close = CloseMatches(name, KnownEmotionNames(context));
    std::string message = "unknown emotion '" + request.name + "'";
    if (!close.empty()) {
      message += " (did you mean ";
      for (size_t i = 0; i < close.size(); ++i) message += (i ? ", " : "") + close[i];
      message += "?)";
    } else {
      message += " (see `fba profiles --list` for the known words)";
    }
    return InvalidArgument(message);
  }
  const std::optional<double> activation = request.activation ? request.activation : word->activation;
  if (!activation)
    return InvalidArgument("emotion '" + name + "' has no published activation (" + word->source +
                           "): give one, e.g. '" + name + " activation=4.5' in a timeline or --activation 4.5");
  FBA_RETURN_IF_ERROR(CheckActivation(*activation, name));
  if (word->category)
    return SameCategory(name, word->category, *activation, context,
                        "word '" + name + "' in category " + std::string(ExpressionName(word->category)));
  if (!word->angle) return InvalidArgument("emotion '" + name + "' has neither a category nor an angle");
  ResolvedEmotion resolved = PlaceByAngle(name, *word->angle, *activation, context);
  resolved.rule = "word '" + name + "' " + resolved.rule;
  return resolved;
}

}  // namespace fba::synthesis
