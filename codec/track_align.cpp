#include "codec/track_align.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

namespace fba::codec {
namespace {

std::string Rate(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", fps);
  return buf;
}

template <class Frame>
void HoldUntil(std::vector<Frame>& frames, size_t length) {
  Frame held = frames.back();
  if constexpr (std::is_same_v<Frame, FapFrame>) {  // the one-frame flags belong to the frame that had them
    held.viseme.def = 0;
    held.expression.init_face = 0;
    held.expression.def = 0;
  }
  while (frames.size() < length) {
    held.frame_number = static_cast<int64_t>(frames.size());
    frames.push_back(held);
  }
}

}  // namespace

AlignedTracks AlignBodyToFace(const FapTrack& face, const BapTrack& body, const std::string& face_name,
                              const std::string& body_name) {
  AlignedTracks out;
  out.face = face;
  out.body = body;
  out.body.fps = face.fps;
  out.body.frames.clear();
  if (face.frames.empty() || body.frames.empty() || !(face.fps > 0) || !(body.fps > 0)) return out;
  if (body.fps == face.fps) {
    out.body.frames = body.frames;
  } else {
    // Nearest frame in time: body frame round(i * fps_body / fps_face) for face-rate frame i.
    const double ratio = body.fps / face.fps;
    const size_t count = std::max<size_t>(1, static_cast<size_t>(std::llround(static_cast<double>(body.frames.size()) / ratio)));
    for (size_t i = 0; i < count; ++i) {
      const size_t src = std::min(body.frames.size() - 1, static_cast<size_t>(std::llround(static_cast<double>(i) * ratio)));
      out.body.frames.push_back(body.frames[src]);
    }
    out.warnings.push_back(body_name + ": resampled from " + Rate(body.fps) + " to " + Rate(face.fps) +
                           " frames/s (the rate of " + face_name + "; nearest frame): " +
                           std::to_string(body.frames.size()) + " -> " + std::to_string(count) + " frames");
  }
  const size_t length = std::max(out.face.frames.size(), out.body.frames.size());
  if (out.face.frames.size() < length)
    out.warnings.push_back(face_name + ": " + std::to_string(out.face.frames.size()) + " frames, the body " +
                           std::to_string(length) + ": the face holds its last frame to the end");
  if (out.body.frames.size() < length)
    out.warnings.push_back(body_name + ": " + std::to_string(out.body.frames.size()) + " frames, the face " +
                           std::to_string(length) + ": the body holds its last frame to the end");
  for (size_t i = 0; i < out.face.frames.size(); ++i) out.face.frames[i].frame_number = static_cast<int64_t>(i);
  for (size_t i = 0; i < out.body.frames.size(); ++i) out.body.frames[i].frame_number = static_cast<int64_t>(i);
  HoldUntil(out.face.frames, length);
  HoldUntil(out.body.frames, length);
  return out;
}

}  // namespace fba::codec
