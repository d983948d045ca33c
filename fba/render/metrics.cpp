#include "fba/render/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fba::render {
namespace {

Status SameSize(const Image& a, const Image& b, const char* what) {
  if (a.width != b.width || a.height != b.height || a.empty())
    return InvalidArgument(std::string(what) + ": pictures must be the same non-empty size (" + std::to_string(a.width) +
                           "x" + std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                           std::to_string(b.height) + ")");
  return Status::Ok();
}

}  // namespace

std::vector<float> Luma(const Image& image) {
  std::vector<float> y(static_cast<size_t>(image.width) * static_cast<size_t>(image.height));
  for (size_t i = 0; i < y.size(); ++i)
    y[i] = 0.299f * image.rgb[3 * i] + 0.587f * image.rgb[3 * i + 1] + 0.114f * image.rgb[3 * i + 2];
  return y;
}

Result<double> Psnr(const Image& a, const Image& b) {
  FBA_RETURN_IF_ERROR(SameSize(a, b, "PSNR"));
  const std::vector<float> ya = Luma(a), yb = Luma(b);
  double sum = 0;
  for (size_t i = 0; i < ya.size(); ++i) {
    const double d = static_cast<double>(ya[i]) - yb[i];
    sum += d * d;
  }
  if (sum == 0) return std::numeric_limits<double>::infinity();
  const double mse = sum / static_cast<double>(ya.size());
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

Result<double> Ssim(const Image& a, const Image& b) {
  FBA_RETURN_IF_ERROR(SameSize(a, b, "SSIM"));
  const std::vector<float> ya = Luma(a), yb = Luma(b);
  const int w = a.width, h = a.height;
  const int win_w = std::min(8, w), win_h = std::min(8, h);
  constexpr double kC1 = (0.01 * 255) * (0.01 * 255), kC2 = (0.03 * 255) * (0.03 * 255);
  double total = 0;
  int windows = 0;
  for (int y0 = 0; y0 + win_h <= h; y0 += 4) {
    for (int x0 = 0; x0 + win_w <= w; x0 += 4) {
      double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
      for (int y = y0; y < y0 + win_h; ++y)
        for (int x = x0; x < x0 + win_w; ++x) {
          const size_t i = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
          const double pa = ya[i], pb = yb[i];
          sa += pa;
          sb += pb;
          saa += pa * pa;
          sbb += pb * pb;
          sab += pa * pb;
        }
      const double n = static_cast<double>(win_w * win_h);
      const double ma = sa / n, mb = sb / n;
      const double va = std::max(0.0, saa / n - ma * ma), vb = std::max(0.0, sbb / n - mb * mb);
      const double cov = sab / n - ma * mb;
      total += ((2 * ma * mb + kC1) * (2 * cov + kC2)) / ((ma * ma + mb * mb + kC1) * (va + vb + kC2));
      ++windows;
    }
  }
  return total / windows;
}

std::string FormatPsnr(double db) {
  if (std::isinf(db)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", db);
  return buf;
}

Result<Image> DifferenceHeatMap(const Image& a, const Image& b) {
  FBA_RETURN_IF_ERROR(SameSize(a, b, "difference"));
  const std::vector<float> ya = Luma(a), yb = Luma(b);
  Image out(a.width, a.height);
  for (size_t i = 0; i < ya.size(); ++i) {
    // 0..1 over 0..64 luma levels: black -> red -> yellow -> white.
    const float k = std::min(1.0f, std::fabs(ya[i] - yb[i]) / 64.0f);
    const float r = std::min(1.0f, 3 * k), g = std::clamp(3 * k - 1, 0.0f, 1.0f), bl = std::clamp(3 * k - 2, 0.0f, 1.0f);
    out.rgb[3 * i] = static_cast<uint8_t>(std::lround(255 * r));
    out.rgb[3 * i + 1] = static_cast<uint8_t>(std::lround(255 * g));
    out.rgb[3 * i + 2] = static_cast<uint8_t>(std::lround(255 * bl));
  }
  return out;
}

Result<Image> SideBySide(const Image& a, const Image& b) {
  FBA_ASSIGN_OR_RETURN(Image heat, DifferenceHeatMap(a, b));
  Image out(3 * a.width, a.height);
  const size_t row = static_cast<size_t>(a.width) * 3;
  for (int y = 0; y < a.height; ++y) {
    uint8_t* dst = out.rgb.data() + static_cast<size_t>(y) * row * 3;
    const size_t src = static_cast<size_t>(y) * row;
    std::copy_n(a.rgb.data() + src, row, dst);
    std::copy_n(b.rgb.data() + src, row, dst + row);
    std::copy_n(heat.rgb.data() + src, row, dst + 2 * row);
  }
  return out;
}

Result<VertexError> VertexDisplacement(const std::vector<Vec3f>& a, const std::vector<Vec3f>& b) {
  if (a.size() != b.size() || a.empty())
    return InvalidArgument("vertex error: meshes must have the same non-zero vertex count (" + std::to_string(a.size()) +
                           " vs " + std::to_string(b.size()) + ")");
  VertexError e;
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double d = Length(a[i] - b[i]);
    e.max = std::max(e.max, d);
    sum += d * d;
  }
  e.rms = std::sqrt(sum / static_cast<double>(a.size()));
  return e;
}

}  // namespace fba::render
