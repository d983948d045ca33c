// The default face's parts besides the skin: eyeballs (sclera, iris, pupil), the mouth cavity
// seen through parted lips, upper and lower teeth, tongue, ears and neck.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "fba/render/default_face_internal.h"

namespace fba::render::detail {
namespace {

constexpr double kPi = std::numbers::pi;

constexpr ColorF kSclera{0.94f, 0.92f, 0.89f};
constexpr ColorF kIrisInner{0.42f, 0.55f, 0.62f};
constexpr ColorF kIrisOuter{0.20f, 0.30f, 0.38f};
constexpr ColorF kPupil{0.03f, 0.03f, 0.04f};
constexpr ColorF kMouthRim{0.45f, 0.13f, 0.14f};
constexpr ColorF kMouthBack{0.12f, 0.03f, 0.04f};
constexpr ColorF kTeeth{0.93f, 0.91f, 0.84f};
constexpr ColorF kTongue{0.78f, 0.37f, 0.40f};
constexpr ColorF kEar{0.86f, 0.62f, 0.52f};
constexpr ColorF kConcha{0.62f, 0.40f, 0.34f};
constexpr ColorF kNeck{0.80f, 0.58f, 0.47f};

float F(double v) { return static_cast<float>(v); }

ColorF Lerp(ColorF a, ColorF b, double k) {
  const float f = F(std::clamp(k, 0.0, 1.0));
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

// Rings of vertices around an axis, closed by a vertex at each end. `ring_point(k, j)` gives
// ring k's vertex j. The winding is fixed once, from a triangle at the middle ring, so that its
// normal points away from `inside`; hollows sculpted into the surface keep it.
template <typename RingPoint, typename Colour>
std::vector<uint32_t> AddClosedRings(MeshBuilder& mesh, int rings, int segments, Vec3f pole0, Vec3f pole1,
                                     RingPoint ring_point, Colour colour, Part part, Vec3f inside) {
  std::vector<uint32_t> ids;
  ids.push_back(mesh.AddVertex(pole0, colour(pole0, -1), part));
  for (int k = 0; k < rings; ++k)
    for (int j = 0; j < segments; ++j) {
      const Vec3f p = ring_point(k, j);
      ids.push_back(mesh.AddVertex(p, colour(p, k), part));
    }
  ids.push_back(mesh.AddVertex(pole1, colour(pole1, rings), part));
  auto at = [&](int k, int j) { return ids[static_cast<size_t>(1 + k * segments + (j % segments))]; };
  const auto& p = mesh.model().positions;
  const int mid = std::max(0, rings / 2 - 1);
  const uint32_t ra = at(mid, 0), rb = at(mid + 1, 0), rc = at(mid + 1, 1);
  const Vec3f n = Cross(p[rb] - p[ra], p[rc] - p[ra]);
  const bool flip = Dot(n, (p[ra] + p[rb] + p[rc]) * (1.0f / 3.0f) - inside) < 0;
  auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
    if (flip) mesh.AddTriangle(a, c, b);
    else mesh.AddTriangle(a, b, c);
  };
  for (int j = 0; j < segments; ++j) {
    add(ids.front(), at(0, j), at(0, j + 1));
    for (int k = 0; k + 1 < rings; ++k) {
      add(at(k, j), at(k + 1, j), at(k + 1, j + 1));
      add(at(k, j), at(k + 1, j + 1), at(k, j + 1));
    }
    add(at(rings - 1, j), ids.back(), at(rings - 1, j + 1));
  }
  return ids;
}

std::vector<uint32_t> AddEyeball(MeshBuilder& mesh, Vec3f c, double r, Part part) {
  // Polar angles from the front pole; pairs of close rings make crisp pupil and iris edges.
  static constexpr double kRings[] = {0.09, 0.165, 0.185, 0.33, 0.47, 0.50, 0.75, 1.05, 1.40, 1.80, 2.30, 2.80};
  constexpr int kRingCount = static_cast<int>(std::size(kRings));
  constexpr int kSegments = 20;
  auto point = [&](int k, int j) {
    const double a = kRings[k], phi = 2 * kPi * j / kSegments;
    return Vec3f{F(c.x + r * std::sin(a) * std::cos(phi)), F(c.y + r * std::sin(a) * std::sin(phi)),
                 F(c.z + r * std::cos(a))};
  };
  auto colour = [&](Vec3f p, int k) {
    if (k < 0) return kPupil;
    if (k >= kRingCount) return kSclera;
    const double a = kRings[k];
    (void)p;
    if (a < 0.17) return kPupil;
    if (a < 0.48) return Lerp(kIrisInner, kIrisOuter, (a - 0.185) / (0.47 - 0.185));
    return kSclera;
  };
  return AddClosedRings(mesh, kRingCount, kSegments, Vec3f{c.x, c.y, F(c.z + r)}, Vec3f{c.x, c.y, F(c.z - r)},
                        point, colour, part, c);
}

// A bowl behind the lips whose inside faces the viewer: what an open mouth shows.
std::vector<uint32_t> AddMouthCavity(MeshBuilder& mesh, Vec3f mouth) {
  constexpr int kSegments = 28, kRings = 6;
  constexpr double kHalfWidth = 0.29, kUp = 0.13, kDown = 0.21, kDepth = 0.40;
  std::vector<uint32_t> ids;
  std::vector<double> rim_z(kSegments);
  for (int j = 0; j < kSegments; ++j) {
    const double phi = 2 * kPi * j / kSegments;
    const double x = kHalfWidth * std::cos(phi), y = mouth.y + (std::sin(phi) > 0 ? kUp : kDown) * std::sin(phi);
    rim_z[static_cast<size_t>(j)] = SkinPointAt(x, y).z - 0.045;
  }
  for (int k = 0; k < kRings; ++k) {
    const double f = static_cast<double>(k) / kRings;
    const double scale = 1 - 0.5 * f * f;
    for (int j = 0; j < kSegments; ++j) {
      const double phi = 2 * kPi * j / kSegments;
      const double x = kHalfWidth * scale * std::cos(phi);
      const double y = mouth.y - 0.03 * f + (std::sin(phi) > 0 ? kUp : kDown) * scale * std::sin(phi);
      const double z = rim_z[static_cast<size_t>(j)] * (1 - f) + (mouth.z - kDepth) * f;
      ids.push_back(mesh.AddVertex({F(x), F(y), F(z)}, Lerp(kMouthRim, kMouthBack, f * 1.6), Part::kMouthInterior));
    }
  }
  ids.push_back(mesh.AddVertex({0, F(mouth.y - 0.03), F(mouth.z - kDepth - 0.02)}, kMouthBack, Part::kMouthInterior));
  auto at = [&](int k, int j) { return ids[static_cast<size_t>(k * kSegments + (j % kSegments))]; };
  for (int k = 0; k < kRings; ++k)
    for (int j = 0; j < kSegments; ++j) {
      if (k + 1 < kRings) {
        mesh.AddQuad(at(k, j), at(k, j + 1), at(k + 1, j + 1), at(k + 1, j));
      } else {
        mesh.AddTriangle(at(k, j), at(k, j + 1), ids.back());
      }
    }
  return ids;
}

// A curved strip of teeth following the dental arch; its front faces the viewer.
std::vector<uint32_t> AddTeeth(MeshBuilder& mesh, Vec3f mouth, bool upper) {
  constexpr int kColumns = 14;
  const double half_width = upper ? 0.20 : 0.185, depth = upper ? 0.032 : 0.045;
  const double y0 = upper ? mouth.y + 0.004 : mouth.y - 0.058, y1 = upper ? mouth.y + 0.066 : mouth.y - 0.004;
  std::vector<uint32_t> ids;
  for (int row = 0; row < 2; ++row)
    for (int i = 0; i <= kColumns; ++i) {
      const double phi = -0.95 + 1.9 * i / kColumns;
      const double x = half_width * std::sin(phi), z = mouth.z - depth - 0.16 * (1 - std::cos(phi));
      ids.push_back(mesh.AddVertex({F(x), F(row == 0 ? y0 : y1), F(z)}, kTeeth,
                                   upper ? Part::kUpperTeeth : Part::kLowerTeeth));
    }
  for (int i = 0; i < kColumns; ++i) {
    const uint32_t b0 = ids[static_cast<size_t>(i)], b1 = ids[static_cast<size_t>(i + 1)];
    const uint32_t t0 = ids[static_cast<size_t>(kColumns + 1 + i)], t1 = ids[static_cast<size_t>(kColumns + 2 + i)];
    mesh.AddQuad(b0, b1, t1, t0);
  }
  return ids;
}

}  // namespace

uint32_t MeshBuilder::AddVertex(Vec3f p, ColorF c, Part part) {
  model_.positions.push_back(p);
  model_.colors.push_back(c);
  model_.parts.push_back(part);
  return static_cast<uint32_t>(model_.positions.size() - 1);
}

void MeshBuilder::AddTriangle(uint32_t a, uint32_t b, uint32_t c) { model_.triangles.push_back({a, b, c}); }

void MeshBuilder::AddQuad(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  AddTriangle(a, b, c);
  AddTriangle(a, c, d);
}

PartVertices BuildParts(MeshBuilder& mesh, const HeadGrid&) {
  const FaceLayout& L = Layout();
  PartVertices parts;
  for (int e = 0; e < 2; ++e) {
    parts.eye_center[e] = EyeballCenter(e);
    parts.eyeball[e] = AddEyeball(mesh, parts.eye_center[e], L.eye_radius, e == 0 ? Part::kLeftEyeball : Part::kRightEyeball);
    parts.pupil_center[e] = parts.eyeball[e].front();
  }

  const Vec3f mouth = SkinSurface(0, L.mouth_t);
  parts.mouth_interior = AddMouthCavity(mesh, mouth);
  parts.upper_teeth = AddTeeth(mesh, mouth, true);
  parts.lower_teeth = AddTeeth(mesh, mouth, false);

  // Tongue: a dome on the floor of the mouth, tip forward.
  {
    const Vec3f c{0, F(mouth.y - 0.10), F(mouth.z - 0.19)};
    constexpr double kRx = 0.14, kRy = 0.05, kRz = 0.15;
    constexpr int kRings = 5, kSegments = 16;
    auto point = [&](int k, int j) {
      const double th = 0.5 * kPi * (k + 1) / kRings, phi = 2 * kPi * j / kSegments;
      return Vec3f{F(c.x + kRx * std::sin(th) * std::cos(phi)), F(c.y + kRy * std::cos(th)),
                   F(c.z + kRz * std::sin(th) * std::sin(phi))};
    };
    auto colour = [&](Vec3f, int) { return kTongue; };
    parts.tongue = AddClosedRings(mesh, kRings, kSegments, {c.x, F(c.y + kRy), c.z}, {c.x, F(c.y - 0.01), c.z}, point,
                                  colour, Part::kTongue, {c.x, F(c.y - 0.02), c.z});
    auto ring = [&](int j) { return parts.tongue[static_cast<size_t>(1 + (kRings - 1) * kSegments + j)]; };
    parts.tongue_top = parts.tongue.front();
    parts.tongue_left = ring(0);
    parts.tongue_tip = ring(kSegments / 4);
    parts.tongue_right = ring(kSegments / 2);
  }

  // Ears: cupped, tilted ellipsoids on the sides of the head.
  for (int e = 0; e < 2; ++e) {
    const double side = e == 0 ? 1 : -1;
    const Vec3f head_side = SkinSurface(kPi / 2, -0.094);
    const Vec3f c{F(side * (head_side.x + 0.01)), -0.08f, -0.07f};
    constexpr double kRx = 0.045, kRy = 0.25, kRz = 0.145, kTilt = -0.22, kTurn = 0.35;
    constexpr int kRings = 9, kSegments = 18;
    auto local_to_world = [&](double lx, double ly, double lz) {
      // Turn the ear's outer face forward, then tilt its top backward.
      const double ct = std::cos(kTurn), st = std::sin(kTurn);
      const double x1 = lx * ct - lz * st, z1 = lx * st + lz * ct;
      const double y2 = ly * std::cos(kTilt) - z1 * std::sin(kTilt), z2 = ly * std::sin(kTilt) + z1 * std::cos(kTilt);
      return Vec3f{F(c.x + side * x1), F(c.y + y2), F(c.z + z2)};
    };
    auto local = [&](int k, int j, double* cup) {
      const double a = kPi * (k + 1) / (kRings + 1), phi = 2 * kPi * j / kSegments;
      double lx = kRx * std::cos(a);
      const double ly = kRy * std::sin(a) * std::sin(phi), lz = kRz * std::sin(a) * std::cos(phi);
      // The outer face is hollowed into a bowl (the concha); the rim stays.
      const double hollow = lx > 0 ? Bump(std::hypot(ly / (0.75 * kRy), lz / (0.75 * kRz))) : 0;
      lx -= 0.07 * hollow;
      *cup = hollow;
      return local_to_world(lx, ly, lz);
    };
    auto point = [&](int k, int j) {
      double cup;
      return local(k, j, &cup);
    };
    auto colour = [&](Vec3f p, int k) {
      if (k < 0 || k >= kRings) return kEar;
      // Recover the hollow depth from the ring: the outer rings are the bowl.
      (void)p;
      return k < kRings / 2 ? Lerp(kEar, kConcha, 0.6 * (1 - static_cast<double>(k) / (kRings / 2))) : kEar;
    };
    parts.ear[e] = AddClosedRings(mesh, kRings, kSegments, local_to_world(kRx - 0.07, 0, 0), local_to_world(-kRx, 0, 0),
                                  point, colour, e == 0 ? Part::kLeftEar : Part::kRightEar, c);
    const auto& pos = mesh.model().positions;
    auto pick = [&](auto better) {
      uint32_t best = parts.ear[e].front();
      for (uint32_t v : parts.ear[e])
        if (better(pos[v], pos[best])) best = v;
      return best;
    };
    parts.ear_top[e] = pick([](Vec3f a, Vec3f b) { return a.y > b.y; });
    parts.ear_back[e] = pick([](Vec3f a, Vec3f b) { return a.z < b.z; });
    parts.ear_lobe[e] = pick([](Vec3f a, Vec3f b) { return a.y < b.y; });
  }

  // Neck: an elliptic cylinder from inside the head down to a closed base.
  {
    static constexpr double kRingY[] = {-0.45, -0.75, -1.0, -1.2, -1.4, -1.55};
    constexpr int kRings = static_cast<int>(std::size(kRingY)), kSegments = 24;
    constexpr double kRx = 0.40, kRz = 0.36, kZ = -0.12;
    auto point = [&](int k, int j) {
      const double phi = 2 * kPi * j / kSegments;
      return Vec3f{F(kRx * std::sin(phi)), F(kRingY[k]), F(kZ + kRz * std::cos(phi))};
    };
    auto colour = [&](Vec3f, int) { return kNeck; };
    parts.neck = AddClosedRings(mesh, kRings, kSegments, {0, F(kRingY[0] + 0.05), F(kZ)}, {0, F(kRingY[kRings - 1]), F(kZ)},
                                point, colour, Part::kNeck, {0, -1.0f, F(kZ)});
    parts.neck_top_y = F(kRingY[0]);
    parts.neck_bottom_y = F(kRingY[kRings - 1]);
    parts.neck_top_center = {0, F(kRingY[0]), F(kZ)};
  }
  parts.jaw_hinge = {0, -0.12f, -0.14f};
  return parts;
}

}  // namespace fba::render::detail
