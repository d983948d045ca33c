#include "fba/body/rotation.h"

#include <algorithm>
#include <cmath>

namespace fba::body {

char AxisLetter(Axis axis) { return "XYZ"[static_cast<int>(axis)]; }

Eigen::Matrix3d AxisRotation(Axis axis, double radians) {
  return Eigen::AngleAxisd(radians, AxisVector(axis)).toRotationMatrix();
}

Eigen::Matrix3d ComposeEuler(std::span<const Axis> axes, std::span<const double> radians) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (size_t i = 0; i < axes.size(); ++i) r = r * AxisRotation(axes[i], radians[i]);
  return r;
}

std::array<double, 3> DecomposeEuler(const Eigen::Matrix3d& R, const std::array<Axis, 3>& sequence) {
  // For R = R_a(t0) R_b(t1) R_c(t2) with (a, b, c) a permutation of (0, 1, 2) and s = +1 for an
  // even permutation (xyz, yzx, zxy), -1 for an odd one, multiplying out gives
  //   R(a,c) = s sin t1,  R(b,c) = -s sin t0 cos t1,  R(c,c) = cos t0 cos t1,
  //   R(a,b) = -s cos t1 sin t2,  R(a,a) = cos t1 cos t2.
  const int a = static_cast<int>(sequence[0]), b = static_cast<int>(sequence[1]), c = static_cast<int>(sequence[2]);
  const double s = ((b - a + 3) % 3 == 1) ? 1.0 : -1.0;
  const double sin1 = std::clamp(s * R(a, c), -1.0, 1.0);
  const double cos1 = std::hypot(R(a, a), R(a, b));
  std::array<double, 3> t{};
  if (cos1 > 1e-12) {
    t[0] = std::atan2(-s * R(b, c), R(c, c));
    t[1] = std::atan2(sin1, cos1);
    t[2] = std::atan2(-s * R(a, b), R(a, a));
  } else {
    // Gimbal lock: axes a and c coincide; put the whole turn into t0. With t2 = 0,
    // R(c,b) = s sin t0 and R(b,b) = cos t0 (t1 = +-pi/2).
    t[0] = std::atan2(s * R(c, b), R(b, b));
    t[1] = sin1 > 0 ? kPi / 2 : -kPi / 2;
    t[2] = 0;
  }
  return t;
}

std::array<Axis, 3> CompleteSequence(std::span<const Axis> axes) {
  std::array<Axis, 3> out{};
  size_t n = 0;
  for (Axis a : axes)
    if (n < 3) out[n++] = a;
  for (Axis a : {Axis::kX, Axis::kY, Axis::kZ})
    if (n < 3 && std::find(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n), a) == out.begin() + static_cast<std::ptrdiff_t>(n))
      out[n++] = a;
  return out;
}

double AngleOf(const Eigen::Matrix3d& R) {
  // acos of the trace is ill-conditioned near 0; the axis-angle of the quaternion is not.
  const Eigen::Quaterniond q(R);
  return 2.0 * std::atan2(q.vec().norm(), std::fabs(q.w()));
}

Eigen::Matrix3d RotationBetween(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  if (from.norm() < 1e-12 || to.norm() < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
}

}  // namespace fba::body
