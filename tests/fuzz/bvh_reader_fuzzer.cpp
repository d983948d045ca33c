// Fuzz target: the BVH reader, and what the CLI does with what it reads. Any bytes must give a
// motion or a clean one-line error naming the source; a motion that was read must survive
// write -> read with the same skeleton, frame count and (to the writer's six decimals) values;
// and, when a built-in joint map fits it, its first frames must convert to BAPs and back without
// a crash (an error is allowed: a skeleton can be unusable, e.g. bones of zero length).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fba/body/bvh.h"
#include "fba/body/bvh_convert.h"

namespace {

void Check(bool ok) {
  if (!ok) std::abort();
}

bool OneLine(const fba::Status& s) { return !s.message().empty() && s.message().find('\n') == std::string::npos; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto first = fba::body::ReadBvhText(text, {.source_name = "f.bvh"});
  if (!first.ok()) {
    Check(OneLine(first.status()) && first.status().message().rfind("f.bvh:", 0) == 0);
    return 0;
  }
  const fba::body::Bvh& bvh = first->bvh;
  auto again = fba::body::ReadBvhText(fba::body::WriteBvhText(bvh));
  Check(again.ok());
  const fba::body::Bvh& b = again->bvh;
  Check(b.joints.size() == bvh.joints.size() && b.channel_count == bvh.channel_count && b.frames() == bvh.frames());
  for (size_t i = 0; i < bvh.joints.size(); ++i)
    Check(b.joints[i].name == bvh.joints[i].name && b.joints[i].channels == bvh.joints[i].channels &&
          b.joints[i].parent == bvh.joints[i].parent && b.joints[i].end_site == bvh.joints[i].end_site);
  for (size_t i = 0; i < bvh.motion.size(); ++i)
    Check(std::fabs(b.motion[i] - bvh.motion[i]) <= 5e-7 + 1e-12 * std::fabs(bvh.motion[i]));

  const fba::body::Humanoid& h = fba::body::Humanoid::Default();
  auto map = fba::body::GuessJointMap(bvh, h);
  if (!map.ok()) {
    Check(OneLine(map.status()));
    return 0;
  }
  fba::body::Bvh clip = bvh;  // a few frames are enough to reach every code path
  if (clip.frames() > 8) clip.motion.resize(8 * static_cast<size_t>(clip.channel_count));
  auto bap = fba::body::BvhToBap(clip, *map, h);
  if (!bap.ok()) {
    Check(OneLine(bap.status()));
    return 0;
  }
  if (bap->track.frames.empty()) return 0;
  auto back = fba::body::BapToBvh(bap->track, clip, *map, h);
  if (!back.ok()) Check(OneLine(back.status()));
  return 0;
}
