// Internal to fba_analysis (not installed, included by its .cpp files only): the geometry the
// analysis shares, on Eigen types. The face frame that makes a neutral face upright, the
// similarity alignment of rigid points (Eigen::umeyama), and head angles in the convention of
// the rasterizer (R = Ry(yaw) Rx(pitch) Rz(roll), fba/render/deform.h).
#pragma once

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

#include "fba/fapu.h"
#include "fba/status.h"

namespace fba::analysis::detail {

inline Eigen::Vector3d ToEigen(const Vec3& p) { return {p.x, p.y, p.z}; }
inline Vec3 FromEigen(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// A similarity q = scale * rotation * p + translation (a proper rotation; in 2-D a rotation
// about z).
struct Similarity {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double scale = 1;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d Apply(const Eigen::Vector3d& p) const { return scale * (rotation * p) + translation; }
};

// The similarity that best maps `from` onto `to` (least squares over the points both have of
// `points`), in 3-D, or in the x-y plane when dims == 2. nullopt with fewer than 3 points or
// when they coincide.
std::optional<Similarity> AlignPoints(const FeaturePointSet& from, const FeaturePointSet& to,
                                      const std::vector<FeaturePointId>& points, int dims);

// The transform into the face's own upright frame (MPEG-4's: x toward the face's left, y up,
// z toward the viewer), built from a neutral face: x along the line from the right to the left
// pupil (3.6 -> 3.5), y from the mouth toward the eyes, z = x * y. The origin is between the
// pupils. For 2-D points the frame may be a reflection of the input (image y points down).
struct FaceFrame {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // rows: x, y, z in input coordinates
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  int dims = 3;
  Vec3 Apply(const Vec3& p) const {
    Eigen::Vector3d q = axes * (ToEigen(p) - origin);
    if (dims == 2) q.z() = 0;
    return FromEigen(q);
  }
  FeaturePointSet Apply(const FeaturePointSet& points) const;
};
// `source` and `what` name the neutral in errors ("x.csv: neutral frame 3 (line 5)").
Result<FaceFrame> FaceFrameOf(const FeaturePointSet& neutral, int dims, const std::string& what,
                              std::vector<std::string>& warnings);

// Turns a face frame so that the neutral's points line up with a reference face (a face model,
// which sits in MPEG-4's neutral frame) as well as a rotation can make them: the model then
// defines "upright", and FAP units measured in the frame are the ones the model's own are.
void AlignFaceFrame(FaceFrame& frame, const FeaturePointSet& neutral, const FeaturePointSet& reference,
                    const std::vector<FeaturePointId>& points);

// Head rotation angles, radians: R = Ry(yaw) * Rx(pitch) * Rz(roll).
struct HeadAngles {
  double yaw = 0, pitch = 0, roll = 0;
};
HeadAngles AnglesOf(const Eigen::Matrix3d& rotation);
Eigen::Matrix3d RotationOf(const HeadAngles& angles);

}  // namespace fba::analysis::detail
