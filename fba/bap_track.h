// The in-memory body animation: what a .bap file holds, what the body encoder consumes and the
// body decoder produces. The body counterpart of FapTrack (fba/fap_track.h).
//
// Values are kept exactly as the source wrote them: a .bap file's numbers, or a stream's decoded
// numbers. The bitstream is unit-free (fba-bap.md §4 "Units", §7.6 rule 7), so the unit of the
// rotations is metadata of the track (angle_unit), used only where a physical angle matters
// (degrees in `fba info`, writing a .bap dialect whose unit is fixed, a skeleton): ask
// BapRadians() for the angle rather than assuming a unit.
#pragma once

#include <array>
#include <bitset>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fba/bap_table.h"

namespace fba {

// Which BAPs a frame carries. Bit (n - 1) is BAP n (BAP-number order, not coding order).
using BapMask = std::bitset<kNumBaps>;
// Masks by BAP number: a list ({4, 14, 32}) and a closed range (32..47). Numbers outside
// 1..kNumBaps are ignored.
BapMask BapMaskOf(std::initializer_list<int> baps);
BapMask BapMaskRange(int first, int last);

// The unit of rotation values (translations and extension BAPs have none of ours, §4).
enum class BapAngleUnit : uint8_t {
  kRadian1e5,    // 1e-5 rad: 314159 = 180 degrees (3.1 and 2.1 files, Greta, [memory] ISO)
  kHalfTurn1e5,  // 100000 = 180 degrees, i.e. pi * 1e-5 rad (VREng's 3.2 files, the EPFL 1999 file)
};
inline constexpr std::array<BapAngleUnit, 2> kBapAngleUnits = {BapAngleUnit::kRadian1e5, BapAngleUnit::kHalfTurn1e5};
std::string_view BapAngleUnitName(BapAngleUnit unit);                   // "1e-5 rad", "100000 = 180 deg"
std::optional<BapAngleUnit> BapAngleUnitByName(std::string_view name);  // also "rad1e5", "halfturn"
std::string_view BapAngleUnitOption(BapAngleUnit unit);                  // "rad1e5", "halfturn"
// Radians per unit: 1e-5, or pi * 1e-5.
double BapRadiansPerUnit(BapAngleUnit unit);

struct BapFrame {
  int64_t frame_number = 0;  // as given by the source (any start, gaps allowed)
  BapMask mask;
  // Values at [n - 1], as written by the source (rotations in the track's angle_unit). Invariant:
  // a BAP outside the mask has value 0 (set() and clear() keep it), so equal frames mean equal
  // content.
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
  // The unit of every rotation value of the track: a .bap file's (its "# angle unit:" comment,
  // the reader's option, else VREng's convention: 100000 = 180 deg for version 3.2); for a
  // decoded stream 1e-5 rad (ISO, [memory]) unless the caller says otherwise.
  BapAngleUnit angle_unit = BapAngleUnit::kRadian1e5;
  std::vector<BapFrame> frames;

  // Frames are timed by their index and the frame rate, never by frame_number.
  double time_of(size_t index) const { return fps > 0 ? static_cast<double>(index) / fps : 0.0; }
  double duration() const { return fps > 0 ? static_cast<double>(frames.size()) / fps : 0.0; }
  bool operator==(const BapTrack&) const = default;
};

// The angle of rotation BAP `bap` holding `value` in `unit`, in radians (degrees). For a
// translation or an extension BAP, which is no angle, NaN.
double BapRadians(int bap, int32_t value, BapAngleUnit unit);
double BapDegrees(int bap, int32_t value, BapAngleUnit unit);
// The same for a frame of a track: "radians of BAP n's value in this track". Precondition: the
// frame carries the BAP (outside the mask a value is 0, which says nothing).
inline double BapRadians(const BapTrack& track, const BapFrame& frame, int bap) {
  return BapRadians(bap, frame.value(bap), track.angle_unit);
}

// A value of BAP `bap` written in `from`, in `to`: rotations rescaled and rounded to the
// nearest integer, everything else unchanged. Fails (nullopt) when the result leaves int32.
std::optional<int32_t> ConvertBapValue(int bap, int32_t value, BapAngleUnit from, BapAngleUnit to);

}  // namespace fba
