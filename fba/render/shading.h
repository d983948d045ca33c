// The steps every picture of the reference rasterizer shares, whatever it shows (a face, a body,
// both): a vertical gradient background, vertex normals from triangles, and per-vertex lighting
// (one directional light plus ambient) with the perspective projection into ScreenVertex. The
// face Renderer and the body renderer (fba/body_render/) both call these, so their pictures are
// lit and projected alike. Deterministic: fixed operation order, no fused multiply-add.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "fba/render/face_model.h"
#include "fba/render/image.h"
#include "fba/render/raster.h"

namespace fba::render {

struct Camera {
  Vec3f eye{0, 0, 8};
  Vec3f target{0, 0, 0};
  Vec3f up{0, 1, 0};
  double fov_y_degrees = 20;
};

struct Lighting {
  Vec3f direction{-0.42f, 0.52f, 0.74f};  // toward the light (normalized when used)
  float ambient = 0.34f, diffuse = 0.78f;
};

// The unit vector, or +z for a zero vector.
Vec3f Normalized(Vec3f v);

// Top-to-bottom colour ramp.
Image GradientBackground(int width, int height, Rgb8 top, Rgb8 bottom);

// Box-filters a k x k supersampled picture down to `out` (internal is k times out's size).
void Downsample(const Image& internal, int k, int width, int height, Image& out);

// Per-vertex normals as the (area-weighted, unnormalized) sum of the adjacent triangles' normals.
void AccumulateNormals(std::span<const Vec3f> positions, std::span<const std::array<uint32_t, 3>> triangles,
                       std::vector<Vec3f>& normals);

// Lights each vertex (normal normalized here) and projects it for a width x height picture seen
// by `camera`. Vertices behind the near plane or absurdly far off screen are marked invisible.
void ShadeAndProject(std::span<const Vec3f> positions, std::span<const Vec3f> normals, std::span<const ColorF> colors,
                     const Camera& camera, const Lighting& lighting, int width, int height, std::vector<ScreenVertex>& out);

}  // namespace fba::render
