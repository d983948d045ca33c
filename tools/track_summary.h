// A printable summary of a FapTrack: what `fba info` shows for a .fap file and what other
// commands (demo, synth) print about the track they made.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "fba/fap_track.h"

namespace fba::cli {

struct FapStats {
  int fap = 0;           // 1..68
  int64_t frames = 0;    // frames whose mask carries it
  int32_t min = 0;       // low-level value range; for FAP 1 / 2 the range of select1
  int32_t max = 0;
};

struct TrackSummary {
  size_t frames = 0;
  double fps = 0;
  double duration_s = 0;                     // from the frame numbers when they have gaps (SummarizeTrack)
  int64_t missing_frames = 0;                // frame numbers the gaps leave out
  int64_t first_frame_number = 0;
  int64_t last_frame_number = 0;
  std::optional<int64_t> frame_number_step;  // set when every step between frame numbers is equal
  size_t distinct_masks = 0;
  size_t mask_changes = 0;                   // frames whose mask differs from the previous frame's
  std::vector<FapStats> active;              // FAPs masked in at least one frame, by number
};

TrackSummary SummarizeTrack(const FapTrack& track);

// Where a track came from, for the lines above the statistics.
struct TrackOrigin {
  std::string source;             // file name or description
  std::string format;             // e.g. "FAP text, version 2.1"
  int64_t declared_frames = -1;   // header's frame count, or -1 when there is none
};

void PrintTrackSummary(std::ostream& out, const FapTrack& track, const TrackSummary& summary,
                       const TrackOrigin& origin);

// One "fba: warning: ..." line per warning, for stderr.
void PrintWarnings(std::ostream& err, const std::vector<std::string>& warnings);

// Shortest text that reads back as the same double (25 -> "25", 29.97 -> "29.97").
std::string FormatNumber(double value);

}  // namespace fba::cli
