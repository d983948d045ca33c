#include "fba/bap_track.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace fba {

BapMask BapMaskOf(std::initializer_list<int> baps) {
  BapMask mask;
  for (int bap : baps)
    if (bap >= 1 && bap <= kNumBaps) mask.set(static_cast<size_t>(bap - 1));
  return mask;
}

BapMask BapMaskRange(int first, int last) {
  BapMask mask;
  for (int bap = std::max(first, 1); bap <= std::min(last, kNumBaps); ++bap) mask.set(static_cast<size_t>(bap - 1));
  return mask;
}

std::string_view BapAngleUnitName(BapAngleUnit unit) {
  return unit == BapAngleUnit::kRadian1e5 ? "1e-5 rad" : "100000 = 180 deg";
}

std::string_view BapAngleUnitOption(BapAngleUnit unit) {
  return unit == BapAngleUnit::kRadian1e5 ? "rad1e5" : "halfturn";
}

std::optional<BapAngleUnit> BapAngleUnitByName(std::string_view name) {
  for (BapAngleUnit unit : kBapAngleUnits)
    if (name == BapAngleUnitName(unit) || name == BapAngleUnitOption(unit)) return unit;
  return std::nullopt;
}

double BapRadiansPerUnit(BapAngleUnit unit) {
  return unit == BapAngleUnit::kRadian1e5 ? 1e-5 : std::numbers::pi * 1e-5;
}

double BapRadians(int bap, int32_t value, BapAngleUnit unit) {
  if (Bap(bap).kind != BapKind::kRotation) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(value) * BapRadiansPerUnit(unit);
}

double BapDegrees(int bap, int32_t value, BapAngleUnit unit) {
  return BapRadians(bap, value, unit) * (180.0 / std::numbers::pi);
}

std::optional<int32_t> ConvertBapValue(int bap, int32_t value, BapAngleUnit from, BapAngleUnit to) {
  if (from == to || Bap(bap).kind != BapKind::kRotation) return value;
  // 1e-5 rad -> half turns divides by pi, the other way multiplies by it.
  const double scale = to == BapAngleUnit::kRadian1e5 ? std::numbers::pi : 1.0 / std::numbers::pi;
  const double converted = std::round(static_cast<double>(value) * scale);
  if (converted < std::numeric_limits<int32_t>::min() || converted > std::numeric_limits<int32_t>::max())
    return std::nullopt;
  return static_cast<int32_t>(converted);
}

}  // namespace fba
