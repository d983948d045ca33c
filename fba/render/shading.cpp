#include "fba/render/shading.h"

#include <algorithm>
#include <cmath>

namespace fba::render {

Vec3f Normalized(Vec3f v) {
  const float len = Length(v);
  return len > 0 ? v * (1.0f / len) : Vec3f{0, 0, 1};
}

Image GradientBackground(int width, int height, Rgb8 top, Rgb8 bottom) {
  Image img(width, height);
  for (int y = 0; y < height; ++y) {
    const float k = height > 1 ? static_cast<float>(y) / static_cast<float>(height - 1) : 0.0f;
    const Rgb8 c{static_cast<uint8_t>(std::lround(top.r + (bottom.r - top.r) * k)),
                 static_cast<uint8_t>(std::lround(top.g + (bottom.g - top.g) * k)),
                 static_cast<uint8_t>(std::lround(top.b + (bottom.b - top.b) * k))};
    for (int x = 0; x < width; ++x) img.put(x, y, c);
  }
  return img;
}

void Downsample(const Image& internal, int k, int width, int height, Image& out) {
  if (out.width != width || out.height != height) out = Image(width, height);
  const int iw = internal.width, n = k * k;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int ch = 0; ch < 3; ++ch) {
        int sum = 0;
        for (int dy = 0; dy < k; ++dy)
          for (int dx = 0; dx < k; ++dx)
            sum += internal.rgb[(static_cast<size_t>(y * k + dy) * static_cast<size_t>(iw) + static_cast<size_t>(x * k + dx)) * 3 + static_cast<size_t>(ch)];
        out.rgb[out.index(x, y) + static_cast<size_t>(ch)] = static_cast<uint8_t>((sum + n / 2) / n);
      }
}

void AccumulateNormals(std::span<const Vec3f> positions, std::span<const std::array<uint32_t, 3>> triangles,
                       std::vector<Vec3f>& normals) {
  normals.assign(positions.size(), Vec3f{});
  for (const auto& t : triangles) {
    const Vec3f p0 = positions[t[0]], p1 = positions[t[1]], p2 = positions[t[2]];
    const Vec3f face = Cross(p1 - p0, p2 - p0);
    normals[t[0]] += face;
    normals[t[1]] += face;
    normals[t[2]] += face;
  }
}

void ShadeAndProject(std::span<const Vec3f> positions, std::span<const Vec3f> normals, std::span<const ColorF> colors,
                     const Camera& cam, const Lighting& lighting, int width, int height, std::vector<ScreenVertex>& out) {
  const Vec3f light = Normalized(lighting.direction);
  const Vec3f forward = Normalized(cam.target - cam.eye);
  const Vec3f right = Normalized(Cross(forward, cam.up));
  const Vec3f up = Cross(right, forward);
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float focal = static_cast<float>(0.5 * h / std::tan(cam.fov_y_degrees * 0.5 * 3.14159265358979323846 / 180.0));
  constexpr float kNear = 1e-3f, kLimit = 1e6f;
  const size_t n = positions.size();
  out.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3f rel = positions[i] - cam.eye;
    const float zc = Dot(rel, forward);
    ScreenVertex& s = out[i];
    s.visible = zc > kNear;
    if (!s.visible) continue;
    s.inv_depth = 1.0f / zc;
    s.x = 0.5f * w + Dot(rel, right) * focal * s.inv_depth;
    s.y = 0.5f * h - Dot(rel, up) * focal * s.inv_depth;
    s.visible = std::fabs(s.x) < kLimit && std::fabs(s.y) < kLimit;
    Snap(s);
    const float lit = lighting.ambient + lighting.diffuse * std::max(0.0f, Dot(Normalized(normals[i]), light));
    const ColorF c = colors[i];
    s.r = 255.0f * c.r * lit;
    s.g = 255.0f * c.g * lit;
    s.b = 255.0f * c.b * lit;
  }
}

}  // namespace fba::render
