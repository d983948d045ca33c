// Face + body streams carry frame i of each part in plane i (fba-bap.md §1.3: one temporal
// header, one frame rate). Two tracks made apart rarely agree: this puts a body track on the
// face track's frames.
#pragma once

#include <string>
#include <vector>

#include "fba/bap_track.h"
#include "fba/fap_track.h"

namespace fba::codec {

struct AlignedTracks {
  FapTrack face;
  BapTrack body;
  std::vector<std::string> warnings;  // one line each: what was resampled or held
};

// The body at the face's rate (when the rates differ, each face frame takes the body frame
// nearest its time, with a warning), then both as long as the longer one: the shorter track
// holds its last frame (with a warning). Frames are renumbered 0, 1, 2, ... The names start the
// warnings. Both tracks must have frames and positive rates.
AlignedTracks AlignBodyToFace(const FapTrack& face, const BapTrack& body, const std::string& face_name,
                              const std::string& body_name);

}  // namespace fba::codec
