// Helpers of the body codec tests: BAP masks, a smooth body motion, the quantiser-bound check.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <vector>

#include "fba/bap_table.h"
#include "fba/bap_track.h"

namespace fba::codec {

// A smooth motion per masked BAP: rotations within about +-120 degrees (1e-5 rad), the root
// translations within +-1500, extension BAPs within +-1500; a little noise.
inline BapTrack SmoothBody(uint32_t seed, int frames, const BapMask& mask, double scale = 1.0) {
  std::mt19937 rng(seed);
  BapTrack t;
  t.fps = 25;
  std::vector<double> phase(kNumBaps + 1), speed(kNumBaps + 1);
  for (int bap = 1; bap <= kNumBaps; ++bap) {
    phase[static_cast<size_t>(bap)] = std::uniform_real_distribution<double>(0, 6.28)(rng);
    speed[static_cast<size_t>(bap)] = std::uniform_real_distribution<double>(0.02, 0.2)(rng);
  }
  for (int i = 0; i < frames; ++i) {
    BapFrame f;
    f.frame_number = i;
    for (int bap = 1; bap <= kNumBaps; ++bap) {
      if (!mask.test(static_cast<size_t>(bap - 1))) continue;
      const double amplitude = scale * (Bap(bap).kind == BapKind::kRotation ? 200000.0 : 1500.0);
      const double v = amplitude * std::sin(phase[static_cast<size_t>(bap)] + speed[static_cast<size_t>(bap)] * i);
      f.set(bap, static_cast<int32_t>(std::lround(v)) + static_cast<int32_t>(rng() % 7) - 3);
    }
    t.frames.push_back(f);
  }
  return t;
}

// Every decoded BAP within floor(step / 2) of the input, masks identical (fba-bap.md §11 item 16).
inline void ExpectWithinStep(const BapTrack& in, const BapTrack& out, int bap_quant, BqpTable table) {
  ASSERT_EQ(in.frames.size(), out.frames.size());
  for (size_t i = 0; i < in.frames.size(); ++i) {
    ASSERT_EQ(in.frames[i].mask, out.frames[i].mask) << "frame " << i;
    for (int bap = 1; bap <= kNumBaps; ++bap) {
      if (!in.frames[i].has(bap)) continue;
      const int64_t bound = BapStep(bap, bap_quant, table) / 2;
      ASSERT_LE(std::abs(int64_t{in.frames[i].value(bap)} - out.frames[i].value(bap)), bound)
          << "frame " << i << " BAP " << bap << " q" << bap_quant;
    }
  }
}

}  // namespace fba::codec
