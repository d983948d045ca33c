// Timelines to FAP tracks. The public entry point of the synthesis layer:
//
//   fba::synthesis::SynthOptions options;            // 25 fps, seed 1, low-level FAPs
//   auto timeline = fba::synthesis::ParseTimeline(text, "my.timeline");
//   auto track = fba::synthesis::SynthesizeTimeline(*timeline, options);
//
// Each keyframe's emotion is resolved to a profile (emotion_resolve.h). Every FAP of the profile
// takes values inside its range, drawn by a seeded generator and varying slowly in time (the
// paper's fuzziness that avoids "robot-like" animation); envelopes shape each keyframe with
// smoothstep ramps, so nothing jumps unless a ramp of 0 s is asked for. Same input and seed give
// the same track, bit for bit, on every platform.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fba/fap_track.h"
#include "fba/status.h"
#include "synthesis/emotion_resolve.h"
#include "synthesis/timeline.h"

namespace fba::synthesis {

enum class FapOutput {
  kLowLevel,    // FAPs 3..68 of the profiles (the default)
  kExpression,  // only the high-level expression FAP 2 (select/intensity), plus blinks if asked
  kBoth,        // FAP 2 and the low-level FAPs
};

inline constexpr double kMaxFps = 120;
inline constexpr double kDefaultVariationPeriod = 1.0;  // seconds between a FAP's random targets
// A FAP's position in its range is 75 % a movement shared by the whole face and 25 % its own,
// so the face drifts coherently with slight asymmetries.
inline constexpr double kSharedVariation = 0.75;

// Natural blinks (Greta's rule, synthesis.md §4): the top lids F19/F20 close to this value over
// 8 frames at 25 fps, every 71 + rand[0, 50) frames at 25 fps, expressed here in seconds.
inline constexpr int kBlinkClosedValue = 1024;  // IRISD
inline constexpr double kBlinkSeconds = 8.0 / 25.0;
inline constexpr double kBlinkMinIntervalSeconds = 71.0 / 25.0;
inline constexpr double kBlinkRandomIntervalSeconds = 50.0 / 25.0;

struct SynthOptions {
  double fps = 25;
  uint64_t seed = 1;
  bool blinks = false;
  FapOutput output = FapOutput::kLowLevel;
  AngleSet angles = AngleSet::kWhissell;
  const ProfileSet* profiles = nullptr;  // nullptr: the built-in defaults
  const WordTable* words = nullptr;      // nullptr: the built-in word table
  double variation_period = kDefaultVariationPeriod;
  std::string track_name = "fba_synth";
};

// The emotions of a timeline, resolved in keyframe order. Errors name "source:line:".
Result<std::vector<ResolvedEmotion>> ResolveTimeline(const Timeline& timeline, const SynthOptions& options);

Result<FapTrack> SynthesizeTimeline(const Timeline& timeline, const SynthOptions& options);

// The envelope weight of every keyframe at time t, before normalisation (for tests and plots).
std::vector<double> KeyframeEnvelopes(const Timeline& timeline, double t);

// The length of the track a timeline produces, in seconds.
double TimelineDuration(const Timeline& timeline);

}  // namespace fba::synthesis
