#include "fba/body/pose.h"

#include <cmath>
#include <limits>
#include <string>

namespace fba::body {

BodyAngles AnglesOfFrame(const BapTrack& track, const BapFrame& frame) {
  BodyAngles a;
  const double per_unit = BapRadiansPerUnit(track.angle_unit);
  for (int bap = 1; bap <= kNumStandardBaps; ++bap) {
    if (!frame.has(bap)) continue;
    const BapInfo& info = Bap(bap);
    if (info.kind == BapKind::kRotation) a.radians[static_cast<size_t>(bap - 1)] = frame.value(bap) * per_unit;
  }
  // 181 vertical (y), 182 lateral (x), 183 frontal (z): the table's translation axis codes 5, 4, 6.
  for (int bap = 181; bap <= 183; ++bap) {
    if (!frame.has(bap)) continue;
    const int axis = Bap(bap).axis - 4;
    a.translation[axis] = frame.value(bap) * kMetresPerTranslationUnit;
  }
  return a;
}

Result<BapFrame> FrameOfAngles(const BodyAngles& angles, const BapMask& mask, BapAngleUnit unit) {
  BapFrame f;
  const double per_unit = BapRadiansPerUnit(unit);
  for (int bap = 1; bap <= kNumStandardBaps; ++bap) {
    if (!mask.test(static_cast<size_t>(bap - 1))) continue;
    const BapInfo& info = Bap(bap);
    double v = 0;
    if (info.kind == BapKind::kRotation) v = angles.radians[static_cast<size_t>(bap - 1)] / per_unit;
    else v = angles.translation[info.axis - 4] / kMetresPerTranslationUnit;
    const double rounded = std::nearbyint(v);
    if (!(std::fabs(rounded) <= static_cast<double>(std::numeric_limits<int32_t>::max())))
      return OutOfRange("BAP " + std::to_string(bap) + " (" + std::string(info.name) + "): " + std::to_string(v) +
                        " does not fit a 32-bit value");
    f.set(bap, static_cast<int32_t>(rounded));
  }
  return f;
}

void ComputePose(const Humanoid& humanoid, const BodyAngles& angles, AxisSigns signs, BodyPose& out) {
  const int n = humanoid.size();
  out.orientation.resize(static_cast<size_t>(n));
  out.position.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Joint& j = humanoid.joint(i);
    const Eigen::Matrix3d local = humanoid.LocalRotation(i, angles.radians, signs);
    if (j.parent < 0) {
      out.orientation[static_cast<size_t>(i)] = local;
      out.position[static_cast<size_t>(i)] = j.center + angles.translation;
      continue;
    }
    const size_t p = static_cast<size_t>(j.parent);
    out.position[static_cast<size_t>(i)] = out.position[p] + out.orientation[p] * (j.center - humanoid.joint(j.parent).center);
    out.orientation[static_cast<size_t>(i)] = out.orientation[p] * local;
  }
}

const BapFrame& BapHold::Apply(const BapFrame& next) {
  for (int bap = 1; bap <= kNumBaps; ++bap)
    if (next.has(bap)) state_.set(bap, next.value(bap));
  state_.frame_number = next.frame_number;
  return state_;
}

}  // namespace fba::body
