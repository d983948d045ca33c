// A printable summary of a FapTrack: what `fba info` shows for a .fap file and what other
// commands (demo, synth) print about the track they made.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <set>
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

// What a summary says about a sequence of frames (FapFrame or BapFrame): numbering and masks.
struct FrameSequenceStats {
  int64_t first_frame_number = 0;
  int64_t last_frame_number = 0;
  std::optional<int64_t> frame_number_step;  // set when every step between frame numbers is equal
  size_t distinct_masks = 0;
  size_t mask_changes = 0;                   // frames whose mask differs from the previous frame's
  size_t empty_frames = 0;                   // frames whose mask is empty
};

template <typename Frame>
FrameSequenceStats SummarizeFrameSequence(const std::vector<Frame>& frames) {
  FrameSequenceStats s;
  if (frames.empty()) return s;
  s.first_frame_number = frames.front().frame_number;
  s.last_frame_number = frames.back().frame_number;
  std::set<std::string> masks;
  bool equal_steps = frames.size() > 1;
  for (size_t i = 0; i < frames.size(); ++i) {
    masks.insert(frames[i].mask.to_string());
    s.empty_frames += frames[i].mask.none();
    if (i == 0) continue;
    if (frames[i].mask != frames[i - 1].mask) ++s.mask_changes;
    const int64_t step = frames[i].frame_number - frames[i - 1].frame_number;
    if (i == 1) s.frame_number_step = step;
    if (step != s.frame_number_step) equal_steps = false;
  }
  if (!equal_steps) s.frame_number_step.reset();
  s.distinct_masks = masks.size();
  return s;
}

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
void PrintWarnings(const std::vector<std::string>& warnings);  // on std::cerr

// Shortest text that reads back as the same double (25 -> "25", 29.97 -> "29.97").
std::string FormatNumber(double value);

}  // namespace fba::cli
