#include "fba/body/body_metrics.h"

#include <algorithm>
#include <cmath>

#include "fba/body/pose.h"

namespace fba::body {
namespace {

struct Accumulator {
  double max = 0, sum_sq = 0;
  size_t max_frame = 0, n = 0;
  void Add(double v, size_t frame) {
    if (v > max) {
      max = v;
      max_frame = frame;
    }
    sum_sq += v * v;
    ++n;
  }
  MaxRms Done() const { return {max, n ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0, max_frame}; }
};

}  // namespace

BodyTrackError CompareBodyTracks(const BapTrack& a, const BapTrack& b, const Humanoid& h, AxisSigns signs) {
  BodyTrackError e;
  e.frames_a = a.frames.size();
  e.frames_b = b.frames.size();
  e.frames_compared = std::min(e.frames_a, e.frames_b);
  for (const BapTrack* t : {&a, &b})
    for (const BapFrame& f : t->frames)
      for (int bap = 1; bap <= kNumStandardBaps; ++bap) e.active[static_cast<size_t>(bap - 1)] |= f.has(bap);
  std::vector<Accumulator> baps(kNumStandardBaps), joints(static_cast<size_t>(h.size())), sites(h.end_effectors().size());
  Accumulator all_joints, all_sites;
  BapHold hold_a, hold_b;
  BodyPose pose_a, pose_b;
  for (size_t i = 0; i < e.frames_compared; ++i) {
    const BodyAngles x = AnglesOfFrame(a, hold_a.Apply(a.frames[i])), y = AnglesOfFrame(b, hold_b.Apply(b.frames[i]));
    for (int bap = 1; bap <= kNumStandardBaps; ++bap) {
      if (!e.active[static_cast<size_t>(bap - 1)]) continue;
      const BapInfo& info = Bap(bap);
      const double d = info.kind == BapKind::kRotation
                           ? Degrees(std::fabs(x.radians[static_cast<size_t>(bap - 1)] - y.radians[static_cast<size_t>(bap - 1)]))
                           : std::fabs(x.translation[info.axis - 4] - y.translation[info.axis - 4]) / kMetresPerTranslationUnit;
      baps[static_cast<size_t>(bap - 1)].Add(d, i);
    }
    ComputePose(h, x, signs, pose_a);
    ComputePose(h, y, signs, pose_b);
    for (int k = 0; k < h.size(); ++k) {
      const double d = Degrees(AngleOf(h.LocalRotation(k, x.radians, signs).transpose() * h.LocalRotation(k, y.radians, signs)));
      joints[static_cast<size_t>(k)].Add(d, i);
      all_joints.Add(d, i);
    }
    const auto effectors = h.end_effectors();
    for (size_t s = 0; s < effectors.size(); ++s) {
      const double d = 100 * (pose_a.SitePosition(h, effectors[s]) - pose_b.SitePosition(h, effectors[s])).norm();
      sites[s].Add(d, i);
      all_sites.Add(d, i);
    }
  }
  for (int bap = 0; bap < kNumStandardBaps; ++bap) e.per_bap[static_cast<size_t>(bap)] = baps[static_cast<size_t>(bap)].Done();
  for (const Accumulator& j : joints) e.per_joint.push_back(j.Done());
  for (const Accumulator& s : sites) e.per_end_effector.push_back(s.Done());
  e.joint_degrees = all_joints.Done();
  e.end_effector_cm = all_sites.Done();
  return e;
}

Result<BvhMotionError> CompareBvhMotions(const Bvh& a, const Bvh& b) {
  if (a.joints.size() != b.joints.size()) return InvalidArgument("the two BVH files have different skeletons (joint counts differ)");
  for (size_t i = 0; i < a.joints.size(); ++i)
    if (a.joints[i].name != b.joints[i].name || a.joints[i].channels != b.joints[i].channels || a.joints[i].parent != b.joints[i].parent)
      return InvalidArgument("the two BVH files have different skeletons (joint " + std::to_string(i) + ": '" + a.joints[i].name +
                             "' and '" + b.joints[i].name + "')");
  BvhMotionError e;
  e.frames_compared = std::min(a.frames(), b.frames());
  e.rest_height = BvhRestHeight(a);
  std::vector<Accumulator> joints(a.joints.size());
  Accumulator all, root;
  for (size_t f = 0; f < e.frames_compared; ++f) {
    for (size_t i = 0; i < a.joints.size(); ++i) {
      const BvhJoint& j = a.joints[i];
      if (j.end_site || j.RotationOrder().empty()) continue;
      const double d = Degrees(AngleOf(BvhLocalRotation(j, a.frame(f)).transpose() * BvhLocalRotation(b.joints[i], b.frame(f))));
      joints[i].Add(d, f);
      if (d > all.max) e.worst_joint = j.name;
      all.Add(d, f);
    }
    root.Add((BvhLocalTranslation(a.joints[0], a.frame(f)) - BvhLocalTranslation(b.joints[0], b.frame(f))).norm(), f);
  }
  for (const Accumulator& j : joints) e.per_joint.push_back(j.Done());
  e.rotation_degrees = all.Done();
  e.root_position = root.Done();
  return e;
}

}  // namespace fba::body
