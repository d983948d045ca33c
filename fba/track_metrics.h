// FAP-domain error between two tracks: how far a decoded (or otherwise processed) track is from
// a reference, per FAP in its own FAP units and overall. Used by the codec benchmarks and by
// `fba compare`. Both tracks are played as a decoder plays them: a FAP outside a frame's mask
// keeps its last value (0 before it is first set), fba-bitstream.md §5.5.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fba/fap_track.h"

namespace fba {

struct FapError {
  bool active = false;  // set in some frame of either track
  double max_abs = 0;   // largest |a - b|, FAP units
  double rms = 0;       // root mean square of (a - b) over the compared frames
};

struct TrackError {
  size_t frames_a = 0, frames_b = 0;
  size_t frames_compared = 0;             // min(frames_a, frames_b)
  std::array<FapError, kNumFaps> per_fap;  // low-level FAPs at [n - 1]; [0] and [1] unused
  double max_abs = 0;                     // over every active low-level FAP and frame
  double rms = 0;                         // root mean square over the same
  int active_faps = 0;
  int64_t viseme_mismatches = 0;          // frames whose held FAP 1 fields differ
  int64_t expression_mismatches = 0;      // frames whose held FAP 2 fields differ
  std::vector<double> frame_rms;          // per compared frame, over the active FAPs

  bool identical() const {
    return frames_a == frames_b && max_abs == 0 && viseme_mismatches == 0 && expression_mismatches == 0;
  }
};

TrackError CompareTracks(const FapTrack& a, const FapTrack& b);

}  // namespace fba
