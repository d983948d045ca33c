// Usage: fba-render-bench [--size WxH] [--frames N] [--poses DIR] [--encode-to DIR]
//   default: frames per second of deformation + rasterization, single thread;
//   --encode-to DIR: also the cost of each video encoder on 100 frames (files left in DIR);
//   --poses DIR: one picture per archetypal expression and a contact sheet.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "fba/render/face_shapes.h"
#include "fba/render/renderer.h"
#include "fba/video/png.h"
#include "fba/video/video_writer.h"
#include "tools/cpu_clock.h"

using namespace fba;

namespace {

FapFrame Expression(int e) {
  FapFrame f;
  f.mask.set(1);
  f.expression.select1 = e;
  f.expression.intensity1 = 63;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  int width = 512, height = 512, frames = 500;
  std::string poses, out_dir;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &width, &height);
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--poses") && i + 1 < argc) poses = argv[++i];
    else if (!std::strcmp(argv[i], "--encode-to") && i + 1 < argc) out_dir = argv[++i];
  }
  render::RenderOptions options;
  options.width = width;
  options.height = height;
  auto renderer = render::Renderer::Create(render::DefaultFace(), options);
  if (!renderer.ok()) {
    std::fprintf(stderr, "%s\n", renderer.status().message().c_str());
    return 1;
  }
  if (!poses.empty()) {
    // One picture per expression and a contact sheet of all seven (4 x 2).
    render::Image sheet(4 * width, 2 * height);
    for (int e = 0; e < kNumExpressions; ++e) {
      const render::Image img = renderer->Render(Expression(e));
      const std::string path = poses + "/" + std::string(ExpressionName(e)) + ".png";
      if (!video::WritePng(path, img).ok()) return 1;
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) sheet.put((e % 4) * width + x, (e / 4) * height + y, img.at(x, y));
    }
    return video::WritePng(poses + "/sheet.png", sheet).ok() ? 0 : 1;
  }
  render::Image img;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = fba::cli::ProcessCpuSeconds();
  for (int i = 0; i < frames; ++i) {
    FapFrame f = Expression(1 + i % 6);
    f.expression.intensity1 = 20 + i % 40;
    renderer->Render(f, img);
  }
  const double cpu = fba::cli::ProcessCpuSeconds() - c0;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("render %dx%d: %d frames, wall %.3f s (%.1f frames/s), cpu %.3f s (%.1f frames/s)\n", width, height,
              frames, s, frames / s, cpu, frames / cpu);

  // The encoders beside it: the same kind of frames, rendered beforehand, encoded alone.
  if (!out_dir.empty()) {
    std::vector<render::Image> clip;
    for (int i = 0; i < 100; ++i) {
      FapFrame f = Expression(1 + (i / 20) % 6);
      f.expression.intensity1 = 10 + (i % 20) * 2;
      f.set(49, 400 * (i % 25) - 5000);
      clip.push_back(renderer->Render(f));
    }
    struct Target {
      const char* label;
      std::string path;
      video::VideoOptions options;
    };
    video::VideoOptions part2;
    part2.force_mpeg4 = true;
    const Target targets[] = {{"mp4 (libx264 if present)", out_dir + "/bench.mp4", {}},
                              {"mp4 (MPEG-4 Part 2)", out_dir + "/bench_part2.mp4", part2},
                              {"y4m", out_dir + "/bench.y4m", {}},
                              {"png folder", out_dir + "/bench_png/", {}}};
    for (const Target& t : targets) {
      const auto w0 = std::chrono::steady_clock::now();
      const double e0 = fba::cli::ProcessCpuSeconds();
      auto writer = video::VideoWriter::Open(t.path, width, height, 25, t.options);
      if (!writer.ok()) {
        std::fprintf(stderr, "%s\n", writer.status().message().c_str());
        return 1;
      }
      for (const render::Image& img : clip)
        if (!(*writer)->Write(img).ok()) return 1;
      if (!(*writer)->Close().ok()) return 1;
      const double ecpu = fba::cli::ProcessCpuSeconds() - e0;
      const double ewall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
      std::printf("encode %-26s %s: 100 frames, wall %.3f s (%.1f frames/s), cpu %.3f s (%.1f frames/s)\n", t.label,
                  (*writer)->encoder_name().c_str(), ewall, 100 / ewall, ecpu, 100 / ecpu);
    }
  }
  return 0;
}
