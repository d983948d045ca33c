#include "fba/body/bvh_convert.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "fba/body/pose.h"

namespace fba::body {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kReportDegrees = 0.001;

// One BVH joint that drives humanoid joints.
struct Drive {
  int bvh = -1;
  const JointMapEntry* entry = nullptr;
  // For chains: the concatenated dofs and their sequence, in the chain's shared frame.
  std::vector<Dof> chain_dofs;
  std::array<Axis, 3> chain_sequence{};
};

// Everything about a (skeleton, map, humanoid) pairing that does not change from frame to frame.
struct Plan {
  std::vector<Drive> drives;
  std::vector<int> drive_of_bvh;       // per BVH joint: index in drives, or -1
  std::vector<int> drive_of_humanoid;  // per humanoid joint: index in drives, or -1
  std::vector<Matrix3d> rest;          // per humanoid joint: its rest correction C (identity if undriven)
  std::vector<Vector3d> bvh_rest;      // rest position of every BVH joint, BVH units
  double scale = 1;                    // metres per BVH unit
  bool root_translation = false;       // the BVH root drives HumanoidRoot and has position channels
  // The points whose positions the translation matches: the hip joints when both are mapped
  // (skeletons put their root at different heights above the hips), else the roots themselves.
  std::vector<int> anchor_bvh, anchor_humanoid;
};

// Mean position of `joints` relative to the root, from global orientations and rest offsets.
Vector3d AnchorOffset(const std::vector<Vector3d>& relative, const std::vector<int>& joints) {
  Vector3d sum = Vector3d::Zero();
  for (int j : joints) sum += relative[static_cast<size_t>(j)];
  return joints.empty() ? sum : Vector3d(sum / static_cast<double>(joints.size()));
}

bool IsAncestor(const Humanoid& h, int ancestor, int joint) {
  for (int j = h.joint(joint).parent; j >= 0; j = h.joint(j).parent)
    if (j == ancestor) return true;
  return false;
}

std::vector<std::vector<int>> Children(const Bvh& bvh) {
  std::vector<std::vector<int>> children(bvh.joints.size());
  for (size_t i = 0; i < bvh.joints.size(); ++i)
    if (bvh.joints[i].parent >= 0) children[static_cast<size_t>(bvh.joints[i].parent)].push_back(static_cast<int>(i));
  return children;
}

// The end of BVH joint j's bone, if it has an unambiguous one: its only child, or among several
// the one at least twice as long as any other; zero-length single children are walked through.
// Returns the joint (-1: none) and the rest vector from j to it.
std::pair<int, Vector3d> BvhBoneEnd(const Bvh& bvh, const std::vector<std::vector<int>>& children, int j) {
  Vector3d d = Vector3d::Zero();
  int cur = j;
  for (size_t guard = 0; guard < bvh.joints.size(); ++guard) {
    const auto& kids = children[static_cast<size_t>(cur)];
    if (kids.empty()) return {-1, Vector3d::Zero()};
    int best = kids.front();
    double best_len = -1, second = 0;
    for (int c : kids) {
      const double len = bvh.joints[static_cast<size_t>(c)].offset.norm();
      if (len > best_len) {
        second = std::max(second, best_len);
        best_len = len;
        best = c;
      } else {
        second = std::max(second, len);
      }
    }
    if (kids.size() > 1 && !(best_len > 0 && best_len >= 2 * second)) return {-1, Vector3d::Zero()};
    d += bvh.joints[static_cast<size_t>(best)].offset;
    if (best_len > 0) return {best, d};
    cur = best;
  }
  return {-1, Vector3d::Zero()};
}

double LegLength(const std::vector<Vector3d>& points) {
  return (points[1] - points[0]).norm() + (points[2] - points[1]).norm();
}

// Splits local rotation L over a chain's dofs; returns the residual angle.
double SetChainRotation(const Humanoid& h, const Drive& d, const Matrix3d& L, AxisSigns signs, BodyAngles& angles) {
  const Matrix3d& frame = h.joint(d.entry->targets.front()).frame;
  const Matrix3d local = frame.transpose() * L * frame;
  const std::array<double, 3> a = DecomposeEuler(local, d.chain_sequence);
  Matrix3d kept = Matrix3d::Identity();
  for (size_t i = 0; i < d.chain_dofs.size(); ++i) {
    const Dof& dof = d.chain_dofs[i];
    angles.radians[static_cast<size_t>(dof.bap - 1)] = a[i] * (signs == AxisSigns::kTable ? dof.sign : 1);
    kept = kept * AxisRotation(dof.axis, a[i]);
  }
  return d.chain_dofs.size() == 3 ? 0.0 : AngleOf(kept.transpose() * local);
}


int DofCount(const Humanoid& h, const Drive& d, int k) {
  return static_cast<int>(d.entry->chain ? d.chain_dofs.size() : h.joint(k).dofs.size());
}

// The part of local rotation L that drive d can hold at humanoid joint k (the chain's head or a
// copy), and the angle of the part it cannot.
Matrix3d Representable(const Humanoid& h, const Drive& d, int k, const Matrix3d& L, double& residual) {
  BodyAngles scratch;
  if (!d.entry->chain) {
    residual = h.SetLocalRotation(k, L, AxisSigns::kTable, scratch.radians);
    return h.LocalRotation(k, scratch.radians, AxisSigns::kTable);
  }
  residual = SetChainRotation(h, d, L, AxisSigns::kTable, scratch);
  Matrix3d kept = Matrix3d::Identity();
  for (int t : d.entry->targets) kept = kept * h.LocalRotation(t, scratch.radians, AxisSigns::kTable);
  return kept;
}

// For a joint that cannot turn freely: the rotation of its own dofs that best turns bone
// direction `from` onto `to`. Every rotation S * Rot(from, tau) turns `from` onto `to`; the twist
// tau that the dofs can hold best is searched (coarse, then golden section), ties going to the
// smallest |tau|, and the dofs' part of that rotation is the fit.
Matrix3d FitDirection(const Humanoid& h, const Drive& d, int k, const Vector3d& from, const Vector3d& to) {
  const Matrix3d swing = RotationBetween(from, to);
  const Vector3d axis = from.normalized();
  auto cost = [&](double tau) {
    double r = 0;
    (void)Representable(h, d, k, swing * Eigen::AngleAxisd(tau, axis).toRotationMatrix(), r);
    return r;
  };
  constexpr int kSteps = 360;
  double best = 0, best_cost = cost(0);
  for (int i = 1; i < kSteps; ++i) {
    const double tau = -kPi + 2 * kPi * i / kSteps;
    const double c = cost(tau);
    if (c < best_cost - 1e-12 || (std::fabs(c - best_cost) <= 1e-12 && std::fabs(tau) < std::fabs(best))) {
      best = tau;
      best_cost = c;
    }
  }
  double lo = best - 2 * kPi / kSteps, hi = best + 2 * kPi / kSteps;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int i = 0; i < 100 && hi - lo > 1e-13; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (cost(a) < cost(b)) hi = b;
    else lo = a;
  }
  const double tau = cost(0.5 * (lo + hi)) < best_cost ? 0.5 * (lo + hi) : best;
  double r = 0;
  return Representable(h, d, k, swing * Eigen::AngleAxisd(tau, axis).toRotationMatrix(), r);
}

Result<Plan> MakePlan(const Bvh& bvh, const JointMap& map, const Humanoid& h, const ConvertOptions& options) {
  Plan plan;
  const size_t nb = bvh.joints.size();
  plan.drive_of_bvh.assign(nb, -1);
  plan.drive_of_humanoid.assign(static_cast<size_t>(h.size()), -1);
  plan.rest.assign(static_cast<size_t>(h.size()), Matrix3d::Identity());
  plan.bvh_rest.resize(nb);
  for (size_t i = 0; i < nb; ++i) {
    const BvhJoint& j = bvh.joints[i];
    plan.bvh_rest[i] = j.parent < 0 ? j.offset : plan.bvh_rest[static_cast<size_t>(j.parent)] + j.offset;
    if (j.end_site) continue;
    const JointMapEntry* e = map.Find(j.name);
    if (!e || e->targets.empty()) continue;
    Drive d;
    d.bvh = static_cast<int>(i);
    d.entry = e;
    if (e->chain) {
      for (int t : e->targets)
        for (const Dof& dof : h.joint(t).dofs) d.chain_dofs.push_back(dof);
      std::vector<Axis> axes;
      for (const Dof& dof : d.chain_dofs) axes.push_back(dof.axis);
      d.chain_sequence = CompleteSequence(axes);
    }
    plan.drive_of_bvh[i] = static_cast<int>(plan.drives.size());
    for (int t : e->targets) plan.drive_of_humanoid[static_cast<size_t>(t)] = static_cast<int>(plan.drives.size());
    plan.drives.push_back(d);
  }
  if (plan.drives.empty()) return InvalidArgument("the joint map '" + map.name + "' names no joint of the BVH skeleton");

  // Scale: the legs, when the map drives l_hip, l_knee and l_ankle; else the rest heights.
  if (options.scale) {
    if (!(*options.scale > 0 && std::isfinite(*options.scale))) return InvalidArgument("scale must be a positive number of metres per BVH unit");
    plan.scale = *options.scale;
  } else {
    std::vector<Vector3d> bvh_leg, humanoid_leg;
    for (const char* name : {"l_hip", "l_knee", "l_ankle"}) {
      const int k = *h.Find(name);
      const int m = plan.drive_of_humanoid[static_cast<size_t>(k)];
      if (m < 0) break;
      bvh_leg.push_back(plan.bvh_rest[static_cast<size_t>(plan.drives[static_cast<size_t>(m)].bvh)]);
      humanoid_leg.push_back(h.joint(k).center);
    }
    const double bvh_height = BvhRestHeight(bvh);
    if (bvh_leg.size() == 3 && LegLength(bvh_leg) > 0) plan.scale = LegLength(humanoid_leg) / LegLength(bvh_leg);
    else if (bvh_height > 0) plan.scale = h.height() / bvh_height;
    else plan.scale = 1;
  }

  // Rest corrections, parents first (the humanoid order is a topological order).
  const auto children = Children(bvh);
  for (int k = 0; k < h.size(); ++k) {
    const int m = plan.drive_of_humanoid[static_cast<size_t>(k)];
    if (m < 0) continue;
    const Drive& d = plan.drives[static_cast<size_t>(m)];
    const auto& targets = d.entry->targets;
    if (d.entry->chain && k != targets.front()) {
      plan.rest[static_cast<size_t>(k)] = plan.rest[static_cast<size_t>(targets.front())];
      continue;
    }
    Matrix3d ancestor = Matrix3d::Identity();
    for (int a = h.joint(k).parent; a >= 0; a = h.joint(a).parent)
      if (plan.drive_of_humanoid[static_cast<size_t>(a)] >= 0 && plan.drive_of_humanoid[static_cast<size_t>(a)] != m) {
        ancestor = plan.rest[static_cast<size_t>(a)];
        break;
      }
    const int last = d.entry->chain ? targets.back() : k;
    const auto [end, bvh_bone] = BvhBoneEnd(bvh, children, d.bvh);
    Vector3d bone = h.joint(last).bone_end - h.joint(k).center;
    if (end >= 0 && plan.drive_of_bvh[static_cast<size_t>(end)] >= 0) {
      const int t = plan.drives[static_cast<size_t>(plan.drive_of_bvh[static_cast<size_t>(end)])].entry->targets.front();
      if (IsAncestor(h, last, t) || IsAncestor(h, k, t)) bone = h.joint(t).center - h.joint(k).center;
    }
    // The BVH bone's own rest frame (the map's frame=), so that its bone direction and hinge
    // axes are read where the file keeps them.
    const Matrix3d& bvh_frame = d.entry->frame;
    Matrix3d c;
    if (DofCount(h, d, k) == 3) {
      // A free joint: the BVH frame, then the smallest rotation onto the BVH bone seen in it; what
      // its parent did at rest does not leak into it.
      c = bvh_frame * (end >= 0 ? RotationBetween(bone, bvh_frame.transpose() * bvh_bone) : Matrix3d::Identity());
    } else {
      // A joint with fewer dofs inherits its driven ancestor's frame (and any of its own) and
      // turns toward the BVH bone only as its own dofs can.
      const Matrix3d base = ancestor * bvh_frame;
      c = base * (end >= 0 ? FitDirection(h, d, k, bone, base.transpose() * bvh_bone) : Matrix3d::Identity());
    }
    plan.rest[static_cast<size_t>(k)] = c;
  }
  const BvhJoint& root = bvh.joints.front();
  bool root_positions = false;
  for (BvhChannel c : root.channels) root_positions |= !IsRotation(c);
  const int root_drive = plan.drive_of_bvh.front();
  plan.root_translation = root_positions && root_drive >= 0 && plan.drives[static_cast<size_t>(root_drive)].entry->targets.front() == 0;
  for (const char* hip : {"l_hip", "r_hip"}) {
    const int k = *h.Find(hip);
    const int m = plan.drive_of_humanoid[static_cast<size_t>(k)];
    if (m < 0 || plan.drives[static_cast<size_t>(m)].entry->targets.front() != k) continue;
    plan.anchor_humanoid.push_back(k);
    plan.anchor_bvh.push_back(plan.drives[static_cast<size_t>(m)].bvh);
  }
  if (plan.anchor_humanoid.size() != 2) plan.anchor_humanoid.clear(), plan.anchor_bvh.clear();
  return plan;
}

bool Moves(const Bvh& bvh, const BvhJoint& j) {
  for (size_t f = 0; f < bvh.frames(); ++f) {
    const auto v = bvh.frame(f);
    for (size_t k = 0; k < j.channels.size(); ++k)
      if (std::fabs(v[static_cast<size_t>(j.first_channel) + k]) > 1e-9) return true;
  }
  return false;
}

}  // namespace

Result<BvhToBapResult> BvhToBap(const Bvh& source, const JointMap& map, const Humanoid& h, const ConvertOptions& options) {
  if (source.frames() == 0) return InvalidArgument("the BVH motion has no frames");
  const double fps = options.fps ? *options.fps : source.fps();
  if (!(fps > 0 && fps <= 1000))
    return InvalidArgument("frame rate " + std::to_string(fps) + " is outside (0, 1000] frames/s: choose one with --fps");
  const Bvh bvh = options.fps ? ResampleBvh(source, *options.fps) : source;
  FBA_ASSIGN_OR_RETURN(const Plan plan, MakePlan(bvh, map, h, options));

  BvhToBapResult out;
  ConversionReport& report = out.report;
  report.map_name = map.name;
  report.scale = plan.scale;
  for (const BvhJoint& j : bvh.joints) {
    if (j.end_site) continue;
    const JointMapEntry* e = map.Find(j.name);
    if (e && !e->targets.empty()) continue;
    const std::string label = j.name + (Moves(bvh, j) ? " (moves: its rotation passes to its children)" : "");
    (e ? report.without_bap : report.not_in_map).push_back(label);
  }
  const BvhJoint& root = bvh.joints.front();
  if (!plan.root_translation)
    report.warnings.push_back("the BVH root " + root.name + " does not drive HumanoidRoot with position channels: no translation BAPs");
  for (const BvhJoint& j : bvh.joints) {
    if (j.end_site || j.parent < 0) continue;
    bool positions = false;
    for (BvhChannel c : j.channels) positions |= !IsRotation(c);
    if (positions && Moves(bvh, j))
      report.warnings.push_back("joint " + j.name + " has position channels; BAPs carry no joint translation: ignored");
  }

  BapMask mask;
  for (const Drive& d : plan.drives)
    for (int t : d.entry->targets)
      for (const Dof& dof : h.joint(t).dofs) mask.set(static_cast<size_t>(dof.bap - 1));
  if (plan.root_translation)
    for (int bap = 181; bap <= 183; ++bap) mask.set(static_cast<size_t>(bap - 1));

  BapTrack& track = out.track;
  track.fps = fps;
  track.angle_unit = BapAngleUnit::kRadian1e5;
  track.frames.reserve(bvh.frames());
  std::vector<Matrix3d> G(bvh.joints.size()), H(static_cast<size_t>(h.size()));
  std::vector<Vector3d> bvh_relative(bvh.joints.size()), humanoid_relative(static_cast<size_t>(h.size()));
  std::vector<double> worst(plan.drives.size(), 0);
  std::vector<size_t> worst_frame(plan.drives.size(), 0);
  for (size_t f = 0; f < bvh.frames(); ++f) {
    const auto values = bvh.frame(f);
    for (size_t i = 0; i < bvh.joints.size(); ++i) {
      const BvhJoint& j = bvh.joints[i];
      const Matrix3d local = BvhLocalRotation(j, values);
      G[i] = j.parent < 0 ? local : G[static_cast<size_t>(j.parent)] * local;
      const size_t p = static_cast<size_t>(std::max(j.parent, 0));
      bvh_relative[i] = j.parent < 0 ? Vector3d::Zero() : Vector3d(bvh_relative[p] + G[p] * BvhLocalTranslation(j, values));
    }
    BodyAngles angles;
    for (int k = 0; k < h.size(); ++k) {
      const int parent = h.joint(k).parent;
      const Matrix3d above = parent < 0 ? Matrix3d::Identity() : H[static_cast<size_t>(parent)];
      const int m = plan.drive_of_humanoid[static_cast<size_t>(k)];
      if (m >= 0) {
        const Drive& d = plan.drives[static_cast<size_t>(m)];
        const bool solve_here = !d.entry->chain || k == d.entry->targets.front();
        if (solve_here) {
          const Matrix3d L = above.transpose() * G[static_cast<size_t>(d.bvh)] * plan.rest[static_cast<size_t>(k)];
          const double residual =
              d.entry->chain ? SetChainRotation(h, d, L, options.signs, angles) : h.SetLocalRotation(k, L, options.signs, angles.radians);
          if (residual > worst[static_cast<size_t>(m)]) {
            worst[static_cast<size_t>(m)] = residual;
            worst_frame[static_cast<size_t>(m)] = f;
          }
        }
      }
      H[static_cast<size_t>(k)] = above * h.LocalRotation(k, angles.radians, options.signs);
      humanoid_relative[static_cast<size_t>(k)] =
          parent < 0 ? Vector3d::Zero() : Vector3d(humanoid_relative[static_cast<size_t>(parent)] + above * (h.joint(k).center - h.joint(parent).center));
    }
    if (plan.root_translation)
      angles.translation = plan.scale * (BvhLocalTranslation(root, values) + AnchorOffset(bvh_relative, plan.anchor_bvh)) -
                           AnchorOffset(humanoid_relative, plan.anchor_humanoid) - h.joint(0).center;
    FBA_ASSIGN_OR_RETURN(BapFrame frame, FrameOfAngles(angles, mask, track.angle_unit));
    frame.frame_number = static_cast<int64_t>(f);
    track.frames.push_back(frame);
  }
  for (size_t m = 0; m < plan.drives.size(); ++m)
    if (Degrees(worst[m]) > kReportDegrees)
      report.residuals.push_back({bvh.joints[static_cast<size_t>(plan.drives[m].bvh)].name, Degrees(worst[m]), worst_frame[m]});
  return out;
}

Result<Bvh> BapToBvh(const BapTrack& track, const Bvh& skeleton, const JointMap& map, const Humanoid& h,
                     const ConvertOptions& options) {
  if (track.frames.empty()) return InvalidArgument("the BAP track has no frames");
  if (!(track.fps > 0)) return InvalidArgument("the BAP track has no frame rate");
  FBA_ASSIGN_OR_RETURN(const Plan plan, MakePlan(skeleton, map, h, options));
  Bvh out = skeleton;
  out.IndexChannels();
  out.frame_time = 1.0 / track.fps;
  out.motion.assign(track.frames.size() * static_cast<size_t>(out.channel_count), 0.0);
  BapHold hold;
  BodyPose pose;
  std::vector<Matrix3d> G(out.joints.size());
  std::vector<Vector3d> bvh_relative(out.joints.size(), Vector3d::Zero()), humanoid_relative(static_cast<size_t>(h.size()));
  for (size_t f = 0; f < track.frames.size(); ++f) {
    const BodyAngles angles = AnglesOfFrame(track, hold.Apply(track.frames[f]));
    ComputePose(h, angles, options.signs, pose);
    auto values = out.frame(f);
    for (size_t i = 0; i < out.joints.size(); ++i) {
      const BvhJoint& j = out.joints[i];
      const Matrix3d above = j.parent < 0 ? Matrix3d::Identity() : G[static_cast<size_t>(j.parent)];
      const int m = plan.drive_of_bvh[i];
      if (m < 0) {
        G[i] = above;
        continue;
      }
      const Drive& d = plan.drives[static_cast<size_t>(m)];
      const int k = d.entry->chain ? d.entry->targets.back() : d.entry->targets.front();
      G[i] = pose.orientation[static_cast<size_t>(k)] * plan.rest[static_cast<size_t>(k)].transpose();
      (void)SetBvhLocalRotation(j, above.transpose() * G[i], values);
    }
    if (plan.root_translation) {
      // Positions relative to the root need only the rotations (and the offsets), which are known now.
      for (size_t i = 1; i < out.joints.size(); ++i) {
        const BvhJoint& j = out.joints[i];
        const size_t p = static_cast<size_t>(j.parent);
        bvh_relative[i] = bvh_relative[p] + G[p] * BvhLocalTranslation(j, values);
      }
      for (int k = 0; k < h.size(); ++k) humanoid_relative[static_cast<size_t>(k)] = pose.position[static_cast<size_t>(k)] - pose.position[0];
      const Vector3d root_position = (angles.translation + h.joint(0).center + AnchorOffset(humanoid_relative, plan.anchor_humanoid)) / plan.scale -
                                     AnchorOffset(bvh_relative, plan.anchor_bvh);
      SetBvhLocalTranslation(out.joints.front(), root_position, values);
    }
  }
  if (options.fps) return ResampleBvh(out, *options.fps);
  return out;
}

Bvh HumanoidSkeleton(const Humanoid& h) {
  Bvh bvh;
  // Depth-first order (BVH nests children inside their parent's block).
  std::vector<int> order;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    order.push_back(k);
    const auto& kids = h.joint(k).children;
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(*it);
  }
  std::vector<int> index(static_cast<size_t>(h.size()), -1);
  auto channel = [](Axis a) { return static_cast<BvhChannel>(static_cast<int>(BvhChannel::kXrotation) + static_cast<int>(a)); };
  for (size_t n = 0; n < order.size(); ++n) {
    const int k = order[n];
    const Joint& j = h.joint(k);
    BvhJoint b;
    b.name = j.name;
    b.parent = j.parent < 0 ? -1 : index[static_cast<size_t>(j.parent)];
    b.offset = j.parent < 0 ? Vector3d::Zero() : Vector3d((j.center - h.joint(j.parent).center) / kHumanoidSkeletonUnit);
    if (j.parent < 0) b.channels = {BvhChannel::kXposition, BvhChannel::kYposition, BvhChannel::kZposition};
    for (Axis a : j.sequence) b.channels.push_back(channel(a));
    index[static_cast<size_t>(k)] = static_cast<int>(bvh.joints.size());
    bvh.joints.push_back(b);
    // A leaf's End Site comes right after it (depth-first: before the next joint).
    if (j.children.empty()) {
      BvhJoint site;
      site.end_site = true;
      site.parent = index[static_cast<size_t>(k)];
      site.offset = (j.bone_end - j.center) / kHumanoidSkeletonUnit;
      bvh.joints.push_back(site);
    }
  }
  bvh.IndexChannels();
  bvh.frame_time = 1.0 / 25;
  return bvh;
}

Result<JointMap> GuessJointMap(const Bvh& bvh, const Humanoid& h) {
  std::optional<JointMap> best;
  size_t best_count = 0;
  for (std::string_view name : BuiltinJointMapNames()) {
    FBA_ASSIGN_OR_RETURN(JointMap map, BuiltinJointMap(name, h));
    if (!map.Find(bvh.joints.front().name)) continue;
    size_t count = 0;
    for (const BvhJoint& j : bvh.joints) count += !j.end_site && map.Find(j.name);
    if (count > best_count) {
      best_count = count;
      best = std::move(map);
    }
  }
  if (!best)
    return InvalidArgument("no built-in joint map (cmu, hanim) knows the BVH root '" + bvh.joints.front().name +
                           "': give one with --joint-map FILE");
  return std::move(*best);
}

}  // namespace fba::body
