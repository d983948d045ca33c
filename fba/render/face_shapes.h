// The high-level FAPs as stored target shapes: each of the 14 visemes (FAP 1) and 6 archetypal
// expressions (FAP 2) is a set of low-level FAP values, blended per fba-bitstream.md §4.
#pragma once

#include <array>
#include <cstdint>

#include "fba/fap_track.h"

namespace fba::render {

using FapValues = std::array<double, kNumFaps>;  // low-level values at [n - 1], FAP units

// Target shape of expression 0..6 (0 neutral) at full intensity (63), and of viseme 0..14.
// Out-of-range numbers give the neutral shape.
const FapValues& ExpressionShape(int expression);
const FapValues& VisemeShape(int viseme);

// What a frame asks the face to do: its masked low-level FAPs plus, when FAP 1 / FAP 2 are
// masked, viseme1 * blend/63 + viseme2 * (1 - blend/63) and
// expression1 * intensity1/63 + expression2 * intensity2/63. Unmasked FAPs are neutral (0).
// The high-level shapes add to the low-level values (so speech can ride on a smile).
FapValues EffectiveFapValues(const FapFrame& frame);

// Playback state of a track: MPEG-4 decoders hold a FAP's last value while it is not sent
// (fba-bitstream.md §5.5), so each frame is rendered with every FAP it or an earlier frame set.
class FapHold {
 public:
  const FapFrame& Apply(const FapFrame& next);
  const FapFrame& current() const { return state_; }
  void Reset() { state_ = {}; }

 private:
  FapFrame state_;
};

}  // namespace fba::render
