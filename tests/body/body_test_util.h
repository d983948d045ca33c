// Helpers shared by the body tests: the corpus walk, and comparing two BVH motions joint by joint.
#pragma once

#include <gtest/gtest.h>

#include <string>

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
  double max_rotation_degrees = 0;  // over every joint with rotation channels and frame
  std::string worst_joint;
  double max_root_position = 0;     // BVH units
};

// Local rotation (as rotations, not channel values) and root position differences of two motions
// of the same skeleton, over `joints` (all joints with rotation channels if empty).
inline MotionError CompareMotions(const Bvh& a, const Bvh& b, const std::vector<std::string>& joints = {}) {
  MotionError e;
  for (size_t f = 0; f < std::min(a.frames(), b.frames()); ++f) {
    for (size_t i = 0; i < a.joints.size(); ++i) {
      const BvhJoint& j = a.joints[i];
      if (j.end_site || j.RotationOrder().empty()) continue;
      if (!joints.empty() && std::find(joints.begin(), joints.end(), j.name) == joints.end()) continue;
      const double d = Degrees(AngleOf(BvhLocalRotation(j, a.frame(f)).transpose() * BvhLocalRotation(b.joints[i], b.frame(f))));
      if (d > e.max_rotation_degrees) {
        e.max_rotation_degrees = d;
        e.worst_joint = j.name;
      }
    }
    const double p = (BvhLocalTranslation(a.joints[0], a.frame(f)) - BvhLocalTranslation(b.joints[0], b.frame(f))).norm();
    e.max_root_position = std::max(e.max_root_position, p);
  }
  return e;
}

}  // namespace fba::body::testing
