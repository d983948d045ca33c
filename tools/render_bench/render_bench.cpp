// Usage: fba-render-bench [--size WxH] [--frames N] [--poses DIR]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include "fba/render/face_shapes.h"
#include "fba/render/renderer.h"
#include "fba/video/png.h"

using namespace fba;

namespace {

// Process CPU time: the machine is shared, so wall time alone overstates the cost.
double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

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
  std::string poses;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &width, &height);
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--poses") && i + 1 < argc) poses = argv[++i];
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
  const double c0 = CpuSeconds();
  for (int i = 0; i < frames; ++i) {
    FapFrame f = Expression(1 + i % 6);
    f.expression.intensity1 = 20 + i % 40;
    renderer->Render(f, img);
  }
  const double cpu = CpuSeconds() - c0;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("render %dx%d: %d frames, wall %.3f s (%.1f frames/s), cpu %.3f s (%.1f frames/s)\n", width, height,
              frames, s, frames / s, cpu, frames / cpu);
  return 0;
}
