// Helpers shared by the codec tests: synthetic tracks and round-trip comparisons.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/fap_track.h"

namespace fba::codec::testing {

// A smooth random walk over the masked FAPs, scaled to each FAP's QP so the values move by a
// few quantiser steps per frame (like real animation).
inline FapTrack SmoothTrack(uint32_t seed, int frames, const FapMask& mask, int amplitude = 400) {
  std::mt19937 rng(seed);
  FapTrack t;
  t.fps = 25;
  std::vector<double> phase(kNumFaps + 1), speed(kNumFaps + 1);
  for (int fap = 1; fap <= kNumFaps; ++fap) {
    phase[static_cast<size_t>(fap)] = std::uniform_real_distribution<double>(0, 6.28)(rng);
    speed[static_cast<size_t>(fap)] = std::uniform_real_distribution<double>(0.02, 0.3)(rng);
  }
  for (int i = 0; i < frames; ++i) {
    FapFrame f;
    f.frame_number = i;
    f.mask = mask;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!f.has(fap)) continue;
      const double a = amplitude * (Fap(fap).qp > 8 ? 20 : 1);
      const double v = a * std::sin(phase[static_cast<size_t>(fap)] + speed[static_cast<size_t>(fap)] * i);
      f.values[static_cast<size_t>(fap - 1)] = static_cast<int32_t>(std::lround(v)) + static_cast<int32_t>(rng() % 5) - 2;
    }
    if (f.has(1)) {
      f.viseme = {static_cast<int>((i / 3) % 15), static_cast<int>((i / 5 + 3) % 15), static_cast<int>((i * 7) % 64),
                  static_cast<int>(i % 2)};
    }
    if (f.has(2)) {
      f.expression = {static_cast<int>((i / 10) % 7), static_cast<int>((i * 3) % 64), static_cast<int>((i / 7 + 1) % 7),
                      static_cast<int>(63 - (i * 5) % 64), static_cast<int>(i == 0), static_cast<int>(i % 3 == 0)};
    }
    t.frames.push_back(f);
  }
  return t;
}

inline FapMask MaskOf(std::initializer_list<int> faps) {
  FapMask m;
  for (int f : faps) m.set(static_cast<size_t>(f - 1));
  return m;
}
inline FapMask RangeMask(int first, int last) {
  FapMask m;
  for (int f = first; f <= last; ++f) m.set(static_cast<size_t>(f - 1));
  return m;
}

inline std::vector<uint8_t> EncodeOrDie(const FapTrack& track, const EncoderOptions& options) {
  auto enc = EncodeTrack(track, options);
  EXPECT_TRUE(enc.ok()) << enc.status().message();
  return enc.ok() ? enc->bytes : std::vector<uint8_t>{};
}

// The stream through the frame-at-a-time API, bytes taken after every frame (empty on failure).
inline std::vector<uint8_t> EncodeFrameAtATime(const FapTrack& track, const EncoderOptions& options) {
  auto enc = Encoder::Create(options);
  EXPECT_TRUE(enc.ok()) << enc.status().message();
  if (!enc.ok()) return {};
  std::vector<uint8_t> streamed;
  auto take = [&] {
    const std::vector<uint8_t> part = enc->TakeBytes();
    streamed.insert(streamed.end(), part.begin(), part.end());
  };
  for (const FapFrame& f : track.frames) {
    const Status added = enc->AddFrame(f);
    EXPECT_TRUE(added.ok()) << added.message();
    if (!added.ok()) return {};
    take();
  }
  const Status finished = enc->Finish();
  EXPECT_TRUE(finished.ok()) << finished.message();
  if (!finished.ok()) return {};
  take();
  return streamed;
}

// What a decoder's default track (TrackOutputOptions::hold_explicit) shows for a track coded
// losslessly without left/right copies, restated from the rule: a FAP stays in the mask from the
// first frame that has it, holding the last value it was given; FAP 1/2 hold their selects and
// weights but not their one-frame flags.
inline FapTrack WithHeldValues(const FapTrack& track) {
  FapTrack out = track;
  FapMask seen;
  FapFrame last;
  for (FapFrame& f : out.frames) {
    for (int fap = 1; fap <= kNumFaps; ++fap) {
      if (f.has(fap) || !seen.test(static_cast<size_t>(fap - 1))) continue;
      f.set(fap, last.value(fap));
      if (fap == 1) f.viseme = {last.viseme.select1, last.viseme.select2, last.viseme.blend, 0};
      if (fap == 2)
        f.expression = {last.expression.select1, last.expression.intensity1, last.expression.select2,
                        last.expression.intensity2, 0, 0};
    }
    seen |= f.mask;
    last = f;
  }
  return out;
}

// Coded values and masks equal (frame numbers aside).
inline void ExpectSameFaps(const FapTrack& want, const FapTrack& got) {
  ASSERT_EQ(want.frames.size(), got.frames.size());
  for (size_t i = 0; i < want.frames.size(); ++i) {
    const FapFrame& a = want.frames[i];
    const FapFrame& b = got.frames[i];
    ASSERT_EQ(a.mask, b.mask) << "frame " << i;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (a.has(fap)) {
        ASSERT_EQ(a.value(fap), b.value(fap)) << "frame " << i << " FAP " << fap;
      }
    }
    if (a.has(1)) {
      ASSERT_EQ(a.viseme, b.viseme) << "frame " << i;
    }
    if (a.has(2)) {
      ASSERT_EQ(a.expression, b.expression) << "frame " << i;
    }
  }
}

}  // namespace fba::codec::testing
