// The humanoid's drawn body: shaded capsules (cylinders with rounded ends, elliptical cross
// sections) per segment, each carried rigidly by one joint. Built once in the rest pose with
// analytic normals; posing it is one rotation per vertex.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "fba/body/humanoid.h"
#include "fba/body/pose.h"
#include "fba/render/face_model.h"

namespace fba::render {

struct BodyMesh {
  std::vector<Vec3f> positions;   // rest pose, metres, humanoid frame
  std::vector<Vec3f> normals;     // unit, rest pose
  std::vector<ColorF> colors;
  std::vector<uint16_t> joints;   // the joint that carries each vertex
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise from outside
  std::vector<uint32_t> head_triangles;            // indices into `triangles` of the head (hidden under a face)
};

// The default body: clothes, skin, shoes; the left side a shade warmer than the right so that a
// viewer can tell them apart.
BodyMesh DefaultBodyMesh(const body::Humanoid& humanoid);

// Posed vertex positions and normals (out resized as needed).
void PoseBodyMesh(const BodyMesh& mesh, const body::Humanoid& humanoid, const body::BodyPose& pose,
                  std::vector<Vec3f>& positions, std::vector<Vec3f>& normals);

}  // namespace fba::render
