// What `fba demo` and `fba demo --analysis` share: the stream settings, the side-by-side render.
#pragma once

#include <cmath>
#include <string>

#include "fba/fap_track.h"

namespace fba::cli {

inline constexpr int kDemoQuant = 4;   // visually lossless on the default face at 256x256 (see fba bench)
inline constexpr int kDemoSide = 320;  // each of the three panels

struct RenderQuality {
  double mean_psnr = 0, min_psnr = INFINITY, mean_ssim = 0, min_ssim = 1;
  std::string encoder;
};

// Renders a and b on the default face into an MP4 of three panels, a | b | difference, and
// measures how alike they look.
RenderQuality RenderSideBySide(const FapTrack& a, const FapTrack& b, const std::string& path);

// `fba demo --analysis`: landmarks (the file, or when it is empty or absent a track synthesised
// and measured here) -> analysis -> recognition -> what Figure 1 sends -> encode -> decode ->
// render estimate | sent | difference; writes into output_dir and prints the figures.
void RunAnalysisDemo(const std::string& output_dir, const std::string& landmarks);

}  // namespace fba::cli
