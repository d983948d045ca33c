// An 8-bit RGB picture: what the rasterizer produces, what the video writers and the picture
// metrics consume.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fba::render {

struct Rgb8 {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // row-major, 3 bytes per pixel, no padding

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3, 0) {}

  bool empty() const { return width <= 0 || height <= 0; }
  size_t index(int x, int y) const { return (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3; }
  Rgb8 at(int x, int y) const {
    const size_t i = index(x, y);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  void put(int x, int y, Rgb8 c) {
    const size_t i = index(x, y);
    rgb[i] = c.r;
    rgb[i + 1] = c.g;
    rgb[i + 2] = c.b;
  }
  bool operator==(const Image&) const = default;
};

// 64-bit FNV-1a over width, height and pixels: the identity of a render in golden tests.
uint64_t ImageHash(const Image& image);

}  // namespace fba::render
