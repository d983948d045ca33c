// Pieces the render and compare commands share between faces (cmd_render.cpp) and bodies
// (cmd_body.cpp): the --size option, the progress bar, the pacing of --realtime and the
// preparation of standard output for a Y4M pipe.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>

#include "fba/render/image.h"
#include "fba/render/metrics.h"
#include "fba/render/renderer.h"
#include "tools/commands.h"

namespace fba::cli {

struct Size {
  int width = 512, height = 512;
};

inline Size ParseSize(const std::string& text) {
  Size s;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &s.width, &x, &s.height, &extra) != 3 || (x != 'x' && x != 'X') ||
      s.width < 1 || s.height < 1 || s.width > render::kMaxImageSide || s.height > render::kMaxImageSide)
    throw CliError("--size '" + text + "': expected WxH with each side 1.." + std::to_string(render::kMaxImageSide));
  return s;
}

// A progress bar on stderr, only when stderr is a terminal; a frame count when the total is
// not known (0) or is passed.
class Progress {
 public:
  Progress(const char* label, size_t total) : label_(label), total_(total), enabled_(isatty(2) && total != 1) {}
  void Update(size_t done) {
    if (!enabled_) return;
    if (total_ == 0 || done > total_) {
      if (done % 25 == 0) std::fprintf(stderr, "\r%s %zu frames", label_, done);
      last_ = 0;
      return;
    }
    const int percent = static_cast<int>(100 * done / total_);
    if (percent == last_) return;
    last_ = percent;
    const int filled = percent * 30 / 100;
    std::fprintf(stderr, "\r%s [%.*s%.*s] %3d%% %zu/%zu", label_, filled, "##############################", 30 - filled,
                 "..............................", percent, done, total_);
    std::fflush(stderr);
  }
  ~Progress() {
    if (enabled_ && last_ >= 0) std::fprintf(stderr, "\n");
  }

 private:
  const char* label_;
  size_t total_;
  bool enabled_;
  int last_ = -1;
};

// Holds each frame back until its time (frame k at k / fps after the first), for a live
// player downstream; a renderer that falls behind is never made to wait.
class Pacer {
 public:
  void Wait(int64_t index, double fps) {
    const auto now = std::chrono::steady_clock::now();
    if (index == 0) start_ = now;
    const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(static_cast<double>(index) / fps));
    if (due > now) std::this_thread::sleep_until(due);
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// For `-o -`: refuses a terminal, and makes a reader that goes away (a closed player) end the
// render quietly: the write error (EPIPE) instead of the signal.
inline void PrepareVideoOnStdout() {
  if (isatty(STDOUT_FILENO))
    throw CliError("-o -: standard output is a terminal; pipe the Y4M into a player (| ffplay -) or a file");
  std::signal(SIGPIPE, SIG_IGN);
}

// Luma PSNR and SSIM of picture pairs, over a compare run: the mean PSNR from the mean MSE.
class PictureComparison {
 public:
  struct Frame {
    double psnr = 0, ssim = 0;
  };
  Frame Add(const render::Image& a, const render::Image& b) {
    const Frame f{ValueOrThrow(render::Psnr(a, b)), ValueOrThrow(render::Ssim(a, b))};
    mse_sum_ += std::isinf(f.psnr) ? 0.0 : 255.0 * 255.0 / std::pow(10.0, f.psnr / 10.0);
    min_psnr_ = std::min(min_psnr_, f.psnr);
    ssim_sum_ += f.ssim;
    min_ssim_ = std::min(min_ssim_, f.ssim);
    ++count_;
    return f;
  }
  void Print(Size size) const {
    if (count_ == 0) return;
    const double mean_mse = mse_sum_ / static_cast<double>(count_);
    const double mean_psnr = mean_mse == 0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mean_mse);
    std::printf("psnr (luma, %dx%d): mean %s dB (from the mean MSE), min %s dB\n", size.width, size.height,
                render::FormatPsnr(mean_psnr).c_str(), render::FormatPsnr(min_psnr_).c_str());
    std::printf("ssim (luma, 8x8 windows): mean %.6f, min %.6f\n", ssim_sum_ / static_cast<double>(count_), min_ssim_);
  }

 private:
  double mse_sum_ = 0, min_psnr_ = INFINITY, ssim_sum_ = 0, min_ssim_ = 1;
  size_t count_ = 0;
};

}  // namespace fba::cli
