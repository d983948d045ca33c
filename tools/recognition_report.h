// What `fba recognize` prints and writes: the per-frame CSV report and the readable summary.
// Shared with `fba bench --recognition`, which labels the real tracks the same way.
#pragma once

#include <string>

#include "fba/fap_track.h"
#include "synthesis/recognize.h"

namespace fba::cli {

// frame,time,label,segment_label,top,belief_joy,belief_sadness,belief_anger,belief_fear,
// belief_disgust,belief_surprise,profile,activation,word,word_activation,faps_measured,profile_faps
// One row per frame; label is the frame's own ("none" below the threshold), segment_label the
// label of the segment it belongs to after hysteresis, top the archetype with the highest belief.
std::string RecognitionCsv(const FapTrack& track, const synthesis::TrackRecognition& recognition,
                           const synthesis::Recognizer& recognizer);

// The threshold and method line, frames per label, the majority over non-neutral frames and the
// segments, as aligned text.
std::string RecognitionSummary(const std::string& source, const FapTrack& track,
                               const synthesis::TrackRecognition& recognition,
                               const synthesis::Recognizer& recognizer);

}  // namespace fba::cli
