#include "fba/body_render/body_mesh.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fba::render {
namespace {

using Eigen::Vector3d;

constexpr ColorF kSkin{0.86f, 0.66f, 0.54f};
constexpr ColorF kShirt{0.34f, 0.47f, 0.68f};
constexpr ColorF kTrousers{0.27f, 0.29f, 0.36f};
constexpr ColorF kShoes{0.20f, 0.16f, 0.13f};
constexpr ColorF kHair{0.22f, 0.15f, 0.10f};

ColorF Warmer(ColorF c) { return {std::min(1.0f, c.r * 1.08f), c.g, c.b * 0.92f}; }

Vec3f ToVec3f(const Vector3d& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())}; }

class Builder {
 public:
  Builder(const body::Humanoid& h, BodyMesh& mesh) : h_(h), mesh_(mesh) {}

  int Joint(const std::string& name) const { return *h_.Find(name); }
  Vector3d Center(const std::string& name) const { return h_.joint(Joint(name)).center; }
  Vector3d Site(const std::string& name) const { return h_.sites()[static_cast<size_t>(*h_.FindSite(name))].rest; }

  // A capsule from a to b carried by `joint`: radius `across` in the direction `side` (made
  // perpendicular to the axis) and `depth` in the third direction; `around` segments round the
  // axis, `rings` rings on each rounded end.
  void Capsule(int joint, Vector3d a, Vector3d b, double across, double depth, ColorF color, Vector3d side = {1, 0, 0},
               int around = 12, int rings = 3) {
    Vector3d axis = b - a;
    const double length = axis.norm();
    axis = length > 1e-9 ? Vector3d(axis / length) : Vector3d(0, 1, 0);
    Vector3d u = side - side.dot(axis) * axis;
    if (u.norm() < 1e-6) u = Vector3d(0, 0, 1) - axis.z() * axis;
    u.normalize();
    const Vector3d v = axis.cross(u);
    const uint32_t base = static_cast<uint32_t>(mesh_.positions.size());
    // Rings from the a end's pole to the b end's pole. Each ring: centre, radius scale along the
    // axis offset, for an ellipsoidal cap of the same radii (the axis half-length of a cap is the
    // mean radius).
    const double cap = 0.5 * (across + depth);
    std::vector<std::pair<double, double>> profile;  // (position along the axis from a, sin of the cap angle)
    for (int r = 0; r <= rings; ++r) {  // a cap: pole (angle pi) to the equator (pi/2)
      const double t = 0.5 * body::kPi * (1.0 - static_cast<double>(r) / rings);
      profile.push_back({-cap * std::sin(t), std::cos(t)});
    }
    for (int r = 0; r <= rings; ++r) {  // b cap: equator to pole
      const double t = 0.5 * body::kPi * static_cast<double>(r) / rings;
      profile.push_back({length + cap * std::sin(t), std::cos(t)});
    }
    for (const auto& [along, scale] : profile) {
      for (int k = 0; k < around; ++k) {
        const double phi = 2 * body::kPi * k / around;
        const double cu = std::cos(phi), sv = std::sin(phi);
        const Vector3d p = a + along * axis + scale * (across * cu * u + depth * sv * v);
        // Normal: the gradient of the implicit surface (an ellipsoid on the ends, an elliptic
        // cylinder between them).
        const double beyond = along < 0 ? along : (along > length ? along - length : 0.0);
        const Vector3d n = (scale * cu / across) * u + (scale * sv / depth) * v + (beyond / (cap * cap)) * axis;
        Add(p, n.normalized(), color, joint);
      }
    }
    const int n_rings = static_cast<int>(profile.size());
    for (int r = 0; r + 1 < n_rings; ++r)
      for (int k = 0; k < around; ++k) {
        const uint32_t i0 = base + static_cast<uint32_t>(r * around + k);
        const uint32_t i1 = base + static_cast<uint32_t>(r * around + (k + 1) % around);
        const uint32_t j0 = i0 + static_cast<uint32_t>(around), j1 = i1 + static_cast<uint32_t>(around);
        // u, v, axis is right-handed, so (i0, i1, j1) runs counter-clockwise seen from outside.
        Triangle(i0, i1, j1);
        Triangle(i0, j1, j0);
      }
  }

  void MarkHeadFrom(size_t first_triangle) {
    for (size_t t = first_triangle; t < mesh_.triangles.size(); ++t) mesh_.head_triangles.push_back(static_cast<uint32_t>(t));
  }
  size_t triangle_count() const { return mesh_.triangles.size(); }

 private:
  void Add(const Vector3d& p, const Vector3d& n, ColorF c, int joint) {
    mesh_.positions.push_back(ToVec3f(p));
    mesh_.normals.push_back(ToVec3f(n));
    mesh_.colors.push_back(c);
    mesh_.joints.push_back(static_cast<uint16_t>(joint));
  }
  void Triangle(uint32_t a, uint32_t b, uint32_t c) {
    // Degenerate (pole) triangles are harmless: the rasterizer drops zero-area ones.
    mesh_.triangles.push_back({a, b, c});
  }

  const body::Humanoid& h_;
  BodyMesh& mesh_;
};

}  // namespace

BodyMesh DefaultBodyMesh(const body::Humanoid& h) {
  BodyMesh mesh;
  Builder b(h, mesh);
  const Vector3d front(0, 0, 1), lateral(1, 0, 0);
  // Pelvis (across the hips) and the trunk: one short capsule per vertebra, in front of the
  // spine, so the trunk bends where the spine does.
  b.Capsule(b.Joint("sacroiliac"), {-0.075, 0.955, -0.005}, {0.075, 0.955, -0.005}, 0.085, 0.105, kTrousers, {0, 1, 0});
  const char* lumbar[] = {"vl5", "vl4", "vl3", "vl2", "vl1", "vt12"};
  for (int i = 0; i + 1 < 6; ++i)
    b.Capsule(b.Joint(lumbar[i]), b.Center(lumbar[i]) + Vector3d(0, 0, 0.075), b.Center(lumbar[i + 1]) + Vector3d(0, 0, 0.075),
              0.135, 0.095, i < 1 ? kTrousers : kShirt, lateral, 12, 2);
  for (int t = 12; t > 1; --t) {
    const std::string a = "vt" + std::to_string(t), c = "vt" + std::to_string(t - 1);
    const double widen = 0.135 + 0.03 * (12 - t) / 11.0;
    b.Capsule(b.Joint(a), b.Center(a) + Vector3d(0, 0, 0.085), b.Center(c) + Vector3d(0, 0, 0.085), widen, 0.105, kShirt, lateral, 12, 2);
  }
  for (int c = 7; c > 1; --c) {
    const std::string a = "vc" + std::to_string(c), n = "vc" + std::to_string(c - 1);
    b.Capsule(b.Joint(a), b.Center(a) + Vector3d(0, 0, 0.03), b.Center(n) + Vector3d(0, 0, 0.03), 0.052, 0.05,
              c == 7 ? kShirt : kSkin, lateral, 10, 2);
  }
  b.Capsule(b.Joint("vc1"), b.Center("vc1") + Vector3d(0, 0, 0.03), b.Center("skullbase") + Vector3d(0, 0, 0.03), 0.05, 0.048,
            kSkin, lateral, 10, 2);
  // The head: skull, hair cap and a nose, so that one can see where it faces.
  const size_t head_first = b.triangle_count();
  const int skull = b.Joint("skullbase");
  b.Capsule(skull, {0, 1.675, 0.025}, {0, 1.715, 0.025}, 0.078, 0.098, kSkin, lateral);
  b.Capsule(skull, {0, 1.71, 0.005}, {0, 1.725, 0.005}, 0.08, 0.094, kHair, lateral);
  b.Capsule(skull, {0, 1.695, 0.115}, {0, 1.668, 0.128}, 0.013, 0.011, kSkin, lateral, 8, 2);
  b.MarkHeadFrom(head_first);

  for (char side : {'l', 'r'}) {
    const std::string s(1, side);
    const double sign = side == 'l' ? 1 : -1;
    auto tint = [&](ColorF c) { return side == 'l' ? Warmer(c) : c; };
    // Leg: thigh, shin, hindfoot, midfoot, toes.
    b.Capsule(b.Joint(s + "_hip"), b.Center(s + "_hip"), b.Center(s + "_knee"), 0.072, 0.078, tint(kTrousers), lateral);
    b.Capsule(b.Joint(s + "_knee"), b.Center(s + "_knee"), b.Center(s + "_ankle"), 0.052, 0.056, tint(kTrousers), lateral);
    b.Capsule(b.Joint(s + "_subtalar"), b.Site(s + "_heel") + Vector3d(0, 0.035, 0.015), b.Center(s + "_midtarsal") + Vector3d(0, 0.005, 0),
              0.042, 0.038, kShoes, lateral, 10, 2);
    b.Capsule(b.Joint(s + "_midtarsal"), b.Center(s + "_midtarsal") + Vector3d(0, 0.005, 0), b.Center(s + "_metatarsal") + Vector3d(0, 0.008, 0),
              0.045, 0.03, kShoes, lateral, 10, 2);
    b.Capsule(b.Joint(s + "_metatarsal"), b.Center(s + "_metatarsal") + Vector3d(0, 0.008, 0), b.Site(s + "_toe_tip") + Vector3d(0, 0.008, -0.02),
              0.043, 0.022, kShoes, lateral, 10, 2);
    // Shoulder girdle, arm, hand, fingers.
    b.Capsule(b.Joint(s + "_sternoclavicular"), b.Center(s + "_sternoclavicular"), b.Center(s + "_acromioclavicular"), 0.03, 0.03,
              tint(kShirt), {0, 1, 0}, 10, 2);
    b.Capsule(b.Joint(s + "_acromioclavicular"), b.Center(s + "_acromioclavicular"), b.Center(s + "_shoulder"), 0.05, 0.05,
              tint(kShirt), {0, 1, 0}, 10, 2);
    b.Capsule(b.Joint(s + "_shoulder"), b.Center(s + "_shoulder"), b.Center(s + "_elbow"), 0.048, 0.05, tint(kShirt), lateral);
    b.Capsule(b.Joint(s + "_elbow"), b.Center(s + "_elbow"), b.Center(s + "_wrist"), 0.038, 0.04, tint(kShirt), lateral);
    const Vector3d knuckles = 0.5 * (b.Center(s + "_index1") + b.Center(s + "_pinky1"));
    b.Capsule(b.Joint(s + "_wrist"), b.Center(s + "_wrist") + Vector3d(0, -0.01, 0), knuckles, 0.015, 0.036, kSkin, {sign, 0, 0}, 10, 2);
    for (const char* finger : {"index", "middle", "ring", "pinky"})
      for (int k = 1; k <= 3; ++k) {
        const std::string a = s + "_" + finger + std::to_string(k);
        const Vector3d end = k < 3 ? b.Center(s + "_" + finger + std::to_string(k + 1)) : b.Site(s + "_" + finger + "_tip");
        b.Capsule(b.Joint(a), b.Center(a), end, 0.0085, 0.0085, kSkin, lateral, 6, 1);
      }
    for (int k = 1; k <= 3; ++k) {
      const std::string a = s + "_thumb" + std::to_string(k);
      const Vector3d end = k < 3 ? b.Center(s + "_thumb" + std::to_string(k + 1)) : b.Site(s + "_thumb_tip");
      b.Capsule(b.Joint(a), b.Center(a), end, k == 1 ? 0.013 : 0.0095, k == 1 ? 0.013 : 0.0095, kSkin, lateral, 6, 1);
    }
  }
  return mesh;
}

void PoseBodyMesh(const BodyMesh& mesh, const body::Humanoid& h, const body::BodyPose& pose, std::vector<Vec3f>& positions,
                  std::vector<Vec3f>& normals) {
  const size_t n = mesh.positions.size();
  positions.resize(n);
  normals.resize(n);
  // Per joint: the rigid map rest -> posed as a float 3x3 and offset.
  struct Rigid {
    float m[3][3];
    Vec3f t;
  };
  std::vector<Rigid> rigid(static_cast<size_t>(h.size()));
  for (int k = 0; k < h.size(); ++k) {
    const Eigen::Matrix3d& R = pose.orientation[static_cast<size_t>(k)];
    const Eigen::Vector3d t = pose.position[static_cast<size_t>(k)] - R * h.joint(k).center;
    Rigid& r = rigid[static_cast<size_t>(k)];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = static_cast<float>(R(i, j));
    r.t = ToVec3f(t);
  }
  for (size_t i = 0; i < n; ++i) {
    const Rigid& r = rigid[mesh.joints[i]];
    const Vec3f p = mesh.positions[i], q = mesh.normals[i];
    positions[i] = {r.m[0][0] * p.x + r.m[0][1] * p.y + r.m[0][2] * p.z + r.t.x, r.m[1][0] * p.x + r.m[1][1] * p.y + r.m[1][2] * p.z + r.t.y,
                    r.m[2][0] * p.x + r.m[2][1] * p.y + r.m[2][2] * p.z + r.t.z};
    normals[i] = {r.m[0][0] * q.x + r.m[0][1] * q.y + r.m[0][2] * q.z, r.m[1][0] * q.x + r.m[1][1] * q.y + r.m[1][2] * q.z,
                  r.m[2][0] * q.x + r.m[2][1] * q.y + r.m[2][2] * q.z};
  }
}

}  // namespace fba::render
