#include "fba/render/raster.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fba::render {
namespace {

constexpr int kSubBits = 4;
constexpr int kSub = 1 << kSubBits;

int64_t SnapCoordinate(float v) {
  const float scaled = v * static_cast<float>(kSub);
  return static_cast<int64_t>(scaled >= 0 ? scaled + 0.5f : scaled - 0.5f);
}

uint8_t ToByte(float v) { return static_cast<uint8_t>(std::min(255.0f, std::max(0.0f, v)) + 0.5f); }

}  // namespace

void Snap(ScreenVertex& v) {
  v.sx = SnapCoordinate(v.x);
  v.sy = SnapCoordinate(v.y);
}

void Rasterizer::Begin(Image& target, const Image& background) {
  target_ = &target;
  if (target.width != background.width || target.height != background.height) target = background;
  else std::memcpy(target.rgb.data(), background.rgb.data(), background.rgb.size());
  depth_.assign(static_cast<size_t>(target.width) * static_cast<size_t>(target.height), 0.0f);
}

void Rasterizer::Draw(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c) {
  if (!a.visible || !b.visible || !c.visible) return;
  const int64_t ax = a.sx, ay = a.sy;
  int64_t bx = b.sx, by = b.sy;
  int64_t cx = c.sx, cy = c.sy;
  // With y pointing down, a triangle that is counter-clockwise for the viewer has negative
  // area; that is the front. Swap b and c so the edge functions are positive inside.
  const int64_t area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  if (area >= 0) return;
  const ScreenVertex* v1 = &c;
  const ScreenVertex* v2 = &b;
  std::swap(bx, cx);
  std::swap(by, cy);
  const int64_t area2 = -area;

  const int width = target_->width, height = target_->height;
  const int64_t min_x = std::max<int64_t>(0, (std::min({ax, bx, cx})) >> kSubBits);
  const int64_t max_x = std::min<int64_t>(width - 1, (std::max({ax, bx, cx}) + kSub - 1) >> kSubBits);
  const int64_t min_y = std::max<int64_t>(0, (std::min({ay, by, cy})) >> kSubBits);
  const int64_t max_y = std::min<int64_t>(height - 1, (std::max({ay, by, cy}) + kSub - 1) >> kSubBits);
  if (min_x > max_x || min_y > max_y) return;

  // Edge i is opposite vertex i: E(x, y) = A x + B y + C, positive inside; edges that are not
  // top or left lose one unit so shared edges are drawn exactly once.
  struct Edge {
    int64_t A, B, C;
  };
  auto edge = [](int64_t x0, int64_t y0, int64_t x1, int64_t y1) {
    Edge e{y0 - y1, x1 - x0, x0 * y1 - x1 * y0};
    const bool top_left = e.A > 0 || (e.A == 0 && e.B > 0);
    if (!top_left) e.C -= 1;
    return e;
  };
  const Edge e0 = edge(bx, by, cx, cy), e1 = edge(cx, cy, ax, ay), e2 = edge(ax, ay, bx, by);

  // Attribute planes over pixel coordinates, from the snapped vertex positions.
  const float fx0 = static_cast<float>(ax) / kSub, fy0 = static_cast<float>(ay) / kSub;
  const float fx1 = static_cast<float>(bx) / kSub, fy1 = static_cast<float>(by) / kSub;
  const float fx2 = static_cast<float>(cx) / kSub, fy2 = static_cast<float>(cy) / kSub;
  const float inv_area = static_cast<float>(kSub * kSub) / static_cast<float>(area2);
  struct Plane {
    float dx, dy, at0;
  };
  auto plane = [&](float u0, float u1, float u2) {
    const float du1 = u1 - u0, du2 = u2 - u0;
    // area2 is (x1-x0)(y2-y0) - (y1-y0)(x2-x0) after the swap, in pixel units via inv_area.
    const float dx = (du1 * (fy2 - fy0) - du2 * (fy1 - fy0)) * inv_area;
    const float dy = (du2 * (fx1 - fx0) - du1 * (fx2 - fx0)) * inv_area;
    return Plane{dx, dy, u0 - dx * fx0 - dy * fy0};
  };
  const Plane pz = plane(a.inv_depth, v1->inv_depth, v2->inv_depth);
  const Plane pr = plane(a.r, v1->r, v2->r), pg = plane(a.g, v1->g, v2->g), pb = plane(a.b, v1->b, v2->b);

  // Bounding-box scan with incremental edge functions; a row ends as soon as the scan leaves
  // the triangle (it is convex).
  const int64_t px0 = min_x * kSub + kSub / 2;
  const int64_t py0 = min_y * kSub + kSub / 2;
  int64_t w0_row = e0.A * px0 + e0.B * py0 + e0.C;
  int64_t w1_row = e1.A * px0 + e1.B * py0 + e1.C;
  int64_t w2_row = e2.A * px0 + e2.B * py0 + e2.C;
  const int64_t step0 = e0.A * kSub, step1 = e1.A * kSub, step2 = e2.A * kSub;
  // Attributes at the centre of the first pixel of each row, stepped down the rows.
  const float start_x = static_cast<float>(min_x) + 0.5f, start_y = static_cast<float>(min_y) + 0.5f;
  float z_row = pz.at0 + pz.dx * start_x + pz.dy * start_y;
  float r_row = pr.at0 + pr.dx * start_x + pr.dy * start_y;
  float g_row = pg.at0 + pg.dx * start_x + pg.dy * start_y;
  float b_row = pb.at0 + pb.dx * start_x + pb.dy * start_y;
  for (int64_t y = min_y; y <= max_y;
       ++y, w0_row += e0.B * kSub, w1_row += e1.B * kSub, w2_row += e2.B * kSub, z_row += pz.dy, r_row += pr.dy,
               g_row += pg.dy, b_row += pb.dy) {
    int64_t w0 = w0_row, w1 = w1_row, w2 = w2_row;
    int64_t x = min_x;
    while (x <= max_x && (w0 | w1 | w2) < 0) {
      ++x;
      w0 += step0;
      w1 += step1;
      w2 += step2;
    }
    if (x > max_x) continue;
    const float skipped = static_cast<float>(x - min_x);
    float z = z_row + pz.dx * skipped;
    float r = r_row + pr.dx * skipped;
    float g = g_row + pg.dx * skipped;
    float bl = b_row + pb.dx * skipped;
    float* depth = depth_.data() + static_cast<size_t>(y) * static_cast<size_t>(width);
    uint8_t* rgb = target_->rgb.data() + static_cast<size_t>(y) * static_cast<size_t>(width) * 3;
    for (; x <= max_x && (w0 | w1 | w2) >= 0; ++x) {
      if (z > depth[x]) {
        depth[x] = z;
        rgb[3 * x] = ToByte(r);
        rgb[3 * x + 1] = ToByte(g);
        rgb[3 * x + 2] = ToByte(bl);
      }
      w0 += step0;
      w1 += step1;
      w2 += step2;
      z += pz.dx;
      r += pr.dx;
      g += pg.dx;
      bl += pb.dx;
    }
  }
}

}  // namespace fba::render
