// The in-memory body animation: what a .bap file holds, what the body encoder will consume and
// the body decoder produce. The body counterpart of FapTrack (fba/fap_track.h).
#pragma once

#include <array>
#include <bitset>
#include <cstdint>
#include <string>
#include <vector>

#include "fba/bap_table.h"

namespace fba {

// Which BAPs a frame carries. Bit (n - 1) is BAP n (BAP-number order, not coding order).
using BapMask = std::bitset<kNumBaps>;

struct BapFrame {
  int64_t frame_number = 0;  // as given by the source (any start, gaps allowed)
  BapMask mask;
  // Values at [n - 1] in the units of BapInfo::unit: rotations in 1e-5 rad whatever the file's
  // dialect (readers convert), translations and extension BAPs as written. Invariant: a BAP
  // outside the mask has value 0 (set() and clear() keep it), so equal frames mean equal content.
  std::array<int32_t, kNumBaps> values{};

  bool has(int bap) const { return mask.test(static_cast<size_t>(bap - 1)); }
  int32_t value(int bap) const { return values[static_cast<size_t>(bap - 1)]; }
  void set(int bap, int32_t v) {
    mask.set(static_cast<size_t>(bap - 1));
    values[static_cast<size_t>(bap - 1)] = v;
  }
  void clear(int bap) {
    mask.reset(static_cast<size_t>(bap - 1));
    values[static_cast<size_t>(bap - 1)] = 0;
  }
  bool operator==(const BapFrame&) const = default;
};

struct BapTrack {
  std::string name = "fba";
  double fps = 25.0;
  std::vector<BapFrame> frames;

  // Frames are timed by their index and the frame rate, never by frame_number.
  double time_of(size_t index) const { return fps > 0 ? static_cast<double>(index) / fps : 0.0; }
  double duration() const { return fps > 0 ? static_cast<double>(frames.size()) / fps : 0.0; }
  bool operator==(const BapTrack&) const = default;
};

}  // namespace fba
