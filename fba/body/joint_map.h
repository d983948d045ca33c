// Which humanoid joint each joint of a BVH skeleton drives. A map is text, one BVH joint per
// line (the built-in maps are written in the same format and parsed by the same code):
//
//   # comment
//   BVH_JOINT   TARGET   [frame=AXIS DEGREES ...]
//
// TARGET is a humanoid joint ("l_knee"); a chain "l_ankle>l_subtalar" (consecutive joints whose
// dofs together take the BVH joint's rotation: 3 distinct axes at most); copies
// "l_index1+l_middle1" (every one takes the same rotation; the first is read back); or "-" for
// a joint without BAP (its rotation passes to its children). frame= gives the BVH bone's own
// rest frame in the file's axes when it is not the file's frame (BVH cannot say it): a product
// of axis rotations such as "z20" or "y-30" or "z20y-30" (degrees, right-handed, applied left to
// right). A hinge is a pure hinge only in its own frame: the CMU legs' frames are turned 20 deg
// about z, the arms' 30 deg about y (the map "cmu" below). Joints with fewer than three dofs
// (knees, elbows, toes, clavicles) inherit their driven ancestor's frame.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fba/body/humanoid.h"
#include "fba/status.h"

namespace fba::body {

struct JointMapEntry {
  std::string bvh;             // the BVH joint's name
  std::vector<int> targets;    // humanoid joints; empty for "-"
  bool chain = false;          // targets form a chain (ancestor first); otherwise copies
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // the BVH bone's rest frame (frame=)
  std::string frame_text;                                 // as written, for messages
  int64_t line = 0;
};

struct JointMap {
  std::string name;  // "cmu", "hanim", or the file name
  std::vector<JointMapEntry> entries;
  const JointMapEntry* Find(std::string_view bvh_joint) const;
};

// Checks every target against the humanoid: known joints, chains of ancestors with at most three
// distinct axes and one joint frame, copies of which none is an ancestor of another, each
// humanoid joint driven at most once, each BVH name once.
Result<JointMap> ParseJointMap(std::string_view text, const std::string& source_name, const Humanoid& humanoid);
Result<JointMap> LoadJointMap(const std::string& path, const Humanoid& humanoid);

// The built-in maps: "cmu" (the CMU database's skeleton as converted for 3ds Max, e.g. the
// corpus's 131_01.bvh) and "hanim" (every humanoid joint by its own name: what
// `fba convert X.bap -o Y.bvh` writes).
std::vector<std::string_view> BuiltinJointMapNames();
std::optional<std::string> BuiltinJointMapText(std::string_view name);
Result<JointMap> BuiltinJointMap(std::string_view name, const Humanoid& humanoid);

}  // namespace fba::body
