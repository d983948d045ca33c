// Poses a face model with low-level FAP values: translations from the model's precomputed
// influence lists, then the jaw, eyeball and head rotations (see README "Deformation").
#pragma once

#include <vector>

#include "fba/fap_track.h"
#include "fba/render/face_model.h"
#include "fba/render/face_shapes.h"

namespace fba::render {

class Deformer {
 public:
  // The model must outlive the deformer.
  explicit Deformer(const FaceModel& model) : model_(model) {}

  // Writes one posed position per vertex into `out` (resized as needed).
  void Pose(const FapValues& values, std::vector<Vec3f>& out) const;
  std::vector<Vec3f> Pose(const FapFrame& frame) const;

 private:
  const FaceModel& model_;
};

// Rotation by `pitch` about +x, then `yaw` about +y, then `roll` about +z... composed as
// R = Ry(yaw) * Rx(pitch) * Rz(roll); angles in radians, right-handed.
struct Mat3 {
  float m[3][3];
  Vec3f operator*(Vec3f v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
};
Mat3 RotationYawPitchRoll(double yaw, double pitch, double roll);

}  // namespace fba::render
