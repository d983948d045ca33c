// Usage: fba-body-render-bench [--size WxH] [--frames N] [--face] [TRACK.bap|TRACK.bvh]
//   frames per second of the body renderer (forward kinematics, posing the capsules, lighting,
//   projection and the z-buffered raster; no video encode), single thread, process CPU time.
//   Without a track: a built-in walk, two strides (hips, knees, ankles, shoulders and elbows
//   swinging at 1 Hz, the root travelling 2.8 m, as far as the corpus walk goes), played in a
//   loop. --face: with the default face on the neck.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include "fba/bap_file.h"
#include "fba/body/bvh.h"
#include "fba/body/bvh_convert.h"
#include "fba/body_render/body_renderer.h"
#include "fba/render/face_model.h"
#include "tools/cpu_clock.h"

using namespace fba;

namespace {

int BapOf(const char* name) { return BapNumberByName(name).value_or(1); }

BapTrack WalkingCycle(int frames) {
  BapTrack t;
  t.fps = 25;
  for (int i = 0; i < frames; ++i) {
    const double phase = 2 * body::kPi * i / 25.0;
    const auto rad = [](double degrees) { return static_cast<int32_t>(std::lround(degrees * body::kPi / 180 * 1e5)); };
    BapFrame f;
    f.frame_number = i;
    f.set(BapOf("l_hip_flexion"), rad(25 * std::sin(phase)));
    f.set(BapOf("r_hip_flexion"), rad(-25 * std::sin(phase)));
    f.set(BapOf("l_knee_flexion"), rad(30 + 30 * std::sin(phase - 1.2)));
    f.set(BapOf("r_knee_flexion"), rad(30 - 30 * std::sin(phase - 1.2)));
    f.set(BapOf("l_ankle_flexion"), rad(10 * std::sin(phase + 0.5)));
    f.set(BapOf("r_ankle_flexion"), rad(-10 * std::sin(phase + 0.5)));
    f.set(BapOf("l_shoulder_flexion"), rad(-20 * std::sin(phase)));
    f.set(BapOf("r_shoulder_flexion"), rad(20 * std::sin(phase)));
    f.set(BapOf("l_elbow_flexion"), rad(20 + 10 * std::sin(phase)));
    f.set(BapOf("r_elbow_flexion"), rad(20 - 10 * std::sin(phase)));
    f.set(183, static_cast<int32_t>(std::lround(1400.0 * i / 25.0)));  // forward at 1.4 m/s, mm
    t.frames.push_back(f);
  }
  return t;
}

bool HasSuffix(const std::string& s, const char* suffix) {
  const size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  int width = 512, height = 512, frames = 500;
  bool with_face = false;
  std::string input;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &width, &height);
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--face")) with_face = true;
    else input = argv[i];
  }
  const body::Humanoid& h = body::Humanoid::Default();
  BapTrack track;
  if (input.empty()) {
    track = WalkingCycle(50);
  } else if (HasSuffix(input, ".bvh")) {
    auto bvh = body::ReadBvhFile(input);
    auto map = bvh.ok() ? body::GuessJointMap(bvh->bvh, h) : Result<body::JointMap>(bvh.status());
    auto bap = map.ok() ? body::BvhToBap(bvh->bvh, *map, h) : Result<body::BvhToBapResult>(map.status());
    if (!bap.ok()) {
      std::fprintf(stderr, "%s\n", bap.status().message().c_str());
      return 1;
    }
    track = std::move(bap->track);
  } else {
    auto bap = ReadBapFile(input);
    if (!bap.ok()) {
      std::fprintf(stderr, "%s\n", bap.status().message().c_str());
      return 1;
    }
    track = std::move(bap->track);
  }
  if (track.frames.empty()) return 1;
  const render::Box3 box = render::MotionBounds(h, track, body::AxisSigns::kTable);
  render::BodyRenderOptions options;
  options.width = width;
  options.height = height;
  options.floor_area = box;
  std::optional<render::FaceModel> face;
  if (with_face) face = render::DefaultFace();
  auto renderer = render::BodyRenderer::Create(h, render::FramingBodyCamera(box, static_cast<double>(width) / height), options,
                                               std::move(face));
  if (!renderer.ok()) {
    std::fprintf(stderr, "%s\n", renderer.status().message().c_str());
    return 1;
  }
  render::FigurePlayer player(*renderer, track.angle_unit);
  render::Image img;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = fba::cli::ProcessCpuSeconds();
  for (int i = 0; i < frames; ++i) player.Render(nullptr, &track.frames[static_cast<size_t>(i) % track.frames.size()], img);
  const double cpu = fba::cli::ProcessCpuSeconds() - c0;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("body render %dx%d%s (%zu triangles): %d frames, wall %.3f s (%.1f frames/s), cpu %.3f s (%.1f frames/s)\n",
              width, height, with_face ? " with the face" : "", renderer->triangle_count(), frames, s, frames / s, cpu,
              frames / cpu);
  return 0;
}
