#include "synthesis/send.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "synthesis/synthesize.h"

namespace fba::synthesis {
namespace {

constexpr double kMaxRampSeconds = 5;

int32_t RoundToInt(double v) { return static_cast<int32_t>(std::floor(v + 0.5)); }

// The request that resolves to a candidate: the archetype's name for its primary profile, the
// profile's own name for another, the wheel angle for a blend. (A Table 3 default that a user's
// `default` profile displaced from primary shares its archetype's name, so it resolves to the
// primary; such a segment is sent with the primary profile.)
EmotionRequest RequestFor(const Recognizer& recognizer, int index, double activation) {
  const Candidate& candidate = recognizer.candidates()[static_cast<size_t>(index)];
  EmotionRequest request;
  request.activation = activation;
  if (candidate.profile < 0) {
    request.angle = candidate.angle;
    return request;
  }
  const ProfileSet& profiles = recognizer.profiles();
  const Profile& profile = profiles.all()[static_cast<size_t>(candidate.profile)];
  request.name = &profiles.Primary(profile.archetype) == &profile ? std::string(ExpressionName(profile.archetype))
                                                                   : profile.name;
  return request;
}

}  // namespace

std::optional<SendMode> ParseSendMode(std::string_view name) {
  if (name == "auto") return SendMode::kAuto;
  if (name == "profile") return SendMode::kProfile;
  if (name == "estimated") return SendMode::kEstimated;
  return std::nullopt;
}

std::string_view SendModeName(SendMode mode) {
  switch (mode) {
    case SendMode::kAuto: return "auto";
    case SendMode::kProfile: return "profile";
    case SendMode::kEstimated: return "estimated";
  }
  return "auto";
}

Timeline SegmentsToTimeline(const TrackRecognition& recognition, size_t frame_count, const Recognizer& recognizer,
                            double ramp_seconds) {
  Timeline timeline;
  timeline.source_name = "<recognised segments>";
  const double fps = recognition.fps;
  if (frame_count == 0 || !(fps > 0)) return timeline;
  for (const RecognisedSegment& segment : recognition.segments) {
    if (segment.label == kNone || segment.candidate < 0) continue;
    const double start = static_cast<double>(segment.first) / fps;
    const double end = static_cast<double>(segment.last + 1) / fps;
    const double ramp = std::min(ramp_seconds, end - start);
    Keyframe key;
    key.emotion = RequestFor(recognizer, segment.candidate,
                             std::clamp(segment.activation, kMinRecognisedActivation, kMaxRecognisedActivation));
    // Ramps centred on the segment's edges; a segment at the track's start or end is up there at once.
    if (segment.first == 0) {
      key.time = 0;
      key.onset = 0;
    } else {
      key.time = std::max(0.0, start - 0.5 * ramp);
      key.onset = start + 0.5 * ramp - key.time;
    }
    const bool at_end = segment.last + 1 >= frame_count;
    const double hold_end = at_end ? end : end - 0.5 * ramp;
    key.apex = std::max(0.0, hold_end - key.time - key.onset);
    key.offset = at_end ? 0.0 : ramp;
    timeline.keys.push_back(std::move(key));
  }
  timeline.end = static_cast<double>(frame_count) / fps;
  return timeline;
}

Result<SentTrack> ComposeSentTrack(const FapTrack& estimated, const TrackRecognition& recognition,
                                   const Recognizer& recognizer, const SendOptions& options) {
  if (recognition.frames.size() != estimated.frames.size())
    return InvalidArgument("the recognition has " + std::to_string(recognition.frames.size()) +
                           " frames, the estimated track " + std::to_string(estimated.frames.size()));
  if (!(options.ramp_seconds >= 0 && options.ramp_seconds <= kMaxRampSeconds))
    return InvalidArgument("the cross-fade ramp must be 0..5 seconds");
  SentTrack sent;
  sent.track = estimated;
  sent.profile_weight.assign(estimated.frames.size(), 0.0);
  if (options.mode == SendMode::kEstimated || estimated.frames.empty()) return sent;

  sent.timeline = SegmentsToTimeline(recognition, estimated.frames.size(), recognizer, options.ramp_seconds);
  const bool profile_only = options.mode == SendMode::kProfile;
  std::vector<ResolvedEmotion> emotions;
  FapTrack synthesized;
  if (!sent.timeline.keys.empty()) {
    SynthOptions synth;
    synth.fps = estimated.fps;
    synth.seed = options.seed;
    synth.angles = recognizer.options().angles;
    synth.profiles = &recognizer.profiles();
    synth.words = &recognizer.words();
    synth.track_name = estimated.name;
    FBA_ASSIGN_OR_RETURN(emotions, ResolveTimeline(sent.timeline, synth));
    FBA_ASSIGN_OR_RETURN(synthesized, SynthesizeTimeline(sent.timeline, synth));
    if (synthesized.frames.size() != estimated.frames.size())
      return OutOfRange("the sent profiles span " + std::to_string(synthesized.frames.size()) + " frames, not " +
                        std::to_string(estimated.frames.size()));
  }
  FapMask profile_faps;
  for (const ResolvedEmotion& emotion : emotions)
    for (const FapRange& range : emotion.profile.ranges) profile_faps.set(static_cast<size_t>(range.fap - 1));

  for (size_t i = 0; i < estimated.frames.size(); ++i) {
    const FapFrame& in = estimated.frames[i];
    FapFrame& out = sent.track.frames[i];
    out.mask = profile_only ? profile_faps : (in.mask | profile_faps);
    if (profile_only) out.mask.reset(0), out.mask.reset(1);
    // How much each FAP follows the profiles now: the envelopes as synthesis weighs them.
    std::array<double, kNumFaps> weight{};
    if (!emotions.empty()) {
      const std::vector<double> envelopes = KeyframeEnvelopes(sent.timeline, estimated.time_of(i));
      double total = 0;
      for (double e : envelopes) total += e;
      const double normaliser = std::max(1.0, total);
      sent.profile_weight[i] = std::min(1.0, total);
      for (size_t k = 0; k < envelopes.size(); ++k)
        for (const FapRange& range : emotions[k].profile.ranges)
          weight[static_cast<size_t>(range.fap - 1)] += envelopes[k] / normaliser;
    }
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!out.has(fap)) continue;
      const auto j = static_cast<size_t>(fap - 1);
      const double profile_value = synthesized.frames.empty() ? 0.0 : synthesized.frames[i].values[j];
      const double estimate = (!profile_only && in.has(fap)) ? in.values[j] : 0.0;
      out.values[j] = RoundToInt(profile_value + (1.0 - std::min(1.0, weight[j])) * estimate);
    }
  }
  return sent;
}

}  // namespace fba::synthesis
