#include "fba/body/humanoid.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

namespace fba::body {
namespace {

using Eigen::Vector3d;

// The rest pose, left side and midline (the right side mirrors x). Metres in the humanoid frame.
// The major joints follow the proportions of H-Anim's suggested adult (BoxMan, H-Anim 2001
// examples: hip 0.94, knee 0.51, ankle 0.08, shoulder 1.46, elbow 1.16, wrist 0.89 m high,
// skull tip 1.78 m); the spine is spread over its 24 vertebrae along a lordotic / kyphotic curve,
// the hand and foot are laid out from ordinary adult dimensions (hand 0.20 m, foot 0.27 m).
// Hands hang with the palms toward the thighs, thumbs forward (H-Anim's default posture).
struct RestJoint {
  const char* name;
  const char* parent;
  double x, y, z;
};

// Hip, knee and ankle lie on one vertical line, and so do shoulder, elbow and wrist: straight
// limbs pointing straight down (and feet straight forward), so that matching another skeleton's rest pose never asks a hinge
// (knee, elbow: no sideways dof) to hold a bend, and a limb's rest swing is about one axis.
constexpr RestJoint kLegLeft[] = {
    {"l_hip", "sacroiliac", 0.090, 0.935, 0.000},     {"l_knee", "l_hip", 0.090, 0.510, 0.000},
    {"l_ankle", "l_knee", 0.090, 0.085, 0.000},       {"l_subtalar", "l_ankle", 0.090, 0.055, -0.010},
    {"l_midtarsal", "l_subtalar", 0.090, 0.040, 0.075}, {"l_metatarsal", "l_midtarsal", 0.090, 0.020, 0.160},
};
constexpr RestJoint kArmLeft[] = {
    {"l_sternoclavicular", "vt1", 0.020, 1.445, 0.040},
    {"l_acromioclavicular", "l_sternoclavicular", 0.160, 1.475, -0.020},
    {"l_shoulder", "l_acromioclavicular", 0.190, 1.450, -0.035},
    {"l_elbow", "l_shoulder", 0.190, 1.160, -0.035},
    {"l_wrist", "l_elbow", 0.190, 0.899, -0.035},
};
// Finger joints relative to the wrist, and the fingertip, per finger: 0 (carpometacarpal, not
// for the thumb), 1 (knuckle), 2, 3, tip.
struct Finger {
  const char* name;
  int first;  // 0, or 1 for the thumb
  Vector3d offsets[5];
};
const Finger kFingers[] = {
    {"thumb", 1, {{0, 0, 0}, {-0.005, -0.020, 0.020}, {-0.008, -0.055, 0.040}, {-0.010, -0.085, 0.050}, {-0.011, -0.110, 0.057}}},
    {"index", 0, {{0, -0.020, 0.012}, {0, -0.095, 0.020}, {0, -0.140, 0.022}, {0, -0.167, 0.022}, {0, -0.188, 0.022}}},
    {"middle", 0, {{0, -0.020, 0.000}, {0, -0.098, -0.002}, {0, -0.148, -0.002}, {0, -0.180, -0.002}, {0, -0.203, -0.002}}},
    {"ring", 0, {{-0.001, -0.020, -0.012}, {-0.002, -0.095, -0.022}, {-0.002, -0.141, -0.024}, {-0.002, -0.171, -0.025}, {-0.002, -0.193, -0.026}}},
    {"pinky", 0, {{-0.002, -0.020, -0.022}, {-0.004, -0.088, -0.040}, {-0.004, -0.123, -0.044}, {-0.004, -0.145, -0.046}, {-0.004, -0.163, -0.047}}},
};

class Builder {
 public:
  Builder(std::vector<Joint>& joints, std::vector<Site>& sites) : joints_(joints), sites_(sites) {}

  int Add(const std::string& name, const std::string& parent, Vector3d center) {
    Joint j;
    j.name = name;
    j.parent = parent.empty() ? -1 : Index(parent);
    j.center = center;
    joints_.push_back(j);
    const int index = static_cast<int>(joints_.size()) - 1;
    if (j.parent >= 0) joints_[static_cast<size_t>(j.parent)].children.push_back(index);
    return index;
  }
  void AddSite(const std::string& name, const std::string& joint, Vector3d rest) {
    sites_.push_back({name, Index(joint), rest});
  }
  int Index(const std::string& name) const {
    for (size_t i = 0; i < joints_.size(); ++i)
      if (joints_[i].name == name) return static_cast<int>(i);
    return -1;  // unreachable for the built-in table (a test walks every parent)
  }

 private:
  std::vector<Joint>& joints_;
  std::vector<Site>& sites_;
};

Vector3d Mirror(Vector3d v) { return {-v.x(), v.y(), v.z()}; }
std::string Sided(char side, const char* left_name) { return std::string(1, side) + (left_name + 1); }

void AddSide(Builder& b, char side) {
  const bool right = side == 'r';
  auto place = [&](Vector3d v) { return right ? Mirror(v) : v; };
  for (const RestJoint& j : kLegLeft)
    b.Add(Sided(side, j.name), j.parent[1] == '_' ? Sided(side, j.parent) : j.parent, place({j.x, j.y, j.z}));
  b.AddSite(std::string(1, side) + "_toe_tip", Sided(side, "l_metatarsal"), place({0.090, 0.015, 0.220}));
  b.AddSite(std::string(1, side) + "_heel", Sided(side, "l_subtalar"), place({0.090, 0.010, -0.055}));
}

void AddArm(Builder& b, char side) {
  const bool right = side == 'r';
  auto place = [&](Vector3d v) { return right ? Mirror(v) : v; };
  for (const RestJoint& j : kArmLeft)
    b.Add(Sided(side, j.name), j.parent[1] == '_' ? Sided(side, j.parent) : j.parent, place({j.x, j.y, j.z}));
  const Vector3d wrist{kArmLeft[4].x, kArmLeft[4].y, kArmLeft[4].z};
  for (const Finger& f : kFingers) {
    std::string parent = Sided(side, "l_wrist");
    for (int k = f.first; k <= 3; ++k) {
      const std::string name = std::string(1, side) + "_" + f.name + std::to_string(k);
      b.Add(name, parent, place(wrist + f.offsets[k]));
      parent = name;
    }
    const std::string tip = std::string(1, side) + "_" + f.name + "_tip";
    b.AddSite(tip, parent, place(wrist + f.offsets[4]));
    // H-Anim's hand tip: the end of the middle finger.
    if (std::string_view(f.name) == "middle") b.AddSite(std::string(1, side) + "_hand_tip", parent, place(wrist + f.offsets[4]));
  }
}

bool IsFingerJoint(const std::string& name) {
  for (const Finger& f : kFingers)
    if (name.find(f.name) == 2) return true;
  return false;
}

}  // namespace

Humanoid BuildDefaultHumanoid() {
  Humanoid h;
  Builder b(h.joints_, h.sites_);
  b.Add("HumanoidRoot", "", {0, 0.955, 0.0});
  b.Add("sacroiliac", "HumanoidRoot", {0, 0.975, -0.035});
  AddSide(b, 'l');
  AddSide(b, 'r');
  // The spine: 5 lumbar, 12 thoracic, 7 cervical vertebrae bottom to top, then the skull base.
  std::string parent = "HumanoidRoot";
  for (int i = 0; i < 5; ++i) {  // vl5 .. vl1: lordosis, deepest at vl3
    const double t = i / 4.0;
    const Vector3d c{0, 1.060 + 0.035 * i, -0.075 + 0.020 * std::sin(kPi * t)};
    const std::string name = "vl" + std::to_string(5 - i);
    b.Add(name, parent, c);
    parent = name;
  }
  for (int i = 0; i < 12; ++i) {  // vt12 .. vt1: kyphosis, deepest at vt7
    const Vector3d c{0, 1.235 + 0.240 * i / 11.0, -0.070 - 0.025 * std::sin(kPi * i / 11.0)};
    const std::string name = "vt" + std::to_string(12 - i);
    b.Add(name, parent, c);
    parent = name;
  }
  for (int i = 0; i < 7; ++i) {  // vc7 .. vc1: the neck leans forward
    const Vector3d c{0, 1.495 + 0.110 * i / 6.0, -0.060 + 0.035 * i / 6.0};
    const std::string name = "vc" + std::to_string(7 - i);
    b.Add(name, parent, c);
    parent = name;
  }
  b.Add("skullbase", "vc1", {0, 1.630, -0.010});
  b.AddSite("skull_tip", "skullbase", {0, 1.780, 0.000});
  AddArm(b, 'l');
  AddArm(b, 'r');

  // Bones: to the first child, or to the joint's site; the wrist's palm ends at the middle knuckle.
  for (size_t i = 0; i < h.joints_.size(); ++i) {
    Joint& j = h.joints_[i];
    if (!j.children.empty()) {
      j.bone_child = j.children.front();
      if (j.name == "sacroiliac") j.bone_child = -1;  // the pelvis: between the hips (set below)
      if (j.name.size() > 2 && j.name.substr(1) == "_wrist") j.bone_child = b.Index(j.name.substr(0, 1) + "_middle1");
      if (j.bone_child >= 0) j.bone_end = h.joints_[static_cast<size_t>(j.bone_child)].center;
    }
  }
  for (const Site& s : h.sites_) {
    Joint& j = h.joints_[static_cast<size_t>(s.joint)];
    if (j.children.empty()) j.bone_end = s.rest;
  }
  {
    Joint& pelvis = h.joints_[static_cast<size_t>(b.Index("sacroiliac"))];
    pelvis.bone_end = {0, 0.935, 0.0};  // the midpoint of the hip joints
  }

  // Finger and thumb frames: the hand frame turned a quarter turn about the vertical (-90 deg on
  // the left, +90 deg on the right) so that its z axis points out of the palm. The table's
  // flexion (about -x) then curls a finger toward the palm and its pivot (about z) spreads it;
  // in the body frame those axes would bend a palm-inward finger sideways (README).
  for (Joint& j : h.joints_)
    if (IsFingerJoint(j.name)) j.frame = AxisRotation(Axis::kY, Radians(j.name[0] == 'l' ? -90.0 : 90.0));

  // Degrees of freedom from the BAP table: BAP "<joint>_<dof>" belongs to <joint>; the
  // HumanoidRoot rotations (184-186) to the root, its translations (181-183) too (no dof).
  h.bap_joint_.fill(-1);
  for (const BapInfo& info : AllBaps()) {
    if (info.is_extension()) continue;
    const std::string name(info.name);
    int joint = -1;
    if (name.rfind("HumanoidRoot_", 0) == 0) {
      joint = 0;
    } else {
      for (size_t i = 0; i < h.joints_.size() && joint < 0; ++i)
        if (name.size() > h.joints_[i].name.size() && name.compare(0, h.joints_[i].name.size(), h.joints_[i].name) == 0 &&
            name[h.joints_[i].name.size()] == '_')
          joint = static_cast<int>(i);
    }
    h.bap_joint_[static_cast<size_t>(info.number - 1)] = joint;
    if (joint < 0 || info.kind != BapKind::kRotation) continue;
    const int code = info.axis;
    const int magnitude = code < 0 ? -code : code;
    h.joints_[static_cast<size_t>(joint)].dofs.push_back({info.number, static_cast<Axis>(magnitude - 1), code < 0 ? -1 : 1});
  }
  h.joints_[0].sequence = {Axis::kY, Axis::kX, Axis::kZ};  // turn, tilt, roll: heading first
  for (Joint& j : h.joints_) {
    auto rank = [&](const Dof& d) {
      return static_cast<int>(std::find(j.sequence.begin(), j.sequence.end(), d.axis) - j.sequence.begin());
    };
    std::sort(j.dofs.begin(), j.dofs.end(), [&](const Dof& a, const Dof& c) { return rank(a) < rank(c); });
  }

  for (const char* site : {"l_hand_tip", "r_hand_tip", "l_toe_tip", "r_toe_tip", "l_heel", "r_heel", "skull_tip"})
    h.end_effectors_.push_back(*h.FindSite(site));
  h.height_ = h.sites_[static_cast<size_t>(*h.FindSite("skull_tip"))].rest.y();
  return h;
}

const Humanoid& Humanoid::Default() {
  static const Humanoid humanoid = BuildDefaultHumanoid();
  return humanoid;
}

std::optional<int> Humanoid::Find(std::string_view name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> Humanoid::FindSite(std::string_view name) const {
  for (size_t i = 0; i < sites_.size(); ++i)
    if (sites_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

Eigen::Matrix3d Humanoid::LocalRotation(int joint, std::span<const double, kNumBaps> radians, AxisSigns signs) const {
  const Joint& j = joints_[static_cast<size_t>(joint)];
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (const Dof& d : j.dofs) {
    const double sign = signs == AxisSigns::kTable ? d.sign : 1;
    r = r * AxisRotation(d.axis, sign * radians[static_cast<size_t>(d.bap - 1)]);
  }
  return j.frame * r * j.frame.transpose();
}

double Humanoid::SetLocalRotation(int joint, const Eigen::Matrix3d& R, AxisSigns signs,
                                  std::span<double, kNumBaps> radians) const {
  const Joint& j = joints_[static_cast<size_t>(joint)];
  if (j.dofs.empty()) return AngleOf(R);
  const Eigen::Matrix3d local = j.frame.transpose() * R * j.frame;
  const std::array<double, 3> angles = DecomposeEuler(local, j.sequence);
  Eigen::Matrix3d kept = Eigen::Matrix3d::Identity();
  for (const Dof& d : j.dofs) {
    const size_t k = static_cast<size_t>(std::find(j.sequence.begin(), j.sequence.end(), d.axis) - j.sequence.begin());
    const double sign = signs == AxisSigns::kTable ? d.sign : 1;
    radians[static_cast<size_t>(d.bap - 1)] = angles[k] * sign;
    kept = kept * AxisRotation(d.axis, angles[k]);
  }
  return j.dofs.size() == 3 ? 0.0 : AngleOf(kept.transpose() * local);
}

}  // namespace fba::body
