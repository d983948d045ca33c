// Helpers shared by the body tests: the corpus walk, and comparing two BVH motions joint by joint.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "fba/body/body_metrics.h"
#include "fba/body/bvh.h"
#include "test_support.h"

namespace fba::body::testing {

inline std::string WalkPath() { return (::fba::testing::CorpusDir() / "bvh" / "131_01.bvh").string(); }

inline Bvh ReadWalk() {
  auto r = ReadBvhFile(WalkPath());
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? std::move(r->bvh) : Bvh{};
}

struct MotionError {
  double max_rotation_degrees = 0;  // over the joints asked for (all with rotation channels if none)
  std::string worst_joint;
  double max_root_position = 0;     // BVH units
};

inline MotionError CompareMotions(const Bvh& a, const Bvh& b, const std::vector<std::string>& joints = {}) {
  auto full = CompareBvhMotions(a, b);
  EXPECT_TRUE(full.ok()) << full.status().message();
  MotionError e;
  if (!full.ok()) return e;
  for (size_t i = 0; i < a.joints.size(); ++i) {
    if (!joints.empty() && std::find(joints.begin(), joints.end(), a.joints[i].name) == joints.end()) continue;
    if (full->per_joint[i].max > e.max_rotation_degrees) {
      e.max_rotation_degrees = full->per_joint[i].max;
      e.worst_joint = a.joints[i].name;
    }
  }
  e.max_root_position = full->root_position.max;
  return e;
}

}  // namespace fba::body::testing
