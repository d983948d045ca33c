// BVH motion capture files (Biovision hierarchy): a tolerant, strict-where-it-matters reader, a
// writer, and the arithmetic of their channels. Nearly all public motion capture is BVH.
//
// Format: "HIERARCHY", one ROOT joint with nested JOINT and "End Site" blocks, each with an
// OFFSET (from its parent, at rest) and a CHANNELS list (any of X/Y/Z position and rotation, each
// at most once; End Sites have none); then "MOTION", "Frames: N", "Frame Time: T" (seconds) and
// N lines of one number per channel, in hierarchy order. Rotations are degrees and apply in the
// order their channels are listed: "Zrotation Xrotation Yrotation" means R = Rz * Rx * Ry (the
// first listed is the outermost). A joint's position channels add to its offset. At rest (all
// channels 0) every joint frame is aligned with the file's frame; there is no joint orientation.
//
// Read: LF, CRLF and CR line ends (mixed too), tabs, blank lines, a UTF-8 BOM, braces on their
// own line or after the name, "End Site" in any letter case, joint names with spaces. Anything
// else is a one-line error "file:line: expected ..., found ...": unbalanced braces, a CHANNELS
// count that does not match its list, unknown or repeated channels, numbers that are not
// numbers, a motion line with too few or too many values, fewer frames than "Frames:" declares,
// a frame time outside 1e-5..60 s, several ROOTs, repeated joint names. More frames than declared
// are kept, with a warning. Memory follows the text, never the declared frame count.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fba/body/rotation.h"
#include "fba/status.h"

namespace fba::body {

enum class BvhChannel : uint8_t { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };
std::string_view BvhChannelName(BvhChannel channel);  // "Xposition", ...
inline bool IsRotation(BvhChannel c) { return c >= BvhChannel::kXrotation; }
inline Axis ChannelAxis(BvhChannel c) { return static_cast<Axis>(static_cast<int>(c) % 3); }

struct BvhJoint {
  std::string name;  // empty for an End Site
  int parent = -1;   // index in Bvh::joints; -1 for the root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<BvhChannel> channels;
  int first_channel = 0;  // where its values start in a motion frame
  bool end_site = false;
  int64_t line = 0;       // where it was declared (for messages)
  std::vector<Axis> RotationOrder() const;  // its rotation channels' axes, in order
};

struct Bvh {
  std::vector<BvhJoint> joints;  // hierarchy order: every parent before its children
  int channel_count = 0;
  double frame_time = 1.0 / 30;  // seconds
  std::vector<double> motion;    // frames() * channel_count values, frame after frame

  size_t frames() const { return channel_count > 0 ? motion.size() / static_cast<size_t>(channel_count) : 0; }
  std::span<const double> frame(size_t i) const {
    return {motion.data() + i * static_cast<size_t>(channel_count), static_cast<size_t>(channel_count)};
  }
  std::span<double> frame(size_t i) {
    return {motion.data() + i * static_cast<size_t>(channel_count), static_cast<size_t>(channel_count)};
  }
  // A joint (not an End Site) by name.
  std::optional<int> Find(std::string_view name) const;
  // Frames per second: 1 / frame_time, snapped to the nearest integer when within 1e-4 of it
  // relative (files write 1/120 s as 0.0083333).
  double fps() const;
  // Recomputes first_channel and channel_count from the joints' channel lists.
  void IndexChannels();
};

struct BvhReadOptions {
  std::string source_name = "<input>";  // names the text in messages
};
struct BvhReadResult {
  Bvh bvh;
  std::vector<std::string> warnings;  // one line each, "file:line: ..."
  int64_t declared_frames = 0;
};

Result<BvhReadResult> ReadBvhText(std::string_view text, const BvhReadOptions& options = {});
Result<BvhReadResult> ReadBvhFile(const std::string& path, BvhReadOptions options = {});

// LF line ends, tabs, six decimals for offsets and values; Frame Time in its shortest exact form.
std::string WriteBvhText(const Bvh& bvh);

// A joint's local transform in a frame: R from its rotation channels (degrees, in their order),
// t = offset + its position channels.
Eigen::Matrix3d BvhLocalRotation(const BvhJoint& joint, std::span<const double> frame);
Eigen::Vector3d BvhLocalTranslation(const BvhJoint& joint, std::span<const double> frame);
// Writes the joint's rotation channels so that they give R as closely as they can; returns the
// angle (radians) they cannot hold (0 for three rotation channels).
double SetBvhLocalRotation(const BvhJoint& joint, const Eigen::Matrix3d& R, std::span<double> frame);
// Writes the joint's position channels so that offset + position = t (where it has them).
void SetBvhLocalTranslation(const BvhJoint& joint, const Eigen::Vector3d& t, std::span<double> frame);

// Rest-pose extent of the skeleton: the largest minus the smallest y of every joint and End Site.
double BvhRestHeight(const Bvh& bvh);

// The motion at another frame rate: rotations interpolated per joint along the shortest arc
// (slerp of the local rotations), positions linearly; frame i at time i / fps, for every time
// within the original's span. Precondition: fps > 0 and bvh has frames.
Bvh ResampleBvh(const Bvh& bvh, double fps);

}  // namespace fba::body
