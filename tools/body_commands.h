// Body tracks on the command line (tools/cmd_body.cpp): `fba render` and `fba compare` hand
// .bap and .bvh inputs here; `fba convert` (registered in commands.h) turns BVH into BAP and back.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace fba::cli {

struct BodyCliOptions {
  std::string face;                // render: a .fap or .fba face track played on the body's neck
  std::string bap_axes = "table";  // table | positive (fba/body/humanoid.h AxisSigns)
  std::string bap_angle_unit;      // rad1e5 | halfturn: the unit of a .bap file's rotations
  std::string joint_map;           // a .bvh input's joint map: a file, or a built-in name
};
// --bap-axes, --bap-angle-unit, --joint-map, and for `render` also --face.
void AddBodyOptions(CLI::App* command, BodyCliOptions& options, bool render);

// .bap and .bvh files are body tracks.
bool IsBodyInput(const std::string& path);

struct BodyRenderRequest {
  std::string input, output, model, size;
  int frames = -1, supersample = 1;
  bool realtime = false;
};
void RunBodyRender(const BodyRenderRequest& request, const BodyCliOptions& options);
// An .fba stream with body data (TrackSource::IsFigureStream): its body, and its face on the neck.
class TrackSource;
void RunFigureStreamRender(const BodyRenderRequest& request, const BodyCliOptions& options, TrackSource& source);

struct BodyCompareRequest {
  std::string a, b, output, size;
  bool render = false, per_frame = false;
};
void RunBodyCompare(const BodyCompareRequest& request, const BodyCliOptions& options);

}  // namespace fba::cli
