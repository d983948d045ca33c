// The default humanoid: the H-Anim hierarchy every standard BAP needs, plausible adult
// proportions, and BAP values that turn joints the way the table and the README say.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "fba/body/humanoid.h"
#include "fba/body/pose.h"

namespace fba::body {
namespace {

const Humanoid& H() { return Humanoid::Default(); }

Eigen::Vector3d SiteAt(const BodyPose& pose, const char* site) { return pose.SitePosition(H(), *H().FindSite(site)); }

BodyPose Pose(std::initializer_list<std::pair<int, double>> degrees, AxisSigns signs = AxisSigns::kTable) {
  BodyAngles a;
  for (auto [bap, d] : degrees) a.radians[static_cast<size_t>(bap - 1)] = Radians(d);
  BodyPose pose;
  ComputePose(H(), a, signs, pose);
  return pose;
}

TEST(Humanoid, HasEveryJointTheStandardBapsRotate) {
  EXPECT_EQ(H().size(), 87);
  EXPECT_EQ(H().joint(0).name, "HumanoidRoot");
  std::set<int> seen;
  for (int i = 0; i < H().size(); ++i) {
    const Joint& j = H().joint(i);
    if (i > 0) {
      EXPECT_LT(j.parent, i) << j.name << ": parents come first";
    }
    EXPECT_LE(j.dofs.size(), 3u);
    for (const Dof& d : j.dofs) {
      EXPECT_TRUE(seen.insert(d.bap).second) << "BAP " << d.bap << " in two joints";
      EXPECT_EQ(H().JointOfBap(d.bap), i);
      EXPECT_EQ(std::string(Bap(d.bap).name).rfind(i == 0 ? "HumanoidRoot" : j.name + "_", 0), 0u) << d.bap;
    }
    for (size_t a = 0; a + 1 < j.dofs.size(); ++a) {  // distinct axes, in the joint's sequence order
      const auto pos = [&](Axis x) { return std::find(j.sequence.begin(), j.sequence.end(), x) - j.sequence.begin(); };
      EXPECT_LT(pos(j.dofs[a].axis), pos(j.dofs[a + 1].axis)) << j.name;
    }
  }
  for (int bap = 1; bap <= kNumStandardBaps; ++bap) {
    if (Bap(bap).kind == BapKind::kRotation) EXPECT_TRUE(seen.count(bap)) << "BAP " << bap << " has no joint";
    else EXPECT_EQ(H().JointOfBap(bap), 0) << bap;  // 181-183: HumanoidRoot
  }
  EXPECT_EQ(H().JointOfBap(187), -1);
  // The H-Anim parents the BAP names imply.
  auto parent = [](const char* j) { return H().joint(H().joint(*H().Find(j)).parent).name; };
  EXPECT_EQ(parent("sacroiliac"), "HumanoidRoot");
  EXPECT_EQ(parent("vl5"), "HumanoidRoot");
  EXPECT_EQ(parent("l_hip"), "sacroiliac");
  EXPECT_EQ(parent("vt12"), "vl1");
  EXPECT_EQ(parent("vc7"), "vt1");
  EXPECT_EQ(parent("skullbase"), "vc1");
  EXPECT_EQ(parent("l_sternoclavicular"), "vt1");
  EXPECT_EQ(parent("r_shoulder"), "r_acromioclavicular");
  EXPECT_EQ(parent("l_index1"), "l_index0");
  EXPECT_EQ(parent("l_thumb1"), "l_wrist");
  EXPECT_EQ(parent("r_metatarsal"), "r_midtarsal");
}

TEST(Humanoid, IsAPlausibleAdultStandingOnTheFloor) {
  EXPECT_NEAR(H().height(), 1.78, 0.01);
  auto y = [](const char* j) { return H().joint(*H().Find(j)).center.y(); };
  EXPECT_NEAR(y("l_hip"), 0.935, 0.03);
  EXPECT_NEAR(y("l_knee"), 0.51, 0.03);
  EXPECT_NEAR(y("l_shoulder"), 1.45, 0.03);
  EXPECT_NEAR(y("l_wrist"), 0.90, 0.03);
  double lowest = 1;
  for (const Site& s : H().sites()) lowest = std::min(lowest, s.rest.y());
  EXPECT_GT(lowest, 0.0);
  EXPECT_LT(lowest, 0.02);  // soles just above y = 0
  // Mirror symmetric: every l_ joint has an r_ twin at -x.
  for (const Joint& j : H().joints()) {
    if (j.name.rfind("l_", 0) != 0) {
      if (j.name.rfind("r_", 0) != 0) {
        EXPECT_EQ(j.center.x(), 0.0) << j.name;
      }
      continue;
    }
    const Joint& twin = H().joint(*H().Find("r_" + j.name.substr(2)));
    EXPECT_EQ(twin.center, Eigen::Vector3d(-j.center.x(), j.center.y(), j.center.z())) << j.name;
  }
  // Limbs straight down at rest (see humanoid.cpp).
  for (const char* joint : {"l_hip", "l_knee", "l_shoulder", "l_elbow"}) {
    const Joint& j = H().joint(*H().Find(joint));
    const Eigen::Vector3d bone = (j.bone_end - j.center).normalized();
    EXPECT_NEAR(bone.y(), -1.0, 1e-12) << joint;
  }
}

TEST(Humanoid, LocalRotationsSplitIntoTheirBapsAndBack) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  for (int k = 0; k < H().size(); ++k) {
    const Joint& j = H().joint(k);
    for (AxisSigns signs : {AxisSigns::kTable, AxisSigns::kPositive}) {
      std::array<double, kNumBaps> in{}, out{};
      for (const Dof& d : j.dofs) in[static_cast<size_t>(d.bap - 1)] = angle(rng);
      const Eigen::Matrix3d R = H().LocalRotation(k, in, signs);
      EXPECT_LT(H().SetLocalRotation(k, R, signs, out), 1e-9) << j.name;
      for (const Dof& d : j.dofs) EXPECT_NEAR(out[static_cast<size_t>(d.bap - 1)], in[static_cast<size_t>(d.bap - 1)], 1e-9) << j.name;
    }
  }
  // A rotation a hinge cannot hold is measured, not hidden.
  std::array<double, kNumBaps> out{};
  const int knee = *H().Find("l_knee");
  EXPECT_NEAR(H().SetLocalRotation(knee, AxisRotation(Axis::kZ, 0.1), AxisSigns::kTable, out), 0.1, 1e-9);
}

TEST(Humanoid, BapsTurnJointsAsTheTableSays) {
  const BodyPose rest = Pose({});
  // Elbow flexion (axis code -1, rotation about -x): positive bends the forearm forward.
  EXPECT_GT(SiteAt(Pose({{38, 90}}), "l_hand_tip").z(), SiteAt(rest, "l_hand_tip").z() + 0.15);
  EXPECT_LT(SiteAt(Pose({{38, 90}}, AxisSigns::kPositive), "l_hand_tip").z(), SiteAt(rest, "l_hand_tip").z() - 0.15);
  // Shoulder abduction (axis code +3 on both sides): positive raises the left arm sideways (+x)
  // and swings the right arm toward the body (+x as well).
  EXPECT_GT(SiteAt(Pose({{34, 60}}), "l_hand_tip").x(), SiteAt(rest, "l_hand_tip").x() + 0.3);
  EXPECT_GT(SiteAt(Pose({{35, 30}}), "r_hand_tip").x(), SiteAt(rest, "r_hand_tip").x() + 0.1);
  // Hip flexion: positive takes the foot forward; knee flexion: negative takes it back.
  EXPECT_GT(SiteAt(Pose({{4, 45}}), "l_toe_tip").z(), SiteAt(rest, "l_toe_tip").z() + 0.3);
  EXPECT_LT(SiteAt(Pose({{10, -60}}), "l_heel").z(), SiteAt(rest, "l_heel").z() - 0.2);
  // Body turn (184, about +y): positive turns the face toward +x (the humanoid's left).
  EXPECT_GT(SiteAt(Pose({{184, 90}}), "l_toe_tip").x(), 0.1);
  // Finger flexion curls toward the palm (the left palm faces -x), thumb included.
  for (int bap : {161 /* l_index1 */, 171 /* l_thumb1 */})
    EXPECT_LT(SiteAt(Pose({{bap, 60}}), bap == 161 ? "l_index_tip" : "l_thumb_tip").x(),
              SiteAt(rest, bap == 161 ? "l_index_tip" : "l_thumb_tip").x() - 0.02)
        << bap;
  EXPECT_GT(SiteAt(Pose({{162, 60}}), "r_index_tip").x(), SiteAt(rest, "r_index_tip").x() + 0.02);
}

TEST(Humanoid, PosesFollowTheHierarchy) {
  BodyAngles a;
  a.translation = {0.1, -0.2, 0.3};
  BodyPose pose;
  ComputePose(H(), a, AxisSigns::kTable, pose);
  for (int k = 0; k < H().size(); ++k) EXPECT_TRUE(pose.position[static_cast<size_t>(k)].isApprox(H().joint(k).center + a.translation));
  // A knee bend moves the foot and leaves the hip where it is.
  const BodyPose bent = Pose({{10, -90}});
  const int hip = *H().Find("l_hip"), ankle = *H().Find("l_ankle");
  EXPECT_TRUE(bent.position[static_cast<size_t>(hip)].isApprox(H().joint(hip).center));
  EXPECT_NEAR((bent.position[static_cast<size_t>(ankle)] - H().joint(*H().Find("l_knee")).center).norm(),
              (H().joint(ankle).center - H().joint(*H().Find("l_knee")).center).norm(), 1e-12);
  EXPECT_NEAR(bent.position[static_cast<size_t>(ankle)].y(), H().joint(*H().Find("l_knee")).center.y(), 1e-9);
}

TEST(Humanoid, HoldKeepsAbsentBaps) {
  BapFrame a, b;
  a.set(38, 100);
  a.set(39, 5);
  b.set(38, 200);
  BapHold hold;
  hold.Apply(a);
  const BapFrame& held = hold.Apply(b);
  EXPECT_EQ(held.value(38), 200);
  EXPECT_EQ(held.value(39), 5);
  EXPECT_TRUE(held.has(39));
}

TEST(Humanoid, AnglesOfFrameUseTheTrackUnitAndMillimetres) {
  BapTrack track;
  track.angle_unit = BapAngleUnit::kHalfTurn1e5;
  BapFrame f;
  f.set(38, 50000);   // 90 deg in half turns
  f.set(181, -250);   // 25 cm down
  f.set(182, 10);
  const BodyAngles a = AnglesOfFrame(track, f);
  EXPECT_NEAR(Degrees(a.radians[37]), 90.0, 1e-9);
  EXPECT_TRUE(a.translation.isApprox(Eigen::Vector3d(0.010, -0.250, 0)));
  auto back = FrameOfAngles(a, f.mask, track.angle_unit);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->values, f.values);
  BodyAngles huge;
  huge.radians[37] = 1e6;
  EXPECT_FALSE(FrameOfAngles(huge, f.mask, BapAngleUnit::kRadian1e5).ok());
}

}  // namespace
}  // namespace fba::body
