#include "fba/fapu.h"

#include <charconv>
#include <cmath>

namespace fba {
namespace {
// Feature points per group 2..11 ([memory] 14496-2 Figure C-1).
constexpr std::array<int, 10> kGroupSizes = {14, 14, 6, 4, 4, 1, 10, 15, 10, 6};
}  // namespace

int FeaturePointGroupSize(int group) {
  if (group < kFirstFeaturePointGroup || group > kLastFeaturePointGroup) return 0;
  return kGroupSizes[static_cast<size_t>(group - kFirstFeaturePointGroup)];
}

bool IsValidFeaturePoint(FeaturePointId id) {
  return id.index >= 1 && id.index <= FeaturePointGroupSize(id.group);
}

std::string FeaturePointName(FeaturePointId id) {
  return std::to_string(id.group) + "." + std::to_string(id.index);
}

Result<FeaturePointId> ParseFeaturePoint(std::string_view text) {
  const size_t dot = text.find('.');
  int group = 0, index = 0;
  if (dot == std::string_view::npos) return ParseError("feature point '" + std::string(text) + "': expected G.I");
  auto r1 = std::from_chars(text.data(), text.data() + dot, group);
  auto r2 = std::from_chars(text.data() + dot + 1, text.data() + text.size(), index);
  if (r1.ec != std::errc() || r1.ptr != text.data() + dot || r2.ec != std::errc() ||
      r2.ptr != text.data() + text.size())
    return ParseError("feature point '" + std::string(text) + "': expected G.I with integers");
  FeaturePointId id{static_cast<uint8_t>(group), static_cast<uint8_t>(index)};
  if (group < 0 || group > 255 || index < 0 || index > 255 || !IsValidFeaturePoint(id))
    return ParseError("feature point '" + std::string(text) + "' does not exist in MPEG-4 groups 2..11");
  return id;
}

const std::vector<FeaturePointId>& AllFeaturePoints() {
  static const std::vector<FeaturePointId> points = [] {
    std::vector<FeaturePointId> out;
    for (int g = kFirstFeaturePointGroup; g <= kLastFeaturePointGroup; ++g)
      for (int i = 1; i <= FeaturePointGroupSize(g); ++i)
        out.push_back({static_cast<uint8_t>(g), static_cast<uint8_t>(i)});
    return out;
  }();
  return points;
}

void FeaturePointSet::set(FeaturePointId id, Vec3 p) {
  if (IsValidFeaturePoint(id)) points_[id.group - 2][id.index - 1] = p;
}

std::optional<Vec3> FeaturePointSet::get(FeaturePointId id) const {
  if (!IsValidFeaturePoint(id)) return std::nullopt;
  return points_[id.group - 2][id.index - 1];
}

double FapUnits::of(FapUnit unit) const {
  switch (unit) {
    case FapUnit::kIRISD: return irisd;
    case FapUnit::kES: return es;
    case FapUnit::kENS: return ens;
    case FapUnit::kMNS: return mns;
    case FapUnit::kMW: return mw;
    case FapUnit::kAU: return kAngleUnit;
    case FapUnit::kNone: return 0.0;
  }
  return 0.0;
}

Result<FapUnits> ComputeFapUnits(const FeaturePointSet& neutral) {
  auto need = [&](int g, int i) { return neutral.get({static_cast<uint8_t>(g), static_cast<uint8_t>(i)}); };
  const auto p31 = need(3, 1), p33 = need(3, 3), p35 = need(3, 5), p36 = need(3, 6);
  const auto p915 = need(9, 15), p22 = need(2, 2), p83 = need(8, 3), p84 = need(8, 4);
  if (!p31 || !p33 || !p35 || !p36 || !p915 || !p22 || !p83 || !p84)
    return InvalidArgument("FAPU need feature points 2.2, 3.1, 3.3, 3.5, 3.6, 8.3, 8.4 and 9.15");
  FapUnits u;
  u.irisd = std::fabs(p31->y - p33->y) / 1024.0;
  u.es = std::fabs(p35->x - p36->x) / 1024.0;
  u.ens = std::fabs(p35->y - p915->y) / 1024.0;
  u.mns = std::fabs(p915->y - p22->y) / 1024.0;
  u.mw = std::fabs(p83->x - p84->x) / 1024.0;
  if (u.irisd <= 0 || u.es <= 0 || u.ens <= 0 || u.mns <= 0 || u.mw <= 0)
    return InvalidArgument("FAPU: a neutral-face distance is zero (coincident feature points)");
  return u;
}

}  // namespace fba
