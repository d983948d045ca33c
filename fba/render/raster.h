// Z-buffered, Gouraud-shaded triangle rasterizer with integer edge functions (4 sub-pixel bits,
// top-left fill rule) and back-face culling. Internal to fba_render; the Renderer drives it.
#pragma once

#include <cstdint>
#include <vector>

#include "fba/render/image.h"

namespace fba::render {

// A projected vertex: pixel coordinates (y down), inverse view depth (larger is nearer) and
// an 8-bit-scale colour.
struct ScreenVertex {
  float x = 0, y = 0;
  int64_t sx = 0, sy = 0;  // x, y snapped to 1/16 pixel (set by Snap)
  float inv_depth = 0;
  float r = 0, g = 0, b = 0;
  bool visible = false;  // in front of the near plane and within the coordinate limits
};

// Fills sx, sy from x, y (round to the nearest sub-pixel, halves away from zero).
void Snap(ScreenVertex& v);

class Rasterizer {
 public:
  // Starts a frame: copies `background` into `target` (same size) and clears the depth buffer.
  void Begin(Image& target, const Image& background);
  // Draws a triangle whose vertices are counter-clockwise when seen from its front.
  void Draw(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c);

 private:
  Image* target_ = nullptr;
  std::vector<float> depth_;
};

}  // namespace fba::render
