// The default face's feature points and rig: for each low-level FAP, the vertices it moves and
// how much (see README "Deformation"). Weights are products of a region/side rule and a smooth
// falloff; neighbouring feature points along the lips and brows use raised-cosine "hats" that
// sum to one, so equal values move a whole lip or brow evenly.
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "fba/render/default_face_internal.h"

namespace fba::render::detail {
namespace {

FeaturePointId Fp(int g, int i) { return {static_cast<uint8_t>(g), static_cast<uint8_t>(i)}; }

// Hat of a point at `c` whose support reaches the neighbours at `lo` and `hi` (cosine ramps).
double Hat(double x, double lo, double c, double hi) {
  if (x <= lo || x >= hi) return 0;
  if (x <= c) return 0.5 - 0.5 * std::cos(3.14159265358979323846 * (x - lo) / (c - lo));
  return 0.5 + 0.5 * std::cos(3.14159265358979323846 * (x - c) / (hi - c));
}

class RigBuilder {
 public:
  RigBuilder(FaceModel& model, const HeadGrid& grid, const PartVertices& parts)
      : m_(model), g_(grid), parts_(parts), L_(Layout()) {
    info_.assign(model.positions.size(), -1);
    for (size_t i = 0; i < grid.skin.size(); ++i) info_[grid.skin[i].vertex] = static_cast<int>(i);
  }

  void Build() {
    PlaceFeaturePoints();
    auto units = ComputeFapUnits(m_.feature_points);
    if (units.ok()) m_.units = *units;
    for (const auto& [id, v] : m_.feature_vertices)
      if (info_[v] >= 0) cached_[id.group * 16 + id.index] = Info(v);
    for (const SkinVertex& v : g_.skin) RigSkin(v);
    RigParts();
  }

 private:
  int Col(double s) const {
    int best = 0;
    for (int c = 0; c < g_.cols(); ++c)
      if (std::fabs(g_.s_knots[c] - s) < std::fabs(g_.s_knots[best] - s)) best = c;
    return best;
  }
  int Row(double t) const {
    int best = 0;
    for (int r = 0; r < g_.rows(); ++r)
      if (std::fabs(g_.t_knots[r] - t) < std::fabs(g_.t_knots[best] - t)) best = r;
    return best;
  }
  // Brow feature points' columns (inner, middle, outer), on the grid.
  double BrowS(int k) const {
    static constexpr double kBrowS[3] = {0.16, 0.40, 0.62};
    return std::fabs(g_.s_knots[static_cast<size_t>(Col(kBrowS[k]))]);
  }
  uint32_t Skin(int r, int c) const { return g_.skin_index[static_cast<size_t>(r * g_.cols() + c)]; }
  uint32_t LowerLip(int c) const {
    for (const SkinVertex& v : g_.skin)
      if (v.lower_lip && v.col == c) return v.vertex;
    return Skin(g_.mouth_row, c);
  }
  const SkinVertex& Info(uint32_t vertex) const {
    const int i = info_[vertex];
    return g_.skin[static_cast<size_t>(i < 0 ? 0 : i)];
  }
  const SkinVertex& InfoOf(FeaturePointId id) const { return Info(*m_.feature_vertex(id)); }
  void Put(FeaturePointId id, uint32_t v) {
    m_.feature_vertices.push_back({id, v});
    const Vec3f p = m_.positions[v];
    m_.feature_points.set(id, {p.x, p.y, p.z});
  }

  void PlaceFeaturePoints() {
    const int c0 = Col(0), mr = g_.mouth_row, er = g_.eye_row;
    const int up = mr + L_.upper_lip_rows, down = mr - L_.lower_lip_rows;
    Put(Fp(2, 1), Skin(Row(-1.10), c0));
    Put(Fp(2, 2), Skin(mr, c0));
    Put(Fp(2, 3), LowerLip(c0));
    Put(Fp(2, 4), Skin(mr, g_.mouth_left_col));
    Put(Fp(2, 5), Skin(mr, g_.mouth_right_col));
    const int lm = Col(0.5 * L_.mouth_s), rm = Col(-0.5 * L_.mouth_s);
    Put(Fp(2, 6), Skin(mr, lm));
    Put(Fp(2, 7), Skin(mr, rm));
    Put(Fp(2, 8), LowerLip(lm));
    Put(Fp(2, 9), LowerLip(rm));
    Put(Fp(2, 10), Skin(Row(-0.87), c0));
    const double eye_mid = 0.5 * (L_.eye_s_inner + L_.eye_s_outer);
    for (int e = 0; e < 2; ++e) {
      const int c = Col(e == 0 ? eye_mid : -eye_mid);
      Put(Fp(3, 1 + e), Skin(er + 1, c));
      Put(Fp(3, 3 + e), Skin(er - 1, c));
      Put(Fp(3, 5 + e), parts_.pupil_center[e]);
      // 14496-2 names the eye corners by side, not by inner/outer: 3.7 / 3.8 are the left
      // corners (toward the face's left, +x) of the left / right eye, 3.11 / 3.12 their right
      // corners. So the left eye's outer corner is 3.7 and its inner 3.11, while the right eye's
      // inner corner is 3.8 and its outer 3.12 (the 68-point map of eos agrees, analysis.md §3.3).
      const uint32_t inner = Skin(er, g_.eye_cols[e][0]), outer = Skin(er, g_.eye_cols[e][1]);
      Put(Fp(3, 7 + e), e == 0 ? outer : inner);
      Put(Fp(3, 11 + e), e == 0 ? inner : outer);
    }
    for (int k = 0; k < 3; ++k)
      for (int e = 0; e < 2; ++e) Put(Fp(4, 1 + 2 * k + e), Skin(g_.brow_row, Col(e == 0 ? BrowS(k) : -BrowS(k))));
    for (int e = 0; e < 2; ++e) {
      const double side = e == 0 ? 1 : -1;
      Put(Fp(5, 1 + e), Skin(Row(-0.40), Col(side * 0.55)));
      Put(Fp(5, 3 + e), Skin(Row(-0.20), Col(side * 0.44)));
    }
    Put(Fp(6, 1), parts_.tongue_tip);
    Put(Fp(6, 2), parts_.tongue_top);
    Put(Fp(6, 3), parts_.tongue_left);
    Put(Fp(6, 4), parts_.tongue_right);
    m_.feature_points.set(Fp(7, 1), {0, -0.70, -0.12});
    m_.head_pivot = {0, -0.70f, -0.12f};
    Put(Fp(8, 1), Skin(up, c0));
    Put(Fp(8, 2), Skin(down, c0));
    Put(Fp(8, 3), Skin(up, g_.mouth_left_col));
    Put(Fp(8, 4), Skin(up, g_.mouth_right_col));
    Put(Fp(8, 5), Skin(up, lm));
    Put(Fp(8, 6), Skin(up, rm));
    Put(Fp(8, 7), Skin(down, lm));
    Put(Fp(8, 8), Skin(down, rm));
    // Nose: the tip is the most forward midline vertex; the base where the ridge meets the lip.
    uint32_t tip = Skin(Row(-0.30), c0);
    for (int r = Row(-0.40); r <= Row(-0.20); ++r)
      if (m_.positions[Skin(r, c0)].z > m_.positions[tip].z) tip = Skin(r, c0);
    Put(Fp(9, 1), Skin(Row(-0.305), Col(0.125)));
    Put(Fp(9, 2), Skin(Row(-0.305), Col(-0.125)));
    Put(Fp(9, 3), tip);
    Put(Fp(9, 15), Skin(Row(-0.365), c0));
    for (int e = 0; e < 2; ++e) {
      Put(Fp(10, 1 + e), parts_.ear_top[e]);
      Put(Fp(10, 3 + e), parts_.ear_back[e]);
      Put(Fp(10, 5 + e), parts_.ear_lobe[e]);
    }
    Put(Fp(11, 1), Skin(Row(0.66), c0));
  }

  // Adds FAP `fap`'s translation of vertex `v` with weight `w` along the table's direction.
  void Move(int fap, uint32_t v, double w) {
    if (w <= 1e-4) return;
    const FapInfo& f = Fap(fap);
    const float k = static_cast<float>(w * f.sign * m_.units.of(f.unit));
    Vec3f d;
    if (f.motion == FapMotion::kTranslateX) d.x = k;
    if (f.motion == FapMotion::kTranslateY) d.y = k;
    if (f.motion == FapMotion::kTranslateZ) d.z = k;
    m_.influences[static_cast<size_t>(fap - 1)].push_back({v, d});
  }
  void MoveBy(int fap, uint32_t v, Vec3f per_unit) {
    m_.influences[static_cast<size_t>(fap - 1)].push_back({v, per_unit});
  }

  double JawWeight(const SkinVertex& v) const {
    const double a = std::fabs(v.s), dr = v.row - g_.mouth_row;
    const bool inside = v.col > g_.mouth_right_col && v.col < g_.mouth_left_col;
    if (inside && (dr > 0 || (dr == 0 && !v.lower_lip))) return 0;
    const double depth = L_.mouth_t - v.t;
    if (a <= L_.mouth_s) {
      if (dr > 0) return 0;
      const double horizontal = v.lower_lip || dr < 0 ? SmoothStep(L_.mouth_s, L_.mouth_s - 0.22, a) : 0;
      return std::max(horizontal, SmoothStep(0.02, 0.22, depth));
    }
    const double boundary = L_.mouth_t - 0.5 * (std::min(a, 1.2) - L_.mouth_s);
    return SmoothStep(0.0, 0.2, boundary - v.t) * SmoothStep(1.75, 1.3, a);
  }

  void RigLips(const SkinVertex& v) {
    const double a = std::fabs(v.s);
    const int dr = v.row - g_.mouth_row;
    const bool inside = v.col > g_.mouth_right_col && v.col < g_.mouth_left_col;
    const bool upper = dr > 0 || (dr == 0 && !v.lower_lip && inside);
    const bool lower = dr < 0 || v.lower_lip;
    // Hats peak exactly on the feature points' columns.
    const double sc = L_.mouth_s, half = g_.s_knots[static_cast<size_t>(Col(0.5 * L_.mouth_s))];
    // Along the lip: hats at the middle, the mid-points and the corners; past the corners the
    // corner hat fades into the cheek.
    const double h_mid = Hat(v.s, -half, 0, half);
    const double h_l = Hat(v.s, 0, half, sc), h_r = Hat(v.s, -sc, -half, 0);
    const double corner = a >= sc ? Bump((a - sc) / 0.24) : Hat(a, half, sc, 2 * sc);
    const double h_lc = v.s > 0 ? corner : 0, h_rc = v.s < 0 ? corner : 0;
    // Across the lip: 0 on the lip line, 1 on the border, then a fade into the skin.
    auto across = [&](int rows_to_border, double border_t, bool above) {
      const double lam = std::clamp(std::abs(dr) / static_cast<double>(rows_to_border), 0.0, 1.0);
      if (std::abs(dr) < rows_to_border) return std::pair{1 - lam, lam};
      const double dist = above ? v.t - border_t : border_t - v.t;
      return std::pair{0.0, SmoothStep(0.15, 0.0, dist)};
    };
    if (a > sc + 0.3 || std::abs(dr) > 12) return;
    const double mouth_fade = SmoothStep(sc + 0.12, sc - 0.1, a);
    if (upper || (!lower && dr == 0)) {
      auto [in, out] = across(L_.upper_lip_rows, L_.mouth_t + UpperLipHeight(v.s), true);
      if (a >= sc) in = out = 0.5 * SmoothStep(0.15, 0.0, std::fabs(v.t - L_.mouth_t));
      Move(4, v.vertex, h_mid * in);
      Move(51, v.vertex, h_mid * out);
      Move(8, v.vertex, h_l * in);
      Move(55, v.vertex, h_l * out);
      Move(9, v.vertex, h_r * in);
      Move(56, v.vertex, h_r * out);
      Move(17, v.vertex, mouth_fade * std::max(in, out));
    }
    if (lower || (!upper && dr == 0)) {
      auto [in, out] = across(L_.lower_lip_rows, L_.mouth_t - LowerLipHeight(v.s), false);
      if (a >= sc) in = out = 0.5 * SmoothStep(0.15, 0.0, std::fabs(v.t - L_.mouth_t));
      Move(5, v.vertex, h_mid * in);
      Move(52, v.vertex, h_mid * out);
      Move(10, v.vertex, h_l * in);
      Move(57, v.vertex, h_l * out);
      Move(11, v.vertex, h_r * in);
      Move(58, v.vertex, h_r * out);
      Move(16, v.vertex, mouth_fade * std::max(in, out));
    }
    // Corners: both lips and the cheek beside them. The corner vertex itself is on the lip line;
    // the corner column's other rows collapse onto it and keep their inner/outer split.
    const bool beyond = v.col < g_.mouth_right_col || v.col > g_.mouth_left_col;
    const bool upper_side = dr > 0 || (dr == 0 && !v.lower_lip);
    double in = 0, out = 0;
    if (beyond) {
      in = out = 0.5 * SmoothStep(0.16, 0.0, std::fabs(v.t - L_.mouth_t));
    } else {
      const double border_t = upper_side ? L_.mouth_t + UpperLipHeight(v.s) : L_.mouth_t - LowerLipHeight(v.s);
      std::tie(in, out) = across(upper_side ? L_.upper_lip_rows : L_.lower_lip_rows, border_t, upper_side);
    }
    Move(6, v.vertex, h_lc * in);
    Move(53, v.vertex, h_lc * out);
    Move(12, v.vertex, h_lc * in);
    Move(59, v.vertex, h_lc * out);
    Move(7, v.vertex, h_rc * in);
    Move(54, v.vertex, h_rc * out);
    Move(13, v.vertex, h_rc * in);
    Move(60, v.vertex, h_rc * out);
  }

  void RigEyes(const SkinVertex& v) {
    const double a = std::fabs(v.s);
    const int e = v.s > 0 ? 0 : 1;
    if (a <= L_.eye_s_inner || a >= L_.eye_s_outer) return;
    const double opening = LidTopOffset(a) + LidBottomOffset(a);
    const double eye_mid = 0.5 * (L_.eye_s_inner + L_.eye_s_outer);
    const double reference = LidTopOffset(std::fabs(g_.s_knots[static_cast<size_t>(Col(eye_mid))])) +
                             LidBottomOffset(std::fabs(g_.s_knots[static_cast<size_t>(Col(eye_mid))]));
    const double profile = opening / reference;
    static constexpr double kUpper[] = {1.0, 0.55, 0.25, 0.08};
    static constexpr double kLower[] = {1.0, 0.5, 0.2};
    const int up = v.row - (g_.eye_row + 1), down = (g_.eye_row - 1) - v.row;
    if (up >= 0 && up < 4) Move(19 + e, v.vertex, profile * kUpper[up]);
    if (down >= 0 && down < 3) Move(21 + e, v.vertex, profile * kLower[down]);
    if ((up >= 0 && up < 2) || (down >= 0 && down < 2)) {
      if (m_.eyes[e]) m_.eyes[e]->lids.push_back(v.vertex);
    }
  }

  void RigBrowsCheeksNose(const SkinVertex& v) {
    const double a = std::fabs(v.s);
    const int e = v.s > 0 ? 0 : 1;
    if (v.s != 0) {
      // Toward the midline the inner brow's pull fades out, gently enough (slope < 1 over the
      // ranges the FAPs use) that squeezing the brows never folds the skin between them.
      const double b0 = BrowS(0), b1 = BrowS(1), b2 = BrowS(2);
      const double inner = a <= b0 ? 1.0 : Hat(a, 0.0, b0, b1);
      const double h_in_raise = inner * SmoothStep(0.02, 0.12, a);
      const double h_in = inner * SmoothStep(0.0, b0, a);
      const double h_mid = Hat(a, b0, b1, b2);
      const double h_out = (a >= b2 ? 1.0 : Hat(a, b1, b2, 1.0)) * SmoothStep(b2 + 0.26, b2 + 0.08, a);
      const double d = v.t - BrowCenterT(std::clamp(a, 0.13, 0.67));
      const double vertical = d >= 0 ? SmoothStep(0.30, 0.03, d) : SmoothStep(-0.115, -0.03, d);
      Move(31 + e, v.vertex, h_in_raise * vertical);
      Move(33 + e, v.vertex, h_mid * vertical);
      Move(35 + e, v.vertex, h_out * vertical);
      Move(37 + e, v.vertex, (h_in + 0.5 * h_mid) * vertical);
      auto near = [&](FeaturePointId id, double rs, double rt) {
        const SkinVertex& c = cached_.at(id.group * 16 + id.index);
        return Bump(std::hypot((v.s - c.s) / rs, (v.t - c.t) / rt));
      };
      Move(39 + e, v.vertex, near(Fp(5, 1 + e), 0.30, 0.25));
      Move(41 + e, v.vertex, near(Fp(5, 3 + e), 0.28, 0.18));
      Move(61 + e, v.vertex, near(Fp(9, 1 + e), 0.10, 0.09));
    }
    const SkinVertex& tip = cached_.at(9 * 16 + 3);
    Move(63, v.vertex, Bump(std::hypot(v.s / 0.16, (v.t - tip.t) / 0.20)));
    Move(64, v.vertex, Bump(std::hypot(v.s / 0.14, (v.t - tip.t) / 0.30)));
    // Chin: FAP 18 lifts the chin boss, lower face only.
    const bool lower = v.row < g_.mouth_row || v.lower_lip;
    const SkinVertex& chin = cached_.at(2 * 16 + 10);
    if (lower) Move(18, v.vertex, Bump(std::hypot(v.s / 0.35, (v.t - chin.t) / 0.22)));
  }

  void RigSkin(const SkinVertex& v) {
    RigLips(v);
    RigEyes(v);
    RigBrowsCheeksNose(v);
    const double j = JawWeight(v);
    if (j > 1e-4) {
      m_.jaw->vertices.push_back({v.vertex, static_cast<float>(j)});
      Move(14, v.vertex, j);
      Move(15, v.vertex, j);
    }
  }

  void RigParts() {
    const auto& pos = m_.positions;
    const float mouth_y = pos[*m_.feature_vertex(Fp(2, 2))].y;
    for (uint32_t v : parts_.mouth_interior) {
      const double j = SmoothStep(mouth_y + 0.01, mouth_y - 0.10, pos[v].y);
      if (j > 1e-4) m_.jaw->vertices.push_back({v, static_cast<float>(j)});
    }
    for (const auto* list : {&parts_.lower_teeth, &parts_.tongue})
      for (uint32_t v : *list) m_.jaw->vertices.push_back({v, 1.0f});
    // Tongue.
    const Vec3f tip = pos[parts_.tongue_tip], top = pos[parts_.tongue_top];
    for (uint32_t v : parts_.tongue) {
      const Vec3f p = pos[v];
      const double w_tip = SmoothStep(top.z - 0.05, tip.z, p.z);
      Move(43, v, w_tip);
      Move(44, v, w_tip);
      Move(45, v, w_tip);
      Move(46, v, Bump(std::hypot((p.x - top.x) / 0.14, (p.z - top.z) / 0.15)));
      MoveBy(47, v, {0, static_cast<float>(std::fabs(p.x - top.x) * FapUnits::kAngleUnit), 0});
    }
    // Eyes: thrust and pupil dilation (the pupil's outline slides over the ball, the iris
    // compresses; the FAP is the change of pupil diameter in IRISD).
    for (int e = 0; e < 2; ++e) {
      const EyeRig& eye = *m_.eyes[e];
      for (uint32_t v : eye.eyeball) {
        Move(27 + e, v, 1.0);
        const Vec3f d = (pos[v] - eye.center) * (1.0f / eye.radius);
        const double alpha = std::acos(std::clamp(static_cast<double>(d.z), -1.0, 1.0));
        constexpr double kRim = 0.165, kIris = 0.47;
        const double w = alpha <= kRim ? alpha / kRim : alpha < kIris ? (kIris - alpha) / (kIris - kRim) : 0;
        const double planar = std::hypot(d.x, d.y);
        if (w <= 0 || planar <= 0) continue;
        const double k = 0.5 * w * m_.units.irisd;
        const float ca = static_cast<float>(std::cos(alpha));
        const Vec3f tangent{static_cast<float>(d.x / planar) * ca, static_cast<float>(d.y / planar) * ca,
                            -static_cast<float>(std::sin(alpha))};
        MoveBy(29 + e, v, tangent * static_cast<float>(k));
      }
    }
    // Ears move rigidly.
    for (int e = 0; e < 2; ++e)
      for (uint32_t v : parts_.ear[e]) {
        Move(65 + e, v, 1.0);
        Move(67 + e, v, 1.0);
      }
    // Head rotation: everything but the lower neck.
    for (uint32_t v = 0; v < pos.size(); ++v) {
      double w = 1;
      if (m_.parts[v] == Part::kNeck) w = SmoothStep(-1.35, -0.70, pos[v].y);
      if (w > 1e-4) m_.head.push_back({v, static_cast<float>(w)});
    }
  }

  FaceModel& m_;
  std::vector<int> info_;                  // vertex -> index in g_.skin, -1 for parts
  std::map<int, SkinVertex> cached_;       // skin feature points by group * 16 + index
  const HeadGrid& g_;
  const PartVertices& parts_;
  const FaceLayout& L_;
};

FaceModel GenerateDefaultFace() {
  FaceModel model;
  model.name = "default";
  MeshBuilder mesh(model);
  const HeadGrid grid = BuildSkin(mesh);
  const PartVertices parts = BuildParts(mesh, grid);
  BuildRig(model, grid, parts);
  return model;
}

}  // namespace

void BuildRig(FaceModel& model, const HeadGrid& grid, const PartVertices& parts) {
  model.jaw = JawRig{};
  model.jaw->hinge = parts.jaw_hinge;
  for (int e = 0; e < 2; ++e) {
    EyeRig eye;
    eye.center = parts.eye_center[e];
    eye.radius = static_cast<float>(Layout().eye_radius);
    eye.eyeball = parts.eyeball[e];
    eye.lid_clearance = 0.006f;
    model.eyes[e] = eye;
  }
  RigBuilder(model, grid, parts).Build();
  if (auto chin = model.feature_vertex({2, 1})) {
    const Vec3f arm = model.positions[*chin] - model.jaw->hinge;
    model.jaw->chin_distance = Length(arm);
    model.jaw->chin_angle = static_cast<float>(std::atan2(arm.z, -arm.y));
  }
}

}  // namespace fba::render::detail

namespace fba::render {

FaceModel DefaultFace() {
  static const FaceModel model = detail::GenerateDefaultFace();
  return model;
}

}  // namespace fba::render
