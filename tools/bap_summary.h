// A printable summary of a BapTrack: what `fba info` shows for a .bap file. The body counterpart
// of track_summary.h, with the active BAPs listed by bitstream group.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "fba/bap_track.h"
#include "tools/track_summary.h"

namespace fba::cli {

struct BapStats {
  int bap = 0;          // 1..296
  int64_t frames = 0;   // frames whose mask carries it
  int32_t min = 0;      // as written (rotations in the track's angle unit)
  int32_t max = 0;
};

struct BapTrackSummary {
  size_t frames = 0;
  double fps = 0;
  double duration_s = 0;           // frames / fps
  double numbered_duration_s = 0;  // (last - first frame number + 1) / fps: how a player timing by number sees it
  FrameSequenceStats sequence;     // numbering and masks
  std::vector<BapStats> active;    // BAPs masked in at least one frame, in coding order (by group)
  int active_groups = 0;
};

BapTrackSummary SummarizeBapTrack(const BapTrack& track);

// `units` is printed as its own row (how the file's rotations were read).
void PrintBapTrackSummary(std::ostream& out, const BapTrack& track, const BapTrackSummary& summary,
                          const TrackOrigin& origin, const std::string& units);

}  // namespace fba::cli
