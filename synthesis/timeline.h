// Keyframe timelines: what a user writes to direct an animation (format: synthesis/README.md).
// Each keyframe starts an emotion at a time, with an intensity and an onset / apex / offset
// envelope; an emotion without an apex holds until the next keyframe, into which it cross-fades.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fba/status.h"
#include "synthesis/emotion_resolve.h"

namespace fba::synthesis {

inline constexpr double kMaxTimelineSeconds = 600;  // ten minutes
inline constexpr size_t kMaxKeyframes = 10000;
inline constexpr double kDefaultOnsetSeconds = 0.5;
inline constexpr double kDefaultOffsetSeconds = 0.5;
inline constexpr double kDefaultFinalHoldSeconds = 2.0;  // an open last keyframe, when no `end` is given

struct Keyframe {
  double time = 0;  // seconds from the start
  EmotionRequest emotion;
  double intensity = 1;                 // 0..1, scales the whole expression
  double onset = kDefaultOnsetSeconds;  // rise from neutral (or from the previous keyframe)
  std::optional<double> apex;           // hold time; none = hold until the next keyframe
  std::optional<double> offset;         // fall back to neutral after the apex (default 0.5 s)
  int line = 0;                         // source line (0 when built in code)
};

struct Timeline {
  std::string source_name = "<timeline>";
  std::vector<Keyframe> keys;  // non-decreasing times
  std::optional<double> end;   // seconds; none = when the last envelope ends
};

Result<Timeline> ParseTimeline(std::string_view text, std::string_view source_name);

// The text form of a timeline (ParseTimeline(FormatTimeline(t)) reproduces t).
std::string FormatTimeline(const Timeline& timeline);

// The built-in performance used by `fba demo`, the benchmark and `fba synth --mixed`: joy,
// worry, surprise, the wheel blend "hopeful", an anger burst with a full envelope, then neutral;
// 8 s. synthesis/examples/mixed.timeline holds the same text.
Timeline DefaultMixedTimeline();

// One emotion: onset from neutral, hold, offset back to neutral within duration seconds.
Timeline SingleEmotionTimeline(const EmotionRequest& emotion, double duration_seconds, double intensity = 1);

}  // namespace fba::synthesis
