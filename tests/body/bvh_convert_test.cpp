// BVH <-> BAP on synthetic motion: the humanoid's own skeleton round-trips exactly, the report
// names what has no BAP, and resampling keeps the motion.
#include <gtest/gtest.h>

#include <cmath>

#include "body/body_test_util.h"
#include "fba/body/bvh_convert.h"
#include "fba/body/pose.h"

namespace fba::body {
namespace {

const Humanoid& H() { return Humanoid::Default(); }

// The humanoid skeleton with a few seconds of motion on every joint (smooth, within each dof's
// reach) and a walking root.
Bvh MovingHumanoid(size_t frames) {
  Bvh b = HumanoidSkeleton(H());
  b.frame_time = 1.0 / 30;
  b.motion.assign(frames * static_cast<size_t>(b.channel_count), 0.0);
  for (size_t f = 0; f < frames; ++f) {
    auto v = b.frame(f);
    for (size_t c = 0; c < v.size(); ++c) v[c] = 25 * std::sin(0.1 * static_cast<double>(f) + 0.7 * static_cast<double>(c));
    v[0] = 3.0 * static_cast<double>(f);  // the root drifts: 3 cm per frame along x, 1 along -z
    v[1] = 95.5 + 2 * std::sin(0.3 * static_cast<double>(f));
    v[2] = -1.0 * static_cast<double>(f);
  }
  return b;
}

TEST(BvhConvert, TheHumanoidSkeletonRoundTripsExactly) {
  const Bvh source = MovingHumanoid(40);
  auto map = GuessJointMap(source, H());
  ASSERT_TRUE(map.ok()) << map.status().message();
  EXPECT_EQ(map->name, "hanim");
  auto bap = BvhToBap(source, *map, H());
  ASSERT_TRUE(bap.ok()) << bap.status().message();
  EXPECT_DOUBLE_EQ(bap->report.scale, kHumanoidSkeletonUnit);
  EXPECT_TRUE(bap->report.without_bap.empty());
  EXPECT_TRUE(bap->report.not_in_map.empty());
  EXPECT_EQ(bap->track.frames.size(), 40u);
  EXPECT_EQ(bap->track.fps, 30);
  EXPECT_EQ(bap->track.frames[0].mask.count(), 186u);  // every rotation and the translations
  // Joints with fewer than three dofs cannot hold the arbitrary test rotations: measured.
  bool knee = false;
  for (const auto& r : bap->report.residuals) knee |= r.bvh_joint == "l_knee";
  EXPECT_TRUE(knee);
  // What the BAPs could hold comes back: written again from the BAPs and converted once more,
  // the motion is a fixed point (within the 1e-5 rad and 1 mm steps).
  auto bvh = BapToBvh(bap->track, source, *map, H());
  ASSERT_TRUE(bvh.ok()) << bvh.status().message();
  auto again = BvhToBap(*bvh, *map, H());
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->report.residuals.empty());
  auto twice = BapToBvh(again->track, source, *map, H());
  const auto e = testing::CompareMotions(*bvh, *twice);
  EXPECT_LT(e.max_rotation_degrees, 0.002) << e.worst_joint;
  EXPECT_LT(e.max_root_position, 0.1);  // cm
  // Three-dof joints come back from the first pass already.
  const auto free_joints = testing::CompareMotions(source, *bvh, {"HumanoidRoot", "l_hip", "vl3", "vt3", "skullbase", "sacroiliac"});
  EXPECT_LT(free_joints.max_rotation_degrees, 0.002) << free_joints.worst_joint;
}

TEST(BvhConvert, TheBapTrackPosesTheHumanoidAsTheBvhPosesItsSkeleton) {
  // Joint positions of the BVH skeleton (cm) and of the humanoid posed by the BAPs (m) agree.
  const Bvh source = MovingHumanoid(12);
  auto map = BuiltinJointMap("hanim", H());
  auto bap = BvhToBap(source, *map, H());
  ASSERT_TRUE(bap.ok());
  auto bvh = BapToBvh(bap->track, source, *map, H());
  BapHold hold;
  BodyPose pose;
  for (size_t f = 0; f < bvh->frames(); ++f) {
    ComputePose(H(), AnglesOfFrame(bap->track, hold.Apply(bap->track.frames[f])), AxisSigns::kTable, pose);
    std::vector<Eigen::Matrix3d> G(bvh->joints.size());
    std::vector<Eigen::Vector3d> P(bvh->joints.size());
    for (size_t i = 0; i < bvh->joints.size(); ++i) {
      const BvhJoint& j = bvh->joints[i];
      const Eigen::Matrix3d r = BvhLocalRotation(j, bvh->frame(f));
      const Eigen::Vector3d t = BvhLocalTranslation(j, bvh->frame(f));
      G[i] = j.parent < 0 ? r : G[static_cast<size_t>(j.parent)] * r;
      P[i] = j.parent < 0 ? t : P[static_cast<size_t>(j.parent)] + G[static_cast<size_t>(j.parent)] * t;
      if (j.end_site) continue;
      const int k = *H().Find(j.name);
      EXPECT_LT((pose.position[static_cast<size_t>(k)] - P[i] * kHumanoidSkeletonUnit).norm(), 1e-3) << j.name << " frame " << f;
    }
  }
}

TEST(BvhConvert, ResamplesToTheRequestedRate) {
  const Bvh source = MovingHumanoid(31);  // 1 s at 30 fps
  auto map = BuiltinJointMap("hanim", H());
  ConvertOptions options;
  options.fps = 25;
  auto bap = BvhToBap(source, *map, H(), options);
  ASSERT_TRUE(bap.ok());
  EXPECT_EQ(bap->track.fps, 25);
  EXPECT_EQ(bap->track.frames.size(), 26u);
  // Frame 5 at 0.2 s is source frame 6: the same pose.
  auto exact = BvhToBap(source, *map, H());
  EXPECT_EQ(bap->track.frames[5].values, exact->track.frames[6].values);
  auto back = BapToBvh(bap->track, source, *map, H(), {.signs = AxisSigns::kTable, .scale = {}, .fps = 50});
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->frames(), 51u);
  EXPECT_DOUBLE_EQ(back->frame_time, 0.02);
}

TEST(BvhConvert, RefusesWhatItCannotConvert) {
  Bvh empty = HumanoidSkeleton(H());
  auto map = BuiltinJointMap("hanim", H());
  EXPECT_FALSE(BvhToBap(empty, *map, H()).ok());  // no frames
  Bvh fast = MovingHumanoid(3);
  fast.frame_time = 1.0 / 2000;
  auto r = BvhToBap(fast, *map, H());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("--fps"), std::string::npos);
  Bvh strange = MovingHumanoid(3);
  strange.joints[0].name = "Pelvis";
  auto guess = GuessJointMap(strange, H());
  ASSERT_FALSE(guess.ok());
  EXPECT_EQ(guess.status().message(), "no built-in joint map (cmu, hanim) knows the BVH root 'Pelvis': give one with --joint-map FILE");
  EXPECT_FALSE(BapToBvh(BapTrack{}, empty, *map, H()).ok());
}

}  // namespace
}  // namespace fba::body
