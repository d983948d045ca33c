// The default face's shape as functions: the lofted head (profiles by latitude), the sculpted
// features added to it, and the outlines of lids, lips and brows in grid parameters.
// All numbers are the project's own design (model units: pupils about 0.61 apart).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>

#include "fba/render/default_face_internal.h"

namespace fba::render::detail {
namespace {

constexpr double kPi = std::numbers::pi;

struct Knot {
  double x, y;
};

// Monotone cubic (Fritsch-Carlson) through the knots; clamped outside them.
double Curve(std::span<const Knot> k, double x) {
  if (x <= k.front().x) return k.front().y;
  if (x >= k.back().x) return k.back().y;
  size_t i = 0;
  while (k[i + 1].x < x) ++i;
  auto slope = [&](size_t j) { return (k[j + 1].y - k[j].y) / (k[j + 1].x - k[j].x); };
  auto tangent = [&](size_t j) {
    if (j == 0) return slope(0);
    if (j + 1 == k.size()) return slope(j - 1);
    const double a = slope(j - 1), b = slope(j);
    if (a * b <= 0) return 0.0;
    return 2 * a * b / (a + b);
  };
  const double h = k[i + 1].x - k[i].x, u = (x - k[i].x) / h;
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
  const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
  return h00 * k[i].y + h10 * h * tangent(i) + h01 * k[i + 1].y + h11 * h * tangent(i + 1);
}

// Head profiles by latitude t, before the cos(t) of the loft: half-width, front depth, back
// depth, height.
constexpr std::array<Knot, 12> kWidth = {{{-1.571, 0.30}, {-1.30, 0.62}, {-1.10, 0.76}, {-0.94, 0.81},
                                          {-0.75, 0.83}, {-0.57, 0.80}, {-0.36, 0.79}, {0.09, 0.785},
                                          {0.45, 0.83}, {0.80, 0.90}, {1.10, 0.93}, {1.571, 0.94}}};
constexpr std::array<Knot, 13> kFront = {{{-1.571, 1.00}, {-1.30, 1.12}, {-1.10, 1.30}, {-0.94, 1.30},
                                          {-0.75, 1.10}, {-0.57, 0.95}, {-0.36, 0.91}, {0.09, 0.87},
                                          {0.30, 0.885}, {0.45, 0.90}, {0.80, 0.89}, {1.10, 0.82},
                                          {1.571, 0.78}}};
constexpr std::array<Knot, 8> kBack = {{{-1.571, 0.60}, {-1.10, 0.56}, {-0.60, 0.70}, {-0.20, 0.88},
                                        {0.20, 0.97}, {0.60, 1.00}, {1.00, 0.96}, {1.571, 0.92}}};
constexpr std::array<Knot, 3> kHeight = {{{-1.571, 1.05}, {0.0, 1.07}, {1.571, 1.12}}};

// Nose: protrusion and half-width by height y.
constexpr std::array<Knot, 10> kNoseOut = {{{-0.378, 0.0}, {-0.352, 0.07}, {-0.328, 0.165}, {-0.300, 0.205},
                                            {-0.270, 0.20}, {-0.200, 0.15}, {-0.050, 0.075}, {0.080, 0.035},
                                            {0.160, 0.0}, {0.2, 0.0}}};
constexpr std::array<Knot, 6> kNoseWidth = {{{-0.378, 0.10}, {-0.330, 0.10}, {-0.270, 0.085}, {-0.150, 0.06},
                                             {0.050, 0.055}, {0.160, 0.07}}};

Vec3f BaseSurface(double s, double t) {
  const double ct = std::cos(t);
  const double x_half = Curve(kWidth, t) * ct;
  const double front = Curve(kFront, t) * ct, back = Curve(kBack, t) * ct;
  const double cs = std::cos(s);
  const double depth = back + (front - back) * SmoothStep(-0.35, 0.35, cs);
  return {static_cast<float>(x_half * std::sin(s)), static_cast<float>(Curve(kHeight, t) * std::sin(t)),
          static_cast<float>(depth * cs)};
}

double Blob(double dx, double dy, double rx, double ry) { return Bump(std::hypot(dx / rx, dy / ry)); }

double SmoothMax(double a, double b, double k) {
  const double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return a + (b - a) * h + k * h * (1 - h) * 0.5;
}

}  // namespace

const FaceLayout& Layout() {
  static const FaceLayout layout;
  return layout;
}

double SmoothStep(double a, double b, double x) {
  double u = (x - a) / (b - a);
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

double Bump(double u) { return std::fabs(u) >= 1 ? 0.0 : 0.5 * (1 + std::cos(kPi * u)); }

double LidTopOffset(double a) {
  const FaceLayout& L = Layout();
  const double u = (a - L.eye_s_inner) / (L.eye_s_outer - L.eye_s_inner);
  if (u <= 0 || u >= 1) return 0;
  return L.lid_top * std::pow(std::sin(kPi * std::pow(u, 0.85)), 0.75);
}

double LidBottomOffset(double a) {
  const FaceLayout& L = Layout();
  const double u = (a - L.eye_s_inner) / (L.eye_s_outer - L.eye_s_inner);
  if (u <= 0 || u >= 1) return 0;
  return L.lid_bottom * std::pow(std::sin(kPi * std::pow(u, 1.2)), 0.8);
}

double UpperLipHeight(double s) {
  const FaceLayout& L = Layout();
  const double u = (s + L.mouth_s) / (2 * L.mouth_s);
  if (u <= 0 || u >= 1) return 0;
  const double d = std::fabs(u - 0.5);
  const double bow = 1 + 0.12 * Bump((d - 0.10) / 0.08) - 0.10 * Bump(d / 0.05);
  return L.lip_top * std::pow(std::sin(kPi * u), 0.5) * bow;
}

double LowerLipHeight(double s) {
  const FaceLayout& L = Layout();
  const double u = (s + L.mouth_s) / (2 * L.mouth_s);
  if (u <= 0 || u >= 1) return 0;
  return L.lip_bottom * std::pow(std::sin(kPi * u), 0.6);
}

double BrowCenterT(double a) {
  const FaceLayout& L = Layout();
  const double u = std::clamp((a - L.brow_s_inner) / (L.brow_s_outer - L.brow_s_inner), 0.0, 1.0);
  return 0.262 + 0.045 * std::sin(kPi * std::pow(u, 0.8)) - 0.03 * u;
}

double BrowHalfHeight(double a) {
  const FaceLayout& L = Layout();
  const double u = (a - L.brow_s_inner) / (L.brow_s_outer - L.brow_s_inner);
  if (u <= 0 || u >= 1) return 0;
  // Blunt at the inner end, tapering to a point at the outer end.
  return (0.030 - 0.012 * u) * std::sqrt(SmoothStep(0, 0.12, u)) * std::pow(SmoothStep(1, 0.55, u), 0.6);
}

Vec3f SkinSurface(double s, double t) {
  const FaceLayout& L = Layout();
  Vec3f p = BaseSurface(s, t);
  const double front = SmoothStep(0.30, 0.75, std::cos(s));
  if (front <= 0) return p;
  const double x = p.x, y = p.y, ax = std::fabs(x);
  double dz = 0;
  // Nose ridge and tip, then the wings.
  if (y > -0.38 && y < 0.17) dz += Curve(kNoseOut, y) * Bump(x / Curve(kNoseWidth, y));
  dz += 0.045 * Blob(ax - 0.072, y + 0.315, 0.045, 0.04);
  // Eye sockets, brow ridge, cheekbones.
  const Vec3f eye = BaseSurface(0.5 * (L.eye_s_inner + L.eye_s_outer), L.eye_t);
  dz -= 0.05 * Blob(ax - eye.x, y - eye.y + 0.01, 0.20, 0.15);
  dz += 0.03 * Blob(ax - 0.30, y - 0.28, 0.30, 0.09);
  dz += 0.035 * Blob(ax - 0.44, y + 0.12, 0.20, 0.16);
  // Muzzle, lips, the groove under the lower lip, chin boss.
  dz += 0.04 * Blob(x, y + 0.56, 0.36, 0.30);
  const double mouth_fade = SmoothStep(L.mouth_s + 0.06, L.mouth_s - 0.12, std::fabs(s));
  if (mouth_fade > 0) {
    const double up = UpperLipHeight(s), down = LowerLipHeight(s);
    const double dt = t - L.mouth_t;
    if (dt >= 0 && up > 0) dz += mouth_fade * (0.028 * Bump((dt / up - 0.55) / 1.3) - 0.012 * Bump(dt / up / 0.35));
    if (dt < 0 && down > 0) dz += mouth_fade * (0.036 * Bump((-dt / down - 0.5) / 1.4) - 0.012 * Bump(-dt / down / 0.35));
  }
  dz -= 0.016 * Blob(x, y + 0.70, 0.20, 0.045);
  dz += 0.04 * Blob(x, y + 0.81, 0.18, 0.12);
  p.z += static_cast<float>(front * dz);
  return p;
}

Vec3f EyeballCenter(int eye) {
  const FaceLayout& L = Layout();
  const double s = 0.5 * (L.eye_s_inner + L.eye_s_outer) * (eye == 0 ? 1 : -1);
  const Vec3f p = SkinSurface(s, L.eye_t);
  return {p.x, p.y + 0.004f, static_cast<float>(p.z - L.eye_radius + 0.035)};
}

Vec3f DrapeOverEyes(Vec3f p) {
  const double r = Layout().eye_radius + 0.006;
  for (int e = 0; e < 2; ++e) {
    const Vec3f c = EyeballCenter(e);
    const double dx = p.x - c.x, dy = p.y - c.y, r2 = dx * dx + dy * dy;
    if (r2 >= r * r || p.z < c.z) continue;
    const double sphere = c.z + std::sqrt(r * r - r2);
    p.z = static_cast<float>(SmoothMax(p.z, sphere, 0.012));
  }
  return p;
}

Vec3f SkinPointAt(double x, double y) {
  double lo = -kPi / 2, hi = kPi / 2;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (BaseSurface(0, mid).y < y ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  double slo = -kPi / 2, shi = kPi / 2;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (slo + shi);
    (SkinSurface(mid, t).x < x ? slo : shi) = mid;
  }
  return DrapeOverEyes(SkinSurface(0.5 * (slo + shi), t));
}

}  // namespace fba::render::detail
