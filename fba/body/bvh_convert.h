// BVH <-> BAP: retargets a BVH skeleton's motion onto the default humanoid (and back) through a
// joint map (fba/body/joint_map.h).
//
// Method. Both skeletons are posed by global joint orientations. For every mapped BVH joint j
// and its humanoid joint k a rest correction C turns the humanoid's rest frame into the BVH
// bone's. A joint with three dofs takes C = F * S: F the BVH bone's own rest frame (the map's
// frame=, identity by default), S the smallest rotation that turns k's rest bone (toward the
// humanoid joint that the BVH bone's end drives) onto the BVH rest bone seen in F. A joint with
// fewer dofs (knee, elbow, toe, clavicle) inherits C from its nearest driven ancestor and turns
// toward the BVH bone only as its own dofs can, so its rest pose costs no rotation it cannot hold.
// Each frame the humanoid joint then takes global orientation G_j * C (G_j: the BVH joint's global
// orientation), its local rotation is split into its BAPs in the joint's own order
// (Humanoid::SetLocalRotation) and what the BAPs cannot hold is measured; children are solved
// against what their parent achieved. BVH joints without BAP pass their rotation to their
// children. The translation puts the humanoid's hips (the midpoint of l_hip and r_hip, or its root
// when the hips are not both mapped) where the BVH's hips are, scaled to the humanoid (by the
// ratio of the leg lengths by default): the floor is y = 0 in both. BAP -> BVH is the same map run backwards:
// G_j = H_k * C^-1, BVH joints without BAP keep their rest orientation relative to their parent.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fba/bap_track.h"
#include "fba/body/bvh.h"
#include "fba/body/humanoid.h"
#include "fba/body/joint_map.h"
#include "fba/status.h"

namespace fba::body {

struct ConvertOptions {
  AxisSigns signs = AxisSigns::kTable;
  std::optional<double> scale;  // metres per BVH unit; default from the leg lengths (or heights)
  std::optional<double> fps;    // resample to this rate; default: the source's rate
};

// What the conversion could not carry.
struct ConversionReport {
  std::string map_name;
  double scale = 0;                // metres per BVH unit used
  std::vector<std::string> without_bap;   // BVH joints that drive no BAP ("name (moves)" / "name")
  std::vector<std::string> not_in_map;    // BVH joints the map does not name (also without BAP)
  struct Residual {
    std::string bvh_joint;
    double max_degrees = 0;  // largest rotation the joint's BAPs could not hold
    size_t frame = 0;        // where
  };
  std::vector<Residual> residuals;  // mapped joints above 0.001 deg
  std::vector<std::string> warnings;
};

struct BvhToBapResult {
  BapTrack track;  // rotations in 1e-5 rad, translations in mm
  ConversionReport report;
};
Result<BvhToBapResult> BvhToBap(const Bvh& bvh, const JointMap& map, const Humanoid& humanoid,
                                const ConvertOptions& options = {});

// `skeleton` gives the hierarchy, offsets and channels (its motion is ignored); the result has
// the track's frames (or options.fps).
Result<Bvh> BapToBvh(const BapTrack& track, const Bvh& skeleton, const JointMap& map, const Humanoid& humanoid,
                     const ConvertOptions& options = {});

// The default humanoid as a BVH skeleton (every joint, H-Anim names, centimetres, three rotation
// channels per joint in its own order, End Sites at the leaves' sites), for BapToBvh with the
// "hanim" map.
Bvh HumanoidSkeleton(const Humanoid& humanoid);
inline constexpr double kHumanoidSkeletonUnit = 0.01;  // metres per unit of HumanoidSkeleton

// The built-in map whose names cover most joints of `bvh` (at least its root), or an error
// naming the joints it could not place.
Result<JointMap> GuessJointMap(const Bvh& bvh, const Humanoid& humanoid);

}  // namespace fba::body
