#include "fba/analysis/geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace fba::analysis::detail {
namespace {

constexpr FeaturePointId kLeftPupil{3, 5}, kRightPupil{3, 6}, kNoseTip{9, 3};
// Mouth points, in order of preference, for the face's vertical axis.
constexpr FeaturePointId kMouthPoints[] = {{8, 1}, {8, 2}, {2, 2}, {2, 3}, {8, 3}, {8, 4}, {2, 4}, {2, 5}};

}  // namespace

std::optional<Similarity> AlignPoints(const FeaturePointSet& from, const FeaturePointSet& to,
                                      const std::vector<FeaturePointId>& points, int dims) {
  std::vector<Eigen::Vector3d> a, b;
  for (FeaturePointId id : points) {
    const auto p = from.get(id), q = to.get(id);
    if (!p || !q) continue;
    a.push_back(ToEigen(*p));
    b.push_back(ToEigen(*q));
  }
  if (a.size() < 3) return std::nullopt;
  const int d = dims == 2 ? 2 : 3;
  Eigen::MatrixXd src(d, static_cast<Eigen::Index>(a.size())), dst(d, static_cast<Eigen::Index>(a.size()));
  for (size_t i = 0; i < a.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = a[i].head(d);
    dst.col(static_cast<Eigen::Index>(i)) = b[i].head(d);
  }
  // Coincident points (all at one place) give no alignment.
  const Eigen::VectorXd mean = src.rowwise().mean();
  if ((src.colwise() - mean).squaredNorm() <= 0 || (dst.colwise() - dst.rowwise().mean()).squaredNorm() <= 0)
    return std::nullopt;
  const Eigen::MatrixXd t = Eigen::umeyama(src, dst, true);
  Similarity s;
  const Eigen::MatrixXd linear = t.topLeftCorner(d, d);
  const double det = std::fabs(linear.determinant());
  s.scale = d == 2 ? std::sqrt(det) : std::cbrt(det);
  if (!(s.scale > 0) || !std::isfinite(s.scale)) return std::nullopt;
  s.rotation.setIdentity();
  s.rotation.topLeftCorner(d, d) = linear / s.scale;
  s.translation.setZero();
  s.translation.head(d) = t.topRightCorner(d, 1);
  return s;
}

FeaturePointSet FaceFrame::Apply(const FeaturePointSet& points) const {
  FeaturePointSet out;
  for (FeaturePointId id : AllFeaturePoints())
    if (const auto p = points.get(id)) out.set(id, Apply(*p));
  return out;
}

Result<FaceFrame> FaceFrameOf(const FeaturePointSet& neutral, int dims, const std::string& what,
                              std::vector<std::string>& warnings) {
  const auto left = neutral.get(kLeftPupil), right = neutral.get(kRightPupil);
  if (!left || !right) return InvalidArgument(what + ": needs both pupils (3.5, 3.6) or the eyes they stand in for");
  Eigen::Vector3d mouth = Eigen::Vector3d::Zero();
  int mouth_points = 0;
  for (FeaturePointId id : kMouthPoints)
    if (const auto p = neutral.get(id)) {
      mouth += ToEigen(*p);
      ++mouth_points;
    }
  if (mouth_points == 0) return InvalidArgument(what + ": needs a mouth point (8.1-8.4 or 2.2-2.5) to find the face's up");
  mouth /= mouth_points;
  Eigen::Vector3d l = ToEigen(*left), r = ToEigen(*right);
  if (dims == 2) l.z() = r.z() = mouth.z() = 0;
  const Eigen::Vector3d across = l - r;
  const Eigen::Vector3d eyes = 0.5 * (l + r);
  const double scale = across.norm();
  if (!(scale > 0) || !std::isfinite(scale))
    return InvalidArgument(what + ": the pupils 3.5 and 3.6 coincide (an impossible neutral face)");
  const Eigen::Vector3d x = across / scale;
  Eigen::Vector3d up = eyes - mouth;
  up -= up.dot(x) * x;
  if (!(up.norm() > 1e-6 * scale))
    return InvalidArgument(what + ": the mouth lies on the line through the pupils (an impossible neutral face)");
  const Eigen::Vector3d y = up.normalized();
  Eigen::Vector3d z = x.cross(y);
  FaceFrame frame;
  frame.dims = dims;
  frame.origin = eyes;
  if (dims == 3) {
    // A real face's nose tip points out of the face: if it lies behind the eyes the input is in
    // left-handed coordinates, and mirroring z brings it to the face frame.
    if (const auto nose = neutral.get(kNoseTip); nose && (ToEigen(*nose) - eyes).dot(z) < 0) {
      z = -z;
      warnings.push_back(what + ": the nose tip lies behind the eyes in the input's coordinates (left-handed axes?); "
                                "z is mirrored");
    }
  } else {
    z = Eigen::Vector3d::UnitZ();
  }
  frame.axes.row(0) = x.transpose();
  frame.axes.row(1) = y.transpose();
  frame.axes.row(2) = z.transpose();
  return frame;
}

void AlignFaceFrame(FaceFrame& frame, const FeaturePointSet& neutral, const FeaturePointSet& reference,
                    const std::vector<FeaturePointId>& points) {
  const auto turn = AlignPoints(frame.Apply(neutral), reference, points, frame.dims);
  if (turn) frame.axes = turn->rotation * frame.axes;
}

HeadAngles AnglesOf(const Eigen::Matrix3d& m) {
  // R = Ry(yaw) Rx(pitch) Rz(roll): m(1,2) = -sin(pitch), m(0,2) / m(2,2) = tan(yaw),
  // m(1,0) / m(1,1) = tan(roll).
  HeadAngles a;
  a.pitch = std::asin(std::clamp(-m(1, 2), -1.0, 1.0));
  a.yaw = std::atan2(m(0, 2), m(2, 2));
  a.roll = std::atan2(m(1, 0), m(1, 1));
  return a;
}

Eigen::Matrix3d RotationOf(const HeadAngles& a) {
  return (Eigen::AngleAxisd(a.yaw, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(a.pitch, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(a.roll, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

}  // namespace fba::analysis::detail
