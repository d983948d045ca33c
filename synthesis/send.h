// What the analysis side sends (the seed's Figure 1): "if a predefined expression profile is
// recognized then the corresponding modification parameters are sent to the client side,
// otherwise the estimated FAP values are sent".
//
//   auto recognition = fba::synthesis::RecognizeTrack(estimated, recognizer);
//   auto sent = fba::synthesis::ComposeSentTrack(estimated, recognition, recognizer, {});
//   // sent->track: the FAP track to encode; sent->timeline: the recognised segments as keyframes
//
// Each recognised segment becomes a keyframe of a timeline (its best profile at the segment's
// median activation, ramps centred on the segment's edges), which the synthesis layer turns into
// FAP values drawn inside the profile's ranges (synthesize.h), so the sent face moves smoothly and
// is never frozen. Where a segment's envelope is up, the FAPs its profile holds come from the
// profile; everything else (FAPs the profile does not hold, such as head pose or speech, and all
// frames without a recognised profile) stays as estimated. The envelopes cross-fade the two.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "fba/fap_track.h"
#include "fba/status.h"
#include "synthesis/recognize.h"
#include "synthesis/timeline.h"

namespace fba::synthesis {

enum class SendMode {
  kAuto,       // the seed's rule: the profile where one is recognised, the estimate elsewhere
  kProfile,    // only the recognised profiles: their FAPs, neutral outside the segments
  kEstimated,  // the estimated FAPs unchanged
};
std::optional<SendMode> ParseSendMode(std::string_view name);  // "auto", "profile", "estimated"
std::string_view SendModeName(SendMode mode);

inline constexpr double kDefaultSendRampSeconds = 0.2;

struct SendOptions {
  SendMode mode = SendMode::kAuto;
  double ramp_seconds = kDefaultSendRampSeconds;  // each segment edge's cross-fade, 0..5 s
  uint64_t seed = 1;                              // the variation inside the ranges (fba synth --seed)
};

struct SentTrack {
  FapTrack track;
  Timeline timeline;                   // one keyframe per recognised segment (empty for kEstimated)
  std::vector<double> profile_weight;  // per frame: how much of the face the profiles drive, 0..1
};

// `recognition` must be RecognizeTrack(estimated, recognizer). Errors: frame counts that differ, a
// ramp outside 0..5 s, a frame rate synthesis does not accept (above 120 fps).
Result<SentTrack> ComposeSentTrack(const FapTrack& estimated, const TrackRecognition& recognition,
                                   const Recognizer& recognizer, const SendOptions& options = {});

// The timeline alone: the keyframe of each recognised segment.
Timeline SegmentsToTimeline(const TrackRecognition& recognition, size_t frame_count, const Recognizer& recognizer,
                            double ramp_seconds);

}  // namespace fba::synthesis
