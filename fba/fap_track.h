// The in-memory FAP animation: what a .fap file holds, what the encoder consumes, what the
// decoder produces, what synthesis writes and what the rasterizer plays.
#pragma once

#include <bitset>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fba/fap_table.h"

namespace fba {

// FAP 1 fields (§4.1).
struct VisemeParams {
  int select1 = 0;  // 0..14
  int select2 = 0;  // 0..14
  int blend = 0;    // 0..63
  int def = 0;      // 0/1
  bool operator==(const VisemeParams&) const = default;
};

// FAP 2 fields (§4.2), in bitstream and .fap order.
struct ExpressionParams {
  int select1 = 0;     // 0..6
  int intensity1 = 0;  // 0..63
  int select2 = 0;     // 0..6
  int intensity2 = 0;  // 0..63
  int init_face = 0;   // 0/1
  int def = 0;         // 0/1
  bool operator==(const ExpressionParams&) const = default;
};

// Which FAPs a frame carries. Bit (n - 1) is FAP n.
using FapMask = std::bitset<kNumFaps>;

struct FapFrame {
  int64_t frame_number = 0;  // as given by the source (index, 1-based index or milliseconds)
  FapMask mask;
  std::array<int32_t, kNumFaps> values{};  // low-level values in FAP units at [n - 1]; [0], [1] unused
  VisemeParams viseme;                     // valid when mask[0]
  ExpressionParams expression;             // valid when mask[1]

  bool has(int fap) const { return mask.test(static_cast<size_t>(fap - 1)); }
  int32_t value(int fap) const { return values[static_cast<size_t>(fap - 1)]; }
  void set(int fap, int32_t v) {
    mask.set(static_cast<size_t>(fap - 1));
    values[static_cast<size_t>(fap - 1)] = v;
  }
  bool operator==(const FapFrame&) const = default;
};

struct FapTrack {
  std::string version = "2.1";
  std::string name = "fba";
  double fps = 25.0;
  std::vector<FapFrame> frames;

  // Frames are timed by their index and the frame rate, never by frame_number.
  double time_of(size_t index) const { return fps > 0 ? static_cast<double>(index) / fps : 0.0; }
  double duration() const { return fps > 0 ? static_cast<double>(frames.size()) / fps : 0.0; }
  bool operator==(const FapTrack&) const = default;
};

}  // namespace fba
