#include "fba/analysis/point_track.h"

#include <algorithm>

namespace fba::analysis {

bool PointTrack::is_stand_in(FeaturePointId id) const {
  return std::find(stand_ins.begin(), stand_ins.end(), id) != stand_ins.end();
}

std::vector<FeaturePointId> PointTrack::common_points() const {
  std::vector<FeaturePointId> out;
  for (FeaturePointId id : AllFeaturePoints()) {
    bool everywhere = false;
    for (const PointFrame& f : frames) {
      if (!f.valid) continue;
      if (!f.points.get(id)) {
        everywhere = false;
        break;
      }
      everywhere = true;
    }
    if (everywhere) out.push_back(id);
  }
  return out;
}

}  // namespace fba::analysis
