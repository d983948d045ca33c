// Joint maps: the built-in ones parse, and every mistake in a map file is a one-line error.
#include <gtest/gtest.h>

#include "fba/body/joint_map.h"

namespace fba::body {
namespace {

const Humanoid& H() { return Humanoid::Default(); }

TEST(JointMap, BuiltinMapsParse) {
  for (std::string_view name : BuiltinJointMapNames()) {
    auto map = BuiltinJointMap(name, H());
    ASSERT_TRUE(map.ok()) << name << ": " << map.status().message();
    EXPECT_EQ(map->name, name);
  }
  auto cmu = BuiltinJointMap("cmu", H());
  const JointMapEntry* ankle = cmu->Find("LeftAnkle");
  ASSERT_NE(ankle, nullptr);
  EXPECT_TRUE(ankle->chain);
  EXPECT_EQ(ankle->targets, (std::vector<int>{*H().Find("l_ankle"), *H().Find("l_subtalar")}));
  EXPECT_TRUE(ankle->frame.isApprox(AxisRotation(Axis::kZ, Radians(20))));
  EXPECT_EQ(cmu->Find("LFingers")->targets.size(), 4u);
  EXPECT_FALSE(cmu->Find("LFingers")->chain);
  EXPECT_TRUE(cmu->Find("LHipJoint")->targets.empty());
  EXPECT_EQ(cmu->entries.size(), 31u);
  auto hanim = BuiltinJointMap("hanim", H());
  EXPECT_EQ(hanim->entries.size(), 87u);
  EXPECT_FALSE(BuiltinJointMap("nope", H()).ok());
}

TEST(JointMap, FramesCompose) {
  auto map = ParseJointMap("A l_knee frame=z20y-30.5\nB HumanoidRoot frame=X1e1\n", "m", H());
  ASSERT_TRUE(map.ok()) << map.status().message();
  EXPECT_TRUE(map->Find("A")->frame.isApprox(AxisRotation(Axis::kZ, Radians(20)) * AxisRotation(Axis::kY, Radians(-30.5))));
  EXPECT_TRUE(map->Find("B")->frame.isApprox(AxisRotation(Axis::kX, Radians(10))));
}

TEST(JointMap, MistakesAreOneLineErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"Hips\n", "m:1: expected 'BVH_JOINT TARGET', found only 'Hips'"},
      {"Hips HumanoidRoot\nHips l_hip\n", "m:2: expected each BVH joint once, found 'Hips' again"},
      {"Knee l_kne\n", "m:1: expected a humanoid joint name (e.g. l_knee), found 'l_kne'"},
      {"A l_knee\nB l_knee\n", "m:2: expected each humanoid joint driven once, found 'l_knee' already driven on line 1"},
      {"A l_ankle>l_knee\n", "m:1: expected each joint of a chain below the previous one, found 'l_knee' not below 'l_ankle'"},
      {"A l_hip>l_knee\n", "m:1: expected a chain whose dofs turn about distinct axes, found 'l_hip>l_knee' turning twice about X"},
      {"A l_wrist>l_index0\n", "m:1: expected the joints of a chain to share one rotation frame, found 'l_wrist>l_index0'"},
      {"A l_index1+l_index2\n", "m:1: expected copies of which none is below another, found 'l_index2' below 'l_index1'"},
      {"A l_knee>l_ankle+l_hip\n", "m:1: expected a chain (a>b) or copies (a+b), found both in 'l_knee>l_ankle+l_hip'"},
      {"A l_knee frame=w20\n",
       "m:1: expected 'frame=' and axis rotations in degrees such as z20 or y-30 after the target, found 'frame=w20'"},
      {"A l_knee twist=20\n",
       "m:1: expected 'frame=' and axis rotations in degrees such as z20 or y-30 after the target, found 'twist=20'"},
      {"# only a comment\n", "m:1: expected at least one 'BVH_JOINT TARGET' line, found none"},
  };
  for (const auto& [text, message] : cases) {
    auto map = ParseJointMap(text, "m", H());
    ASSERT_FALSE(map.ok()) << text;
    EXPECT_EQ(map.status().message(), message);
  }
}

}  // namespace
}  // namespace fba::body
