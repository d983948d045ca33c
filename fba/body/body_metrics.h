// How far apart two body motions are: BAP by BAP (degrees, millimetres), joint by joint (the angle
// between their local rotations), and at the end effectors (hands, feet, head: centimetres), for
// `fba compare A.bap B.bap`; and for two BVH motions of one skeleton.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "fba/bap_track.h"
#include "fba/body/bvh.h"
#include "fba/body/humanoid.h"
#include "fba/status.h"

namespace fba::body {

struct MaxRms {
  double max = 0, rms = 0;
  size_t max_frame = 0;
};

struct BodyTrackError {
  size_t frames_a = 0, frames_b = 0, frames_compared = 0;
  // Per BAP (index bap - 1), over the compared frames, for BAPs either track ever carries (held
  // values, as a player shows them): rotations in degrees, translations in millimetres.
  std::array<MaxRms, kNumStandardBaps> per_bap{};
  std::array<bool, kNumStandardBaps> active{};
  std::vector<MaxRms> per_joint;           // by humanoid joint: degrees between local rotations
  std::vector<MaxRms> per_end_effector;    // by Humanoid::end_effectors(): centimetres
  MaxRms joint_degrees;                    // over every joint and frame
  MaxRms end_effector_cm;                  // over every end effector and frame
};

// Frame i of a against frame i of b, for the frames both have. Extension BAPs are not compared.
BodyTrackError CompareBodyTracks(const BapTrack& a, const BapTrack& b, const Humanoid& humanoid, AxisSigns signs);

struct BvhMotionError {
  size_t frames_compared = 0;
  std::vector<MaxRms> per_joint;  // by BVH joint (End Sites and joints without rotation: zero)
  MaxRms rotation_degrees;        // over every joint and frame
  MaxRms root_position;           // BVH units
  double rest_height = 0;         // BvhRestHeight(a), BVH units
  std::string worst_joint;
};
// Fails unless both have the same joints (names, order, channels).
Result<BvhMotionError> CompareBvhMotions(const Bvh& a, const Bvh& b);

}  // namespace fba::body
