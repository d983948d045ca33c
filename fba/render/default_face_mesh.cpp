// The default face's skin: a lofted head surface over a (longitude s, latitude t) grid whose
// rows and columns are pulled onto the eyelid edges and the lips, sculpted with a nose, eye
// sockets, brow ridge, cheekbones, lips and chin, and coloured by region.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "fba/render/default_face_internal.h"

namespace fba::render::detail {
namespace {

constexpr double kPi = std::numbers::pi;

// Region colours (linear 0..1).
constexpr ColorF kSkin{0.88f, 0.66f, 0.54f};
constexpr ColorF kHair{0.23f, 0.15f, 0.10f};
constexpr ColorF kBrow{0.22f, 0.14f, 0.09f};
constexpr ColorF kLip{0.74f, 0.30f, 0.32f};
constexpr ColorF kLash{0.16f, 0.10f, 0.08f};
constexpr ColorF kWaterline{0.80f, 0.50f, 0.46f};
constexpr ColorF kNostril{0.35f, 0.18f, 0.15f};
constexpr ColorF kBlush{0.90f, 0.58f, 0.52f};

ColorF Mix(ColorF a, ColorF b, double k) {
  const float f = static_cast<float>(std::clamp(k, 0.0, 1.0));
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

// Grid spacing: dense over the face, coarse behind the ears and toward the poles.
double ColumnSpacing(double s) {
  const double a = std::fabs(s);
  if (a < 0.66) return 0.034;
  return std::min(0.16, 0.034 + (a - 0.66) * 0.25);
}
double RowSpacing(double t) {
  if (t > -0.76 && t < 0.36) return 0.027;
  if (t > -1.20 && t < 0.95) return 0.05;
  return t < 0 ? std::min(0.13, 0.045 + (-1.20 - t) * 0.25) : std::min(0.13, 0.045 + (t - 0.95) * 0.2);
}

// Moves the knot nearest to `key` onto it.
void Snap(std::vector<double>& knots, double key) {
  auto best = std::min_element(knots.begin(), knots.end(),
                               [&](double a, double b) { return std::fabs(a - key) < std::fabs(b - key); });
  *best = key;
}

std::vector<double> ColumnKnots() {
  const FaceLayout& L = Layout();
  std::vector<double> half;  // s > 0
  for (double s = ColumnSpacing(0); s < kPi - 0.5 * ColumnSpacing(s); s += ColumnSpacing(s)) half.push_back(s);
  for (double key : {L.eye_s_inner, L.eye_s_outer, L.mouth_s}) Snap(half, key);
  std::vector<double> knots;
  for (auto it = half.rbegin(); it != half.rend(); ++it) knots.push_back(-*it);
  knots.push_back(0.0);
  knots.insert(knots.end(), half.begin(), half.end());
  return knots;
}

std::vector<double> RowKnots() {
  const FaceLayout& L = Layout();
  std::vector<double> up, down;
  for (double t = L.eye_t; t < kPi / 2 - 0.5 * RowSpacing(t); t += RowSpacing(t)) up.push_back(t);
  for (double t = L.eye_t - RowSpacing(L.eye_t); t > -kPi / 2 + 0.5 * RowSpacing(t); t -= RowSpacing(t))
    down.push_back(t);
  std::vector<double> knots{-kPi / 2};
  knots.insert(knots.end(), down.rbegin(), down.rend());
  knots.insert(knots.end(), up.begin(), up.end());
  knots.push_back(kPi / 2);
  Snap(knots, L.mouth_t);
  Snap(knots, L.brow_t);
  return knots;
}

int IndexOf(const std::vector<double>& knots, double key) {
  return static_cast<int>(std::find(knots.begin(), knots.end(), key) - knots.begin());
}

// Lens warps: within a feature's columns, chosen rows are moved onto the feature's outline
// (centre line, edges, thin feather rows that make colour edges crisp) and the rows out to a
// margin are re-spaced linearly; within `col_margin` past the feature's ends the warp fades
// back to the regular grid. Each warp is monotone in t, so warps compose.
struct Anchor {
  double from, to;  // grid t -> warped t
};

double MapPiecewise(double t, const std::vector<Anchor>& anchors) {
  if (t <= anchors.front().from || t >= anchors.back().from) return t;
  size_t i = 0;
  while (anchors[i + 1].from < t) ++i;
  const Anchor& a = anchors[i];
  const Anchor& b = anchors[i + 1];
  return a.to + (t - a.from) * (b.to - a.to) / (b.from - a.from);
}

struct Lens {
  double s0, s1, col_margin;  // feature columns (s0 < s1, in the feature's own s) and fade
  // Anchors for a column inside [s0, s1]; outside, those at the nearer end are faded out.
  std::vector<Anchor> (*anchors)(double s, const std::vector<double>& rows);
  std::vector<double> rows;   // grid t of the rows the feature uses (centre first)
};

double Warp(const Lens& lens, double s, double t) {
  const double clamped = std::clamp(s, lens.s0, lens.s1);
  const double out = std::fabs(s - clamped);
  if (out >= lens.col_margin) return t;
  std::vector<Anchor> anchors = lens.anchors(clamped, lens.rows);
  const double keep = 1 - SmoothStep(0, lens.col_margin, out);
  for (Anchor& a : anchors) a.to = a.from + (a.to - a.from) * keep;
  return MapPiecewise(t, anchors);
}

// rows: centre, one above, one below.
std::vector<Anchor> EyeAnchors(double a, const std::vector<double>& rows) {
  const double c = rows[0];
  return {{c - 0.10, c - 0.10}, {rows[2], c - LidBottomOffset(a)}, {c, c}, {rows[1], c + LidTopOffset(a)},
          {c + 0.10, c + 0.10}};
}

// rows: lip line, upper border, its feather, lower border, its feather.
std::vector<Anchor> MouthAnchors(double s, const std::vector<double>& rows) {
  const double c = rows[0], up = UpperLipHeight(s), down = LowerLipHeight(s);
  constexpr double kFeather = 0.008, kMargin = 0.17;
  return {{c - kMargin, c - kMargin}, {rows[4], c - down - kFeather}, {rows[3], c - down}, {c, c},
          {rows[1], c + up}, {rows[2], c + up + kFeather}, {c + kMargin, c + kMargin}};
}

// rows: brow row, +1, +2, -1, -2. The brow is a band around BrowCenterT, blunt at the inner
// end and tapering outward.
std::vector<Anchor> BrowAnchors(double a, const std::vector<double>& rows) {
  const double c = rows[0], center = BrowCenterT(a), half = BrowHalfHeight(a);
  constexpr double kFeather = 0.008, kMargin = 0.10;
  return {{c - kMargin, c - kMargin},         {rows[4], center - half - kFeather}, {rows[3], center - half},
          {c, center},                        {rows[1], center + half},           {rows[2], center + half + kFeather},
          {c + kMargin, c + kMargin}};
}

double HairCoverage(double s, double t) {
  const double a = std::fabs(s);
  // Hairline: high over the forehead, down at the temples, low at the nape.
  double line;
  if (a < 1.25) line = 0.66 - 0.36 * SmoothStep(0.35, 1.25, a);
  else line = 0.30 - 0.95 * SmoothStep(1.25, 2.3, a);
  // Softer toward the temples, where the grid is coarser than the hairline's slope.
  const double soft = 0.05 + 0.12 * SmoothStep(0.4, 1.2, a);
  return SmoothStep(line - soft, line + soft + 0.02, t);
}

ColorF SkinColor(double s, double t) {
  ColorF c = kSkin;
  const double a = std::fabs(s);
  const Vec3f p = SkinSurface(s, t);
  // Warm cheeks.
  const double blush = Bump(std::hypot((a - 0.47) / 0.20, (t + 0.22) / 0.15));
  c = Mix(c, kBlush, 0.25 * blush);
  // Nostrils: dark spots under the nose wings.
  const double nostril = Bump(std::hypot((std::fabs(p.x) - 0.042) / 0.030, (p.y + 0.338) / 0.020));
  c = Mix(c, kNostril, 0.85 * nostril);
  c = Mix(c, kHair, HairCoverage(s, t));
  return c;
}

}  // namespace

HeadGrid BuildSkin(MeshBuilder& mesh) {
  const FaceLayout& L = Layout();
  HeadGrid grid;
  grid.s_knots = ColumnKnots();
  grid.t_knots = RowKnots();
  const int cols = grid.cols(), rows = grid.rows();
  grid.eye_row = IndexOf(grid.t_knots, L.eye_t);
  grid.mouth_row = IndexOf(grid.t_knots, L.mouth_t);
  grid.brow_row = IndexOf(grid.t_knots, L.brow_t);
  grid.mouth_left_col = IndexOf(grid.s_knots, L.mouth_s);
  grid.mouth_right_col = IndexOf(grid.s_knots, -L.mouth_s);
  grid.eye_cols[0][0] = IndexOf(grid.s_knots, L.eye_s_inner);
  grid.eye_cols[0][1] = IndexOf(grid.s_knots, L.eye_s_outer);
  grid.eye_cols[1][0] = IndexOf(grid.s_knots, -L.eye_s_inner);
  grid.eye_cols[1][1] = IndexOf(grid.s_knots, -L.eye_s_outer);

  const auto& tk = grid.t_knots;
  const int er = grid.eye_row, mr = grid.mouth_row, br = grid.brow_row;
  const int up = L.upper_lip_rows, down = L.lower_lip_rows;
  const Lens eye{L.eye_s_inner, L.eye_s_outer, 0.07, EyeAnchors, {tk[er], tk[er + 1], tk[er - 1]}};
  const Lens mouth{-L.mouth_s, L.mouth_s, 0.08, MouthAnchors,
                   {tk[mr], tk[mr + up], tk[mr + up + 1], tk[mr - down], tk[mr - down - 1]}};
  const Lens brow{L.brow_s_inner, L.brow_s_outer, 0.06, BrowAnchors, {tk[br], tk[br + 1], tk[br + 2], tk[br - 1], tk[br - 2]}};
  auto warp = [&](double s, double t) {
    const double a = std::fabs(s);
    t = Warp(eye, a, t);
    t = Warp(brow, a, t);
    return Warp(mouth, s, t);
  };

  const ColorF kEyeEdge[2] = {kLash, kWaterline};
  auto add = [&](int r, int c, bool lower) {
    const double s = grid.s_knots[static_cast<size_t>(c)];
    const double t = warp(s, tk[static_cast<size_t>(r)]);
    Vec3f p = SkinSurface(s, t);
    p = DrapeOverEyes(p);
    ColorF color = SkinColor(s, t);
    // Lips: between the border rows inside the mouth, half-tone on the border rows.
    const int dr = r - mr;
    if (c >= grid.mouth_right_col && c <= grid.mouth_left_col && dr >= -L.lower_lip_rows && dr <= L.upper_lip_rows) {
      const bool corner = c == grid.mouth_right_col || c == grid.mouth_left_col;
      color = Mix(color, kLip, corner ? 0.6 : 1.0);
    }
    // Brows: the three rows between the feathers, faded in at the very ends.
    const double a = std::fabs(s);
    if (std::abs(r - br) <= 1 && a > L.brow_s_inner - 0.01 && a < L.brow_s_outer + 0.01) {
      const double u = (a - L.brow_s_inner) / (L.brow_s_outer - L.brow_s_inner);
      color = Mix(color, kBrow, SmoothStep(-0.04, 0.05, u) * SmoothStep(1.03, 0.92, u));
    }
    // Lash line on the upper lid edge, pink waterline on the lower.
    for (int e = 0; e < 2; ++e) {
      const int c0 = std::min(grid.eye_cols[e][0], grid.eye_cols[e][1]);
      const int c1 = std::max(grid.eye_cols[e][0], grid.eye_cols[e][1]);
      if (c < c0 || c > c1) continue;
      if (r == er + 1) color = Mix(color, kEyeEdge[0], 0.85);
      if (r == er - 1) color = Mix(color, kEyeEdge[1], 0.6);
    }
    const uint32_t v = mesh.AddVertex(p, color, Part::kSkin);
    grid.skin.push_back({v, r, c, s, t, lower});
    return v;
  };

  // Poles are single vertices; ring vertices are shared across the seam at the back.
  grid.skin_index.assign(static_cast<size_t>(rows * cols), 0);
  const uint32_t bottom = add(0, 0, false);
  for (int c = 0; c < cols; ++c) grid.skin_index[static_cast<size_t>(c)] = bottom;
  std::vector<uint32_t> lower_copy(static_cast<size_t>(cols), 0);
  for (int r = 1; r < rows - 1; ++r) {
    for (int c = 0; c < cols; ++c) {
      grid.skin_index[static_cast<size_t>(r * cols + c)] = add(r, c, false);
      if (r == mr && c > grid.mouth_right_col && c < grid.mouth_left_col) lower_copy[static_cast<size_t>(c)] = add(r, c, true);
    }
  }
  const uint32_t top = add(rows - 1, 0, false);
  for (int c = 0; c < cols; ++c) grid.skin_index[static_cast<size_t>((rows - 1) * cols + c)] = top;

  auto at = [&](int r, int c, bool from_below_lip_line) {
    if (from_below_lip_line && r == mr && c > grid.mouth_right_col && c < grid.mouth_left_col)
      return lower_copy[static_cast<size_t>(c)];
    return grid.skin_index[static_cast<size_t>(r * cols + c)];
  };
  auto in_eye_hole = [&](int r, int c) {
    if (r != er && r != er - 1) return false;
    for (const auto& e : grid.eye_cols) {
      const int c0 = std::min(e[0], e[1]), c1 = std::max(e[0], e[1]);
      if (c >= c0 && c < c1) return true;
    }
    return false;
  };
  for (int r = 0; r < rows - 1; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (in_eye_hole(r, c)) continue;
      const int c1 = (c + 1) % cols;
      // The cell row just below the lip line uses the lower copies (the mouth can open).
      const bool below = r + 1 == mr;
      const uint32_t a = at(r, c, false), b = at(r, c1, false), cc = at(r + 1, c1, below), d = at(r + 1, c, below);
      if (r == 0) {
        mesh.AddTriangle(a, cc, d);
      } else if (r + 1 == rows - 1) {
        mesh.AddTriangle(a, b, cc);
      } else if (grid.s_knots[static_cast<size_t>(c)] >= 0) {
        mesh.AddQuad(a, b, cc, d);
      } else {
        mesh.AddQuad(b, cc, d, a);  // mirrored diagonal keeps the mesh left/right symmetric
      }
    }
  }
  return grid;
}

}  // namespace fba::render::detail
