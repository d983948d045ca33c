// Forward kinematics of the humanoid: BAP values -> the global position and orientation of every
// joint and site. The renderer, the metrics and the BVH converter all pose the body here.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "fba/bap_track.h"
#include "fba/body/humanoid.h"
#include "fba/status.h"

namespace fba::body {

// The physical values of one frame: rotations in radians by BAP number - 1 (0 for BAPs the frame
// does not carry) and the HumanoidRoot translation in metres.
struct BodyAngles {
  std::array<double, kNumBaps> radians{};
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};
// Converts a frame of `track` (values as written, in the track's angle unit; translations in
// millimetres). BAPs outside the frame's mask are 0: pass frames through BapHold to play a track.
BodyAngles AnglesOfFrame(const BapTrack& track, const BapFrame& frame);
// The other way: integer values (rounded) for the BAPs in `mask`, in `unit`; fails when a value
// leaves int32. Translations are written in millimetres.
Result<BapFrame> FrameOfAngles(const BodyAngles& angles, const BapMask& mask, BapAngleUnit unit);

struct BodyPose {
  std::vector<Eigen::Matrix3d> orientation;  // global rotation of each joint (relative to rest)
  std::vector<Eigen::Vector3d> position;     // global centre of each joint
  // Where a point fixed to `joint`'s segment (given at rest) is now.
  Eigen::Vector3d Place(const Humanoid& h, int joint, const Eigen::Vector3d& rest) const {
    return position[static_cast<size_t>(joint)] + orientation[static_cast<size_t>(joint)] * (rest - h.joint(joint).center);
  }
  Eigen::Vector3d SitePosition(const Humanoid& h, int site) const {
    const Site& s = h.sites()[static_cast<size_t>(site)];
    return Place(h, s.joint, s.rest);
  }
};

// Poses `humanoid` (out is resized as needed; no allocation once sized).
void ComputePose(const Humanoid& humanoid, const BodyAngles& angles, AxisSigns signs, BodyPose& out);

// MPEG-4 playback of a body track: a BAP absent from a frame keeps its last value (the decoder
// holds it, fba-bap.md §3.6); the mask of the result is every BAP seen so far.
class BapHold {
 public:
  const BapFrame& Apply(const BapFrame& next);
  const BapFrame& current() const { return state_; }
  void Reset() { state_ = {}; }

 private:
  BapFrame state_;
};

}  // namespace fba::body
