#include "synthesis/timeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "synthesis/text_lines.h"

namespace fba::synthesis {
namespace {

// Shortest decimal that reads back as the same double (FormatTimeline must round-trip).
std::string Shortest(double value) {
  char buffer[64];
  for (int decimals = 0; decimals <= 6; ++decimals) {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    if (ParseDouble(buffer) == value) return buffer;
  }
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

bool IsEmotionName(std::string_view field) {
  if (field.empty() || field.size() > 64) return false;
  for (char c : field)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
          c == '.'))
      return false;
  return true;
}

}  // namespace

Result<Timeline> ParseTimeline(std::string_view text, std::string_view source_name) {
  FBA_ASSIGN_OR_RETURN(std::vector<TextLine> lines, SplitTextLines(text, source_name));
  Timeline timeline;
  timeline.source_name = std::string(source_name);
  for (const TextLine& line : lines) {
    const auto& f = line.fields;
    auto error = [&](const std::string& message) { return LineError(source_name, line.number, message); };
    auto seconds = [&](std::string_view field, const char* what) -> Result<double> {
      const auto value = ParseDouble(field);
      if (!value || *value < 0 || *value > kMaxTimelineSeconds)
        return error(std::string(what) + " '" + std::string(field) + "' is not a number of seconds in [0, " +
                     Shortest(kMaxTimelineSeconds) + "]");
      return *value;
    };
    if (Lowercase(f[0]) == "end") {
      if (f.size() != 2) return error("expected 'end SECONDS'");
      if (timeline.end) return error("'end' given twice");
      FBA_ASSIGN_OR_RETURN(const double end, seconds(f[1], "end"));
      if (end <= 0) return error("'end' must be after 0");
      timeline.end = end;
      continue;
    }
    if (!ParseDouble(f[0]))
      return error("expected 'TIME EMOTION [key=value ...]' or 'end SECONDS', found '" + std::string(f[0]) + "'");
    if (timeline.keys.size() == kMaxKeyframes)
      return error("more than " + std::to_string(kMaxKeyframes) + " keyframes");
    Keyframe key;
    key.line = line.number;
    FBA_ASSIGN_OR_RETURN(key.time, seconds(f[0], "time"));
    if (!timeline.keys.empty() && key.time < timeline.keys.back().time)
      return error("time " + Shortest(key.time) + " is before the previous keyframe's " +
                   Shortest(timeline.keys.back().time) + " (keyframes must be in time order)");
    if (f.size() < 2) return error("keyframe without an emotion (a word, an archetype or angle=DEG)");
    size_t next = 1;
    if (!SplitKeyValue(f[1]).has_value) {
      if (!IsEmotionName(f[1])) return error("'" + std::string(f[1]) + "' is not an emotion name");
      key.emotion.name = Lowercase(f[1]);
      next = 2;
    }
    for (size_t i = next; i < f.size(); ++i) {
      const KeyValue kv = SplitKeyValue(f[i]);
      if (!kv.has_value)
        return error("unexpected '" + std::string(f[i]) + "' (options are key=value: activation, intensity, " +
                     "angle, onset, apex, offset)");
      const std::string key_name = Lowercase(kv.key);
      const auto value = ParseDouble(kv.value);
      if (!value) return error(key_name + " '" + std::string(kv.value) + "' is not a number");
      if (key_name == "activation") {
        if (key.emotion.activation) return error("activation given twice");
        if (*value <= 0 || *value > kMaxActivation) return error("activation must be in (0, 10]");
        key.emotion.activation = *value;
      } else if (key_name == "intensity") {
        if (*value < 0 || *value > 1) return error("intensity must be in [0, 1]");
        key.intensity = *value;
      } else if (key_name == "angle") {
        if (key.emotion.angle) return error("angle given twice");
        if (!key.emotion.name.empty()) return error("give either an emotion name or angle=, not both");
        if (*value < -360 || *value > 720) return error("angle must be in degrees, -360..720");
        key.emotion.angle = *value;
      } else if (key_name == "onset") {
        FBA_ASSIGN_OR_RETURN(key.onset, seconds(kv.value, "onset"));
      } else if (key_name == "apex") {
        FBA_ASSIGN_OR_RETURN(key.apex, seconds(kv.value, "apex"));
      } else if (key_name == "offset") {
        FBA_ASSIGN_OR_RETURN(key.offset, seconds(kv.value, "offset"));
      } else {
        return error("unknown option '" + key_name + "' (activation, intensity, angle, onset, apex, offset)");
      }
    }
    if (key.emotion.name.empty() && !key.emotion.angle)
      return error("keyframe without an emotion (a word, an archetype or angle=DEG)");
    if (key.emotion.angle && !key.emotion.activation) return error("angle= needs activation= too");
    if (key.offset && !key.apex)
      return error("offset= needs apex= (without an apex the emotion holds until the next keyframe)");
    timeline.keys.push_back(std::move(key));
  }
  if (timeline.keys.empty()) return ParseError(std::string(source_name) + ": no keyframes");
  if (timeline.end && *timeline.end <= timeline.keys.back().time)
    return ParseError(std::string(source_name) + ": 'end' " + Shortest(*timeline.end) +
                      " is not after the last keyframe (" + Shortest(timeline.keys.back().time) + ")");
  return timeline;
}

std::string FormatTimeline(const Timeline& timeline) {
  std::string out = "# fba synthesis timeline: TIME EMOTION [activation= intensity= onset= apex= offset=]\n";
  for (const Keyframe& key : timeline.keys) {
    out += Shortest(key.time) + " ";
    out += key.emotion.name.empty() ? "angle=" + Shortest(key.emotion.angle.value_or(0)) : key.emotion.name;
    if (key.emotion.activation) out += " activation=" + Shortest(*key.emotion.activation);
    if (key.intensity != 1) out += " intensity=" + Shortest(key.intensity);
    if (key.onset != kDefaultOnsetSeconds) out += " onset=" + Shortest(key.onset);
    if (key.apex) out += " apex=" + Shortest(*key.apex);
    if (key.offset) out += " offset=" + Shortest(*key.offset);
    out += "\n";
  }
  if (timeline.end) out += "end " + Shortest(*timeline.end) + "\n";
  return out;
}

Timeline DefaultMixedTimeline() {
  Timeline timeline;
  timeline.source_name = "<built-in mixed timeline>";
  auto add = [&](double time, std::string name, double onset) -> Keyframe& {
    Keyframe key;
    key.time = time;
    key.emotion.name = std::move(name);
    key.onset = onset;
    timeline.keys.push_back(std::move(key));
    return timeline.keys.back();
  };
  add(0.2, "joy", 0.6);
  add(1.6, "worry", 0.6);
  add(3.0, "surprise", 0.4).intensity = 0.9;
  add(4.2, "hopeful", 0.6);
  Keyframe& anger = add(5.6, "anger", 0.5);
  anger.apex = 0.8;
  anger.offset = 0.7;
  timeline.end = 8.0;
  return timeline;
}

Timeline SingleEmotionTimeline(const EmotionRequest& emotion, double duration_seconds, double intensity) {
  Timeline timeline;
  timeline.source_name = "<single emotion>";
  Keyframe key;
  key.emotion = emotion;
  key.intensity = intensity;
  const double ramp = std::min(kDefaultOnsetSeconds, duration_seconds / 4);
  key.onset = ramp;
  key.apex = std::max(0.0, duration_seconds - 2 * ramp);
  key.offset = ramp;
  timeline.keys.push_back(std::move(key));
  timeline.end = duration_seconds;
  return timeline;
}

}  // namespace fba::synthesis
