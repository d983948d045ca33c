// Every other exported library at once: synthesis, the rasterizer and the video writer
// (whose FFmpeg dependency the package must bring along).
#include <cstdio>

#include "fba/render/face_model.h"
#include "fba/render/renderer.h"
#include "fba/video/video_writer.h"
#include "synthesis/synthesize.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  fba::synthesis::EmotionRequest joy;
  joy.name = "joy";
  auto track = fba::synthesis::SynthesizeTimeline(fba::synthesis::SingleEmotionTimeline(joy, 0.4), {});
  if (!track.ok()) return std::fprintf(stderr, "%s\n", track.status().message().c_str()), 1;
  fba::render::RenderOptions options;
  options.width = options.height = 32;
  auto renderer = fba::render::Renderer::Create(fba::render::DefaultFace(), options);
  auto video = fba::video::VideoWriter::Open(argv[1], 32, 32, track->fps);
  if (!renderer.ok() || !video.ok()) return 1;
  fba::render::Image image;
  for (const fba::FapFrame& frame : track->frames) {
    renderer->Render(frame, image);
    if (!(*video)->Write(image).ok()) return 1;
  }
  if (!(*video)->Close().ok()) return 1;
  std::printf("%lld frames of joy rendered\n", static_cast<long long>((*video)->frames_written()));
  return (*video)->frames_written() == static_cast<int64_t>(track->frames.size()) && !track->frames.empty() ? 0 : 1;
}
