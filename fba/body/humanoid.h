// The default humanoid: the MPEG-4 / H-Anim joint hierarchy that the 186 standard BAPs rotate,
// with the rest positions of a plausible adult (1.78 m), and the rule that turns a joint's BAP
// values into its local rotation. Everything about the BAPs themselves (numbers, names, axis
// codes) comes from the BAP table (fba/bap_table.h); this file adds only what the table does not
// say: where each joint is, what its parent is, in which order its rotations apply. The choices
// where the sources are silent or disagree are listed in fba/body/README.md.
//
// Frame: H-Anim's. Metres, x toward the humanoid's own left, y up, z forward (the way it faces),
// right-handed; the feet stand on y = 0. At rest every joint frame is aligned with this frame,
// except the fingers' and thumbs' (see Joint::frame).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fba/bap_table.h"
#include "fba/body/rotation.h"

namespace fba::body {

// How a BAP value turns its joint. The axis code of the BAP table (fba-bap.md §4) gives the
// axis and a sign (-1 = about -x, ...). kTable applies the sign (positive elbow flexion bends the
// forearm forward, as the EPFL 1999 file and VREng's clap.bap expect); kPositive ignores it
// (every value turns about the positive axis, as Greta's files and VREng's sit.bap expect).
enum class AxisSigns : uint8_t { kTable, kPositive };

// One degree of freedom: BAP `bap` turns the joint about `axis` (in the joint's frame) by
// sign * value.
struct Dof {
  int bap = 0;
  Axis axis = Axis::kX;
  int sign = 1;  // the table's sign; AxisSigns::kPositive uses +1
};

struct Joint {
  std::string name;            // H-Anim / BAP name: "l_knee", "vt1", "HumanoidRoot", ...
  int parent = -1;             // index in Humanoid::joints(); -1 for HumanoidRoot only
  Eigen::Vector3d center;      // rest position, metres
  // Where the joint's bone ends at rest: the centre of its main child, or the joint's site for a
  // leaf (toe tips, fingertips, skull tip). Used for drawing and for rest-pose matching.
  Eigen::Vector3d bone_end;
  int bone_child = -1;         // the child whose centre bone_end is, or -1 for a site
  // The joint's rotation frame at rest in the humanoid frame (identity except the fingers and
  // thumbs: their x axis points out of the palm so that flexion curls them, see README).
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  // The joint's rotations in the order they apply (outermost first); at most three, distinct
  // axes. Every standard BAP belongs to exactly one joint.
  std::vector<Dof> dofs;
  // The full three-axis sequence the dofs are a sub-sequence of: the order in which a rotation
  // is split into this joint's angles (x, z, y for every joint; y, x, z for HumanoidRoot).
  std::array<Axis, 3> sequence{Axis::kX, Axis::kZ, Axis::kY};
  std::vector<int> children;
};

// A named point on a segment, for end-effector positions.
struct Site {
  std::string name;        // "l_hand_tip", "r_toe_tip", "skull_tip", ...
  int joint = 0;           // the joint whose segment carries it
  Eigen::Vector3d rest;    // rest position, metres
};

class Humanoid {
 public:
  // The built-in adult: 87 joints (every joint a standard BAP rotates), HumanoidRoot first,
  // parents before children.
  static const Humanoid& Default();

  std::span<const Joint> joints() const { return joints_; }
  const Joint& joint(int index) const { return joints_[static_cast<size_t>(index)]; }
  int size() const { return static_cast<int>(joints_.size()); }
  std::optional<int> Find(std::string_view name) const;
  // The joint BAP `bap` (1..186) rotates, or HumanoidRoot for the translations 181-183; -1 for
  // extension BAPs.
  int JointOfBap(int bap) const { return bap >= 1 && bap <= kNumStandardBaps ? bap_joint_[static_cast<size_t>(bap - 1)] : -1; }

  std::span<const Site> sites() const { return sites_; }
  std::optional<int> FindSite(std::string_view name) const;
  // The sites compared as end effectors: hands, feet, head.
  std::span<const int> end_effectors() const { return end_effectors_; }
  double height() const { return height_; }  // skull tip above the floor, metres

  // The local rotation of `joint` for BAP angles `radians` (indexed by BAP number - 1).
  Eigen::Matrix3d LocalRotation(int joint, std::span<const double, kNumBaps> radians, AxisSigns signs) const;
  // The angles of `joint`'s dofs that reproduce local rotation R as well as they can (written
  // into `radians`); returns the angle of what they cannot hold (0 for a three-dof joint).
  double SetLocalRotation(int joint, const Eigen::Matrix3d& R, AxisSigns signs, std::span<double, kNumBaps> radians) const;

 private:
  Humanoid() = default;
  std::vector<Joint> joints_;
  std::vector<Site> sites_;
  std::vector<int> end_effectors_;
  std::array<int, kNumStandardBaps> bap_joint_{};
  double height_ = 0;
  friend Humanoid BuildDefaultHumanoid();
};

// HumanoidRoot translations (BAPs 181-183) are in millimetres of the humanoid frame [team choice:
// no source states their unit; 1 mm keeps the reference step of 2 units within 1 mm].
inline constexpr double kMetresPerTranslationUnit = 0.001;

}  // namespace fba::body
