// A face model the rasterizer can animate: a triangle mesh with per-vertex colour, the MPEG-4
// feature points of its neutral pose, its FAP units, and for every low-level FAP the precomputed
// list of vertices it moves (the "rig"). Two models exist: the embedded default face
// (DefaultFace, generated in code) and Candide-3 read from a .wfm file (LoadCandide3).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fba/fap_table.h"
#include "fba/fapu.h"
#include "fba/status.h"

namespace fba::render {

struct Vec3f {
  float x = 0, y = 0, z = 0;
  constexpr Vec3f operator+(Vec3f o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3f operator-(Vec3f o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3f operator*(float k) const { return {x * k, y * k, z * k}; }
  Vec3f& operator+=(Vec3f o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  bool operator==(const Vec3f&) const = default;
};
inline float Dot(Vec3f a, Vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3f Cross(Vec3f a, Vec3f b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float Length(Vec3f a) { return std::sqrt(Dot(a, a)); }

// Linear colour components in 0..1 (the renderer lights and clamps them).
struct ColorF {
  float r = 0, g = 0, b = 0;
};

// What a vertex belongs to. Used for colouring, for the side-limited rig and by tests.
enum class Part : uint8_t {
  kSkin,
  kLeftEyeball,
  kRightEyeball,
  kEyeSocket,
  kMouthInterior,
  kUpperTeeth,
  kLowerTeeth,
  kTongue,
  kLeftEar,
  kRightEar,
  kNeck,
};

// One low-level FAP's effect on one vertex: its displacement, in model units, per unit of FAP
// value (the FAPU is already folded in).
struct VertexInfluence {
  uint32_t vertex = 0;
  Vec3f per_unit;
};

struct WeightedVertex {
  uint32_t vertex = 0;
  float weight = 1;  // 0..1; blended linearly between rest and the rotated position
};

// FAP 3 (open_jaw) as a rotation of the jaw about a hinge axis parallel to x. MPEG-4 defines
// FAP 3 as the chin's vertical displacement, so the angle is the one that lowers feature point
// 2.1 by value * MNS.
struct JawRig {
  Vec3f hinge;
  float chin_distance = 1;  // hinge to feature point 2.1
  float chin_angle = 0;     // of the hinge-to-chin arm, radians in front of straight down
  std::vector<WeightedVertex> vertices;
};

// An eyeball that FAPs 23..26 rotate about its centre, with the lid vertices that must stay
// outside it when the lids close over it.
struct EyeRig {
  Vec3f center;
  float radius = 0;
  std::vector<uint32_t> eyeball;
  std::vector<uint32_t> lids;
  float lid_clearance = 0;  // lids stay at least radius + clearance from the centre
};

struct FaceModel {
  std::string name;
  std::vector<Vec3f> positions;                   // neutral pose
  std::vector<ColorF> colors;                     // one per vertex
  std::vector<Part> parts;                        // one per vertex
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise seen from outside

  // Feature points of the neutral face. Those that sit on a vertex are also listed with it, so
  // tests and metrics can follow them through a deformation.
  FeaturePointSet feature_points;
  std::vector<std::pair<FeaturePointId, uint32_t>> feature_vertices;
  FapUnits units;

  // Translation rig: per FAP number n at [n - 1].
  std::array<std::vector<VertexInfluence>, kNumFaps> influences;
  std::optional<JawRig> jaw;         // absent: FAP 3 works through `influences`
  std::array<std::optional<EyeRig>, 2> eyes;  // [0] the face's left eye, [1] its right
  Vec3f head_pivot;                  // head pitch/yaw/roll turn about this point (7.1)
  std::vector<WeightedVertex> head;  // vertices the head rotation moves

  size_t vertex_count() const { return positions.size(); }
  std::optional<uint32_t> feature_vertex(FeaturePointId id) const {
    for (const auto& [fp, v] : feature_vertices)
      if (fp == id) return v;
    return std::nullopt;
  }
};

// Consistency checks any model must pass before it is rendered: array sizes, indices in range,
// the FAPU feature points present and the units positive.
Status ValidateModel(const FaceModel& model);

// The embedded default face: a closed, procedurally sculpted head with eyes, lids, brows, nose,
// lips, mouth cavity, teeth, tongue, jaw, cheeks and ears, carrying every feature point the
// low-level FAPs move. Generated once per process and copied.
FaceModel DefaultFace();

// Candide-3 (.wfm) with its FAP animation units. `source_name` names the text in errors.
Result<FaceModel> ParseCandide3(std::string_view text, const std::string& source_name);
Result<FaceModel> LoadCandide3(const std::string& path);

// A model by command-line name: "default", or a path to a .wfm file.
Result<FaceModel> LoadModel(const std::string& name_or_path);

}  // namespace fba::render
