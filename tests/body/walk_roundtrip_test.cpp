// The corpus walk (CMU 131_01, "start walk stop", 120 fps) with the built-in CMU joint map:
// BVH -> BAP -> BVH brings back every mapped joint's rotation within 0.01 deg and the root within
// 0.1 % of the skeleton's height, and the walk on the humanoid looks like a walk (the feet take
// turns). Skips without ../shared.
#include <gtest/gtest.h>

#include <cstdio>

#include "body/body_test_util.h"
#include "fba/body/bvh_convert.h"
#include "fba/body/pose.h"

namespace fba::body {
namespace {

const Humanoid& H() { return Humanoid::Default(); }

TEST(WalkRoundTrip, EveryMappedJointAndTheRootComeBack) {
  FBA_REQUIRE_SHARED();
  const Bvh walk = testing::ReadWalk();
  auto map = GuessJointMap(walk, H());
  ASSERT_TRUE(map.ok()) << map.status().message();
  EXPECT_EQ(map->name, "cmu");
  auto bap = BvhToBap(walk, *map, H());
  ASSERT_TRUE(bap.ok()) << bap.status().message();
  const ConversionReport& r = bap->report;
  EXPECT_EQ(bap->track.frames.size(), 994u);
  EXPECT_EQ(bap->track.fps, 120);
  // The CMU skeleton's joints that drive no BAP: the fixed hip and hand joints.
  EXPECT_EQ(r.without_bap, (std::vector<std::string>{"LHipJoint", "RHipJoint", "lhand", "rhand"}));
  EXPECT_TRUE(r.not_in_map.empty());
  // Every mapped joint's rotation fits its BAPs (the knees, elbows and toes are hinges in the
  // map's frames; the clavicles' rest pose fits their two dofs).
  for (const auto& res : r.residuals) ADD_FAILURE() << res.bvh_joint << " keeps " << res.max_degrees << " deg";
  EXPECT_TRUE(r.warnings.empty());

  auto back = BapToBvh(bap->track, walk, *map, H());
  ASSERT_TRUE(back.ok()) << back.status().message();
  std::vector<std::string> mapped;
  for (const BvhJoint& j : walk.joints)
    if (!j.end_site && map->Find(j.name) && !map->Find(j.name)->targets.empty()) mapped.push_back(j.name);
  EXPECT_EQ(mapped.size(), 27u);
  const auto e = testing::CompareMotions(walk, *back, mapped);
  const double height = BvhRestHeight(walk);
  std::printf("BVH -> BAP -> BVH: max joint rotation error %.5f deg (%s); max root position error %.4f units = %.4f %% of "
              "the skeleton's height (%.2f units)\n",
              e.max_rotation_degrees, e.worst_joint.c_str(), e.max_root_position, 100 * e.max_root_position / height, height);
  EXPECT_LT(e.max_rotation_degrees, 0.01);
  EXPECT_LT(e.max_root_position, 0.001 * height);
  // The unmapped joints do not move in this file, so all of it comes back.
  EXPECT_LT(testing::CompareMotions(walk, *back).max_rotation_degrees, 0.01);
}

struct Swing {
  char foot;
  size_t first, last;  // frames
};

TEST(WalkRoundTrip, TheFeetTakeTurns) {
  FBA_REQUIRE_SHARED();
  const Bvh walk = testing::ReadWalk();
  auto map = GuessJointMap(walk, H());
  ASSERT_TRUE(map.ok());
  auto bap = BvhToBap(walk, *map, H(), {.signs = AxisSigns::kTable, .scale = {}, .fps = 30});
  ASSERT_TRUE(bap.ok()) << bap.status().message();
  const BapTrack& track = bap->track;
  // Each foot's height: its ankle's (heel and toe tip take turns touching down, the ankle rises
  // only when the foot leaves the floor), above where the ankles spend most of their time (the
  // lowest tenth of both ankles' heights: standing).
  std::vector<double> left, right;
  std::vector<Eigen::Vector3d> root;
  BodyPose pose;
  BapHold hold;
  const size_t l_ankle = static_cast<size_t>(*H().Find("l_ankle")), r_ankle = static_cast<size_t>(*H().Find("r_ankle"));
  for (const BapFrame& f : track.frames) {
    ComputePose(H(), AnglesOfFrame(track, hold.Apply(f)), AxisSigns::kTable, pose);
    left.push_back(pose.position[l_ankle].y());
    right.push_back(pose.position[r_ankle].y());
    root.push_back(pose.position[0]);
  }
  std::vector<double> all = left;
  all.insert(all.end(), right.begin(), right.end());
  std::sort(all.begin(), all.end());
  const double floor = all[all.size() / 10];
  EXPECT_NEAR(floor, H().joint(static_cast<int>(l_ankle)).center.y(), 0.03) << "the humanoid stands on the floor";
  // Swings: a foot at least 10 cm up for at least 0.1 s.
  std::vector<Swing> swings;
  for (auto [foot, h] : {std::pair{'L', &left}, std::pair{'R', &right}}) {
    size_t start = 0;
    bool up = false;
    for (size_t i = 0; i <= h->size(); ++i) {
      const bool now = i < h->size() && (*h)[i] - floor > 0.10;
      if (now && !up) start = i;
      if (!now && up && i - start >= 3) swings.push_back({foot, start, i - 1});
      up = now;
    }
  }
  std::sort(swings.begin(), swings.end(), [](const Swing& a, const Swing& b) { return a.first < b.first; });
  // The walk: where the root, upright, travels faster than 0.6 m/s over half a second (before it
  // the file has a high step with the right leg and a crouch onto the left knee that also moves
  // the root sideways).
  const size_t half = static_cast<size_t>(track.fps / 2);
  const double upright = 0.85 * H().joint(0).center.y();
  size_t walk_first = 0, walk_last = 0, run_first = 0;
  bool in_run = false;
  for (size_t i = 0; i + half < root.size(); ++i) {
    const Eigen::Vector3d d = root[i + half] - root[i];
    const bool walking_now = std::hypot(d.x(), d.z()) / 0.5 > 0.6 && root[i].y() > upright && root[i + half].y() > upright;
    if (walking_now && !in_run) run_first = i;
    in_run = walking_now;
    if (in_run && i + half - run_first > walk_last - walk_first) {  // the longest stretch
      walk_first = run_first;
      walk_last = i + half;
    }
  }
  std::string order;
  std::vector<Swing> walking;
  for (const Swing& s : swings)
    if (s.first >= walk_first && s.first <= walk_last) {
      walking.push_back(s);
      order += s.foot;
    }
  std::printf("swings (30 fps frames):");
  for (const Swing& s : swings) std::printf(" %c %zu-%zu", s.foot, s.first, s.last);
  std::printf("; walking %zu-%zu: %s; root travels %.2f m\n", walk_first, walk_last, order.c_str(), (root.back() - root.front()).norm());
  ASSERT_GE(walking.size(), 4u) << order;
  for (size_t i = 1; i < walking.size(); ++i) {
    EXPECT_NE(walking[i].foot, walking[i - 1].foot) << "two swings of one foot in a row: " << order;
    EXPECT_GT(walking[i].first, walking[i - 1].last) << "both feet in the air at once: " << order;
  }
  // While one foot swings the other stands (within 5 cm of standing at mid-swing).
  for (const Swing& s : walking) {
    const size_t mid = (s.first + s.last) / 2;
    EXPECT_LT((s.foot == 'L' ? right : left)[mid] - floor, 0.05) << s.foot << " swing at " << mid;
  }
  EXPECT_GT((root.back() - root.front()).norm(), 1.5) << "a walk goes somewhere";
}

}  // namespace
}  // namespace fba::body
