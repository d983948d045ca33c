// The 68-point landmark layout of iBUG 300-W (dlib, OpenFace, py-feat) and the MPEG-4 feature
// points it gives (analysis.md §3.3). The one table of this mapping in the project.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "fba/fap_table.h"
#include "fba/fapu.h"

namespace fba::analysis {

inline constexpr int kIbugPointCount = 68;

enum class IbugRole : uint8_t {
  kTracked,   // a landmark that sits on the feature point (or the mean of landmarks beside it)
  kStandIn,   // not on the feature point but standing in for it, for the FAP units only
};

// One MPEG-4 feature point as the mean of up to six 0-based 68-point landmarks.
struct IbugFeaturePoint {
  FeaturePointId point;
  IbugRole role = IbugRole::kTracked;
  int count = 1;
  std::array<int, 6> landmarks{};
};

std::span<const IbugFeaturePoint> IbugToMpeg4();

// The feature points the 68-point layout tracks (stand-ins left out), in group/index order.
std::vector<FeaturePointId> TrackedIbugPoints();

// The feature points of one frame of 68 landmarks (landmarks[i] = point i, 0-based).
FeaturePointSet MapIbug68(const std::array<Vec3, kIbugPointCount>& landmarks);

// py-feat's 68-point neutral face template (2-D, image pixels, y down), the neutral of last
// resort for a 2-D track with no neutral frame in it.
const std::array<Vec3, kIbugPointCount>& PyFeatNeutralTemplate();

}  // namespace fba::analysis
