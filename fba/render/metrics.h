// Picture and geometry metrics between two renders: PSNR and SSIM on luma, the absolute
// difference as a heat map, a three-panel side-by-side picture, and vertex displacement error.
// (FAP-domain error between tracks lives in fba/track_metrics.h, in fba_core.)
#pragma once

#include <string>
#include <vector>

#include "fba/render/face_model.h"
#include "fba/render/image.h"
#include "fba/status.h"

namespace fba::render {

// BT.601 luma, 0.299 R + 0.587 G + 0.114 B, one float per pixel.
std::vector<float> Luma(const Image& image);

// PSNR of b against a on luma, in dB, peak 255; +infinity when the pictures are identical.
Result<double> Psnr(const Image& a, const Image& b);

// Mean SSIM on luma over 8x8 windows stepped by 4 pixels (uniform window; constants
// K1 = 0.01, K2 = 0.03, L = 255 from Wang et al. 2004). 1 for identical pictures. Pictures
// smaller than 8 pixels on a side use one window covering them.
Result<double> Ssim(const Image& a, const Image& b);

// "inf" for an infinite PSNR, else the value with two decimals.
std::string FormatPsnr(double db);

// Per-pixel |luma(a) - luma(b)| as a heat map: black (equal) through red and yellow to white
// (a difference of 64 or more luma levels).
Result<Image> DifferenceHeatMap(const Image& a, const Image& b);

// Three panels left to right: a, b and their difference heat map.
Result<Image> SideBySide(const Image& a, const Image& b);

struct VertexError {
  double max = 0;  // largest vertex distance, model units
  double rms = 0;  // root mean square over vertices
};
Result<VertexError> VertexDisplacement(const std::vector<Vec3f>& a, const std::vector<Vec3f>& b);

}  // namespace fba::render
