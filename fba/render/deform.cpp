#include "fba/render/deform.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fba::render {
namespace {

double Value(const FapValues& values, int fap) { return values[static_cast<size_t>(fap - 1)]; }

// Angle in radians of a rotation FAP, signed so that positive turns toward the table's
// positive direction (right-handed about the FAP's axis).
double Angle(const FapValues& values, int fap) {
  return Value(values, fap) * FapUnits::kAngleUnit * Fap(fap).sign;
}

void Blend(const std::vector<WeightedVertex>& group, const Mat3& r, Vec3f pivot, std::vector<Vec3f>& p) {
  for (const WeightedVertex& w : group) {
    Vec3f& v = p[w.vertex];
    const Vec3f turned = pivot + r * (v - pivot);
    v = w.weight >= 1.0f ? turned : v + (turned - v) * w.weight;
  }
}

// The jaw angle that lowers the chin by `drop` (FAP 3 is the chin's vertical displacement):
// the chin sits at `chin_distance` from the hinge, `chin_angle` in front of straight down, and
// turning by a lowers it by L (cos(b - a) - cos b). Past the lowest point the arc goes on.
double JawAngle(const JawRig& jaw, double drop) {
  if (drop == 0) return 0;
  const double l = jaw.chin_distance, b = jaw.chin_angle;
  const double c = std::cos(b) + drop / l;
  if (c > 1) return b + (drop - l * (1 - std::cos(b))) / l;
  return b - std::acos(std::max(-1.0, c));
}

}  // namespace

Mat3 RotationYawPitchRoll(double yaw, double pitch, double roll) {
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  const double cr = std::cos(roll), sr = std::sin(roll);
  // Ry * Rx * Rz, written out.
  const double m[3][3] = {
      {cy * cr + sy * sp * sr, -cy * sr + sy * sp * cr, sy * cp},
      {cp * sr, cp * cr, -sp},
      {-sy * cr + cy * sp * sr, sy * sr + cy * sp * cr, cy * cp},
  };
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.m[i][j] = static_cast<float>(m[i][j]);
  return out;
}

void Deformer::Pose(const FapValues& values, std::vector<Vec3f>& out) const {
  const FaceModel& m = model_;
  out = m.positions;
  for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
    const float v = static_cast<float>(Value(values, n));
    if (v == 0.0f) continue;
    for (const VertexInfluence& inf : m.influences[static_cast<size_t>(n - 1)]) out[inf.vertex] += inf.per_unit * v;
  }
  for (int e = 0; e < 2; ++e) {
    if (!m.eyes[e]) continue;
    const EyeRig& eye = *m.eyes[e];
    // The eyeball's first vertex (its front pole) moves only with the thrust FAP, so it tells
    // where the centre went.
    const uint32_t pole = eye.eyeball.front();
    const Vec3f center = eye.center + (out[pole] - m.positions[pole]);
    const double yaw = Angle(values, 23 + e), pitch = Angle(values, 25 + e);
    if (yaw != 0 || pitch != 0) {
      const Mat3 r = RotationYawPitchRoll(yaw, pitch, 0);
      for (uint32_t v : eye.eyeball) out[v] = center + r * (out[v] - center);
    }
    // Lids slide over the ball: a lid vertex never comes closer to the centre than
    // radius + clearance, nor than it was at rest (so the neutral face is left as it is).
    for (uint32_t v : eye.lids) {
      const Vec3f d = out[v] - center;
      const float len = Length(d);
      const float keep = std::min(eye.radius + eye.lid_clearance, Length(m.positions[v] - eye.center));
      if (d.z > 0 && len < keep && len > 0) out[v] = center + d * (keep / len);
    }
  }
  if (m.jaw) {
    const double angle = JawAngle(*m.jaw, Value(values, 3) * m.units.of(Fap(3).unit));
    if (angle != 0) Blend(m.jaw->vertices, RotationYawPitchRoll(0, angle, 0), m.jaw->hinge, out);
  }
  const double yaw = Angle(values, 49), pitch = Angle(values, 48), roll = Angle(values, 50);
  if (yaw != 0 || pitch != 0 || roll != 0) Blend(m.head, RotationYawPitchRoll(yaw, pitch, roll), m.head_pivot, out);
}

std::vector<Vec3f> Deformer::Pose(const FapFrame& frame) const {
  std::vector<Vec3f> out;
  Pose(EffectiveFapValues(frame), out);
  return out;
}

PointDeformer::PointDeformer(const FaceModel& model, const std::vector<uint32_t>& vertices) {
  constexpr uint32_t kAbsent = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> local(model.vertex_count(), kAbsent);
  FaceModel& m = subset_;
  auto keep = [&](uint32_t v) {
    if (local[v] != kAbsent) return;
    local[v] = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back(model.positions[v]);
    m.colors.push_back(model.colors[v]);
    m.parts.push_back(model.parts[v]);
  };
  // A vertex may be asked for twice (two feature points on one vertex): it is posed once.
  for (uint32_t v : vertices) keep(v);
  for (const auto& eye : model.eyes)
    if (eye && !eye->eyeball.empty()) keep(eye->eyeball.front());  // the eye rotation needs its pole
  auto remap_weighted = [&](const std::vector<WeightedVertex>& list) {
    std::vector<WeightedVertex> out;
    for (const WeightedVertex& w : list)
      if (local[w.vertex] != kAbsent) out.push_back({local[w.vertex], w.weight});
    return out;
  };
  auto remap_plain = [&](const std::vector<uint32_t>& list) {
    std::vector<uint32_t> out;
    for (uint32_t v : list)
      if (local[v] != kAbsent) out.push_back(local[v]);
    return out;
  };
  m.name = model.name + " (feature-point subset)";
  m.feature_points = model.feature_points;
  m.units = model.units;
  for (const auto& [id, v] : model.feature_vertices)
    if (local[v] != kAbsent) m.feature_vertices.push_back({id, local[v]});
  for (size_t n = 0; n < model.influences.size(); ++n)
    for (const VertexInfluence& inf : model.influences[n])
      if (local[inf.vertex] != kAbsent) m.influences[n].push_back({local[inf.vertex], inf.per_unit});
  if (model.jaw) {
    m.jaw = *model.jaw;
    m.jaw->vertices = remap_weighted(model.jaw->vertices);
  }
  for (size_t e = 0; e < model.eyes.size(); ++e) {
    if (!model.eyes[e]) continue;
    EyeRig eye = *model.eyes[e];
    eye.eyeball = remap_plain(model.eyes[e]->eyeball);  // keeps the pole first
    eye.lids = remap_plain(model.eyes[e]->lids);
    m.eyes[e] = std::move(eye);
  }
  m.head_pivot = model.head_pivot;
  m.head = remap_weighted(model.head);
  // The caller's order, duplicates included, as a gather list over the posed subset.
  gather_.reserve(vertices.size());
  for (uint32_t v : vertices) gather_.push_back(local[v]);
  rest_.reserve(vertices.size());
  for (uint32_t i : gather_) rest_.push_back(m.positions[i]);
}

void PointDeformer::Pose(const FapValues& values, std::vector<Vec3f>& out) {
  Deformer(subset_).Pose(values, scratch_);
  out.resize(gather_.size());
  for (size_t i = 0; i < gather_.size(); ++i) out[i] = scratch_[gather_[i]];
}

}  // namespace fba::render
