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

// Poses only some vertices of a model (typically its feature points) with exactly the
// arithmetic of Deformer::Pose, so a fit that poses the model thousands of times per second
// sees the very positions a render would. Copyable; keeps its own restricted copy of the rig.
class PointDeformer {
 public:
  // Precondition: every vertex < model.vertex_count().
  PointDeformer(const FaceModel& model, const std::vector<uint32_t>& vertices);

  // out[i] is the posed position of vertices[i] (out is resized to the vertex count).
  // Not const: it reuses a scratch buffer (one PointDeformer per thread).
  void Pose(const FapValues& values, std::vector<Vec3f>& out);
  size_t size() const { return gather_.size(); }
  const std::vector<Vec3f>& rest() const { return rest_; }  // neutral positions, same order

 private:
  FaceModel subset_;              // each vertex asked for once, then eyeball poles the eyes need
  std::vector<uint32_t> gather_;  // caller's index -> subset vertex
  std::vector<Vec3f> rest_;
  std::vector<Vec3f> scratch_;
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
