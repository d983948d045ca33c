// Body tracks on the command line: `fba render BODY.bap|BODY.bvh` (the default humanoid, with a
// face on its neck when --face names a face track), `fba compare A B` for two body tracks (per
// BAP, per joint, at the end effectors; with --render PSNR/SSIM and a side-by-side video), and
// `fba convert`: BVH motion capture to a .bap track and a .bap track back to BVH.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fba/bap_file.h"
#include "fba/body/body_metrics.h"
#include "fba/body/bvh.h"
#include "fba/body/bvh_convert.h"
#include "fba/body/joint_map.h"
#include "fba/body_render/body_renderer.h"
#include "fba/file_io.h"
#include "fba/render/face_model.h"
#include "fba/render/metrics.h"
#include "fba/video/video_writer.h"
#include "tools/bap_options.h"
#include "tools/body_commands.h"
#include "tools/commands.h"
#include "tools/render_common.h"
#include "tools/track_source.h"
#include "tools/track_summary.h"

namespace fba::cli {
namespace {

using body::Humanoid;

bool HasSuffix(const std::string& path, const std::string& suffix) {
  if (path.size() < suffix.size()) return false;
  for (size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(path[path.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

body::AxisSigns ParseAxes(const std::string& text) {
  if (text == "table") return body::AxisSigns::kTable;
  if (text == "positive") return body::AxisSigns::kPositive;
  throw CliError("--bap-axes '" + text + "': expected table or positive");
}

// --joint-map: a built-in map's name, or a map file; unset: the built-in map that fits.
body::JointMap JointMapFor(const body::Bvh& bvh, const std::string& option) {
  const Humanoid& h = Humanoid::Default();
  if (option.empty()) return ValueOrThrow(body::GuessJointMap(bvh, h));
  if (body::BuiltinJointMapText(option)) return ValueOrThrow(body::BuiltinJointMap(option, h));
  return ValueOrThrow(body::LoadJointMap(option, h));
}

body::Bvh ReadBvh(const std::string& path) {
  body::BvhReadOptions options;
  options.source_name = path;
  body::BvhReadResult read = ValueOrThrow(body::ReadBvhFile(path, options));
  PrintWarnings(read.warnings);
  return std::move(read.bvh);
}

BapTrack ReadBap(const std::string& path, const BodyCliOptions& options) {
  BapReadOptions read_options;
  read_options.source_name = path;
  read_options.angle_unit = ParseBapAngleUnit(options.bap_angle_unit);
  BapReadResult read = ValueOrThrow(ReadBapFile(path, read_options));
  PrintWarnings(read.warnings);
  return std::move(read.track);
}

void PrintConversionReport(const std::string& source, const body::ConversionReport& r) {
  std::fprintf(stderr, "%s: joint map '%s', %.6g m per BVH unit\n", source.c_str(), r.map_name.c_str(), r.scale);
  auto list = [](const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  };
  if (!r.without_bap.empty())
    std::fprintf(stderr, "%s: BVH joints with no BAP: %s\n", source.c_str(), list(r.without_bap).c_str());
  if (!r.not_in_map.empty())
    std::fprintf(stderr, "%s: BVH joints the map does not name (no BAP either): %s\n", source.c_str(), list(r.not_in_map).c_str());
  for (const auto& res : r.residuals)
    std::fprintf(stderr, "%s: %s turns up to %.4g deg (frame %zu) that its BAPs cannot hold\n", source.c_str(),
                 res.bvh_joint.c_str(), res.max_degrees, res.frame);
  PrintWarnings(r.warnings);
}

body::ConvertOptions ConvertOptionsFor(const BodyCliOptions& options, std::optional<double> fps) {
  body::ConvertOptions c;
  c.signs = ParseAxes(options.bap_axes);
  c.fps = fps;
  return c;
}

// A body track from a .bap file, or from a .bvh file through its joint map.
BapTrack LoadBodyTrack(const std::string& path, const BodyCliOptions& options, bool report) {
  if (HasSuffix(path, ".bap")) {
    if (!options.joint_map.empty()) throw CliError("--joint-map applies to .bvh inputs; " + path + " is a .bap track");
    return ReadBap(path, options);
  }
  if (!options.bap_angle_unit.empty()) throw CliError("--bap-angle-unit applies to .bap inputs; " + path + " is BVH");
  const body::Bvh bvh = ReadBvh(path);
  body::BvhToBapResult converted =
      ValueOrThrow(body::BvhToBap(bvh, JointMapFor(bvh, options.joint_map), Humanoid::Default(), ConvertOptionsFor(options, {})));
  if (report) PrintConversionReport(path, converted.report);
  return std::move(converted.track);
}

void Truncate(BapTrack& track, int frames) {
  if (frames > 0 && track.frames.size() > static_cast<size_t>(frames)) track.frames.resize(static_cast<size_t>(frames));
}

render::BodyRenderOptions RenderOptionsFor(Size size, int supersample, body::AxisSigns signs, const render::Box3& area) {
  render::BodyRenderOptions o;
  o.width = size.width;
  o.height = size.height;
  o.supersample = supersample;
  o.signs = signs;
  o.floor_area = area;
  return o;
}

}  // namespace

bool IsBodyInput(const std::string& path) { return HasSuffix(path, ".bap") || HasSuffix(path, ".bvh"); }

void AddBodyOptions(CLI::App* command, BodyCliOptions& options, bool render) {
  command->add_option("--bap-axes", options.bap_axes,
                      "body tracks: how a BAP turns its joint: table (the BAP table's axis signs, default) or positive");
  AddBapAngleUnitOption(command, options.bap_angle_unit,
                        "a .bap file's rotations: rad1e5 (1e-5 rad) or halfturn (100000 = 180 deg); default: by the "
                        "file");
  command->add_option("--joint-map", options.joint_map,
                      "a .bvh input's joint map: a map file, or 'cmu' / 'hanim'; default: the built-in map that fits");
  if (render)
    command->add_option("--face", options.face, "body tracks: a face track (.fap or .fba) played on the body's neck");
}

namespace {

// Plays `track` on the default humanoid, with `face` on its neck from body frame `face_offset`
// on (frame for frame; before it the face rests, past its end it holds).
void RenderFigure(const BodyRenderRequest& request, const BodyCliOptions& options, BapTrack& track,
                  const FapTrack& face, size_t face_offset) {
  const Size size = ParseSize(request.size);
  const bool to_stdout = request.output == "-";
  const body::AxisSigns signs = ParseAxes(options.bap_axes);
  Truncate(track, request.frames);
  if (track.frames.empty()) throw CliError(request.input + ": the track has no frames");
  std::optional<render::FaceModel> face_model;
  if (!face.frames.empty()) face_model = ValueOrThrow(render::LoadModel(request.model));
  const Humanoid& h = Humanoid::Default();
  // The camera frames the whole motion, so the body never leaves the picture.
  const render::Box3 bounds = render::MotionBounds(h, track, signs);
  const render::Camera camera = render::FramingBodyCamera(bounds, static_cast<double>(size.width) / size.height);
  render::BodyRenderer renderer = ValueOrThrow(render::BodyRenderer::Create(
      h, camera, RenderOptionsFor(size, request.supersample, signs, bounds), std::move(face_model)));
  render::FigurePlayer player(renderer, track.angle_unit);
  std::unique_ptr<video::VideoWriter> writer = ValueOrThrow(video::VideoWriter::Open(request.output, size.width, size.height, track.fps));
  render::Image image;
  Pacer pacer;
  Progress progress("rendering", track.frames.size());
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const bool has_face = i >= face_offset && i - face_offset < face.frames.size();
    player.Render(has_face ? &face.frames[i - face_offset] : nullptr, &track.frames[i], image);
    if (request.realtime) pacer.Wait(static_cast<int64_t>(i), track.fps);
    if (Status written = writer->Write(image); !written.ok()) {
      if (writer->broken_pipe()) return;  // the player closed the pipe: done, exit 0
      ThrowIfError(written);
    }
    progress.Update(i + 1);
  }
  if (Status closed = writer->Close(); !closed.ok()) {
    if (writer->broken_pipe()) return;
    ThrowIfError(closed);
  }
  std::fprintf(to_stdout ? stderr : stdout, "%s: %zu frames, %dx%d, %g fps, %s (body, %zu triangles%s)\n",
               to_stdout ? "<stdout>" : request.output.c_str(), track.frames.size(), size.width, size.height, track.fps,
               writer->encoder_name().c_str(), renderer.triangle_count(), renderer.has_face() ? ", with the face" : "");
}

}  // namespace

void RunBodyRender(const BodyRenderRequest& request, const BodyCliOptions& options) {
  ParseSize(request.size);
  if (request.frames == 0) throw CliError("--frames 0: nothing to render");
  if (request.input == "-") throw CliError("-: standard input carries face tracks only; give the body track's file");
  if (request.output == "-") PrepareVideoOnStdout();
  ParseAxes(options.bap_axes);
  BapTrack track = LoadBodyTrack(request.input, options, true);
  FapTrack face;
  if (!options.face.empty()) face = ReadTrack(options.face);
  RenderFigure(request, options, track, face, 0);
}

void RunFigureStreamRender(const BodyRenderRequest& request, const BodyCliOptions& options, TrackSource& source) {
  if (!options.joint_map.empty()) throw CliError("--joint-map applies to .bvh inputs; " + source.name() + " is a stream");
  ParseAxes(options.bap_axes);
  const std::optional<BapAngleUnit> unit = ParseBapAngleUnit(options.bap_angle_unit);
  // The whole stream is decoded first: the camera frames the whole motion (face streams play
  // frame by frame).
  TrackSource::Figure figure = source.ReadFigure();
  if (unit) figure.body.angle_unit = *unit;
  if (!options.face.empty()) {
    if (!figure.face.frames.empty())
      throw CliError("--face: " + source.name() + " carries its own face; --face applies to body-only inputs");
    figure.face = ReadTrack(options.face);
    figure.face_offset = 0;
  }
  RenderFigure(request, options, figure.body, figure.face, figure.face_offset);
}

void RunBodyCompare(const BodyCompareRequest& request, const BodyCliOptions& options) {
  const body::AxisSigns signs = ParseAxes(options.bap_axes);
  const BapTrack a = LoadBodyTrack(request.a, options, false), b = LoadBodyTrack(request.b, options, false);
  const Humanoid& h = Humanoid::Default();
  const body::BodyTrackError e = body::CompareBodyTracks(a, b, h, signs);
  std::printf("frames: %s %zu, %s %zu, compared %zu\n", request.a.c_str(), e.frames_a, request.b.c_str(), e.frames_b,
              e.frames_compared);
  std::printf("bap error (rotations in degrees, translations in mm):\n");
  for (int bap = 1; bap <= kNumStandardBaps; ++bap) {
    if (!e.active[static_cast<size_t>(bap - 1)]) continue;
    const body::MaxRms& m = e.per_bap[static_cast<size_t>(bap - 1)];
    std::printf("  %3d %-34s max %10.5f  rms %10.5f\n", bap, std::string(Bap(bap).name).c_str(), m.max, m.rms);
  }
  std::printf("joint angle error (degrees between local rotations): max %.5f, rms %.5f\n", e.joint_degrees.max,
              e.joint_degrees.rms);
  for (int k = 0; k < h.size(); ++k) {
    const body::MaxRms& m = e.per_joint[static_cast<size_t>(k)];
    if (m.max > 0) std::printf("  %-22s max %10.5f  rms %10.5f  (frame %zu)\n", h.joint(k).name.c_str(), m.max, m.rms, m.max_frame);
  }
  std::printf("end-effector position error (cm): max %.4f, rms %.4f\n", e.end_effector_cm.max, e.end_effector_cm.rms);
  const auto effectors = h.end_effectors();
  for (size_t s = 0; s < effectors.size(); ++s) {
    const body::MaxRms& m = e.per_end_effector[s];
    std::printf("  %-22s max %10.4f  rms %10.4f\n", h.sites()[static_cast<size_t>(effectors[s])].name.c_str(), m.max, m.rms);
  }
  // Two BVH files of one skeleton (a round trip): their own channels, joint by joint.
  if (HasSuffix(request.a, ".bvh") && HasSuffix(request.b, ".bvh")) {
    const body::Bvh ba = ReadBvh(request.a), bb = ReadBvh(request.b);
    if (auto m = body::CompareBvhMotions(ba, bb); m.ok()) {
      std::printf("bvh rotation error (degrees): max %.5f (%s), rms %.5f\n", m->rotation_degrees.max, m->worst_joint.c_str(),
                  m->rotation_degrees.rms);
      std::printf("bvh root position error: max %.5f units = %.5f %% of the skeleton's height (%.3f units)\n",
                  m->root_position.max, m->rest_height > 0 ? 100 * m->root_position.max / m->rest_height : 0.0, m->rest_height);
    }
  }
  if (!request.render && request.output.empty()) return;
  const size_t count = e.frames_compared;
  if (count == 0) throw CliError("no frames to render: one of the tracks is empty");
  const Size size = ParseSize(request.size);
  // One camera for both, framing both motions.
  render::Box3 bounds = render::MotionBounds(h, a, signs);
  const render::Box3 bounds_b = render::MotionBounds(h, b, signs);
  bounds.Add(bounds_b.lo);
  bounds.Add(bounds_b.hi);
  const render::Camera camera = render::FramingBodyCamera(bounds, static_cast<double>(size.width) / size.height);
  const render::BodyRenderOptions ro = RenderOptionsFor(size, 1, signs, bounds);
  render::BodyRenderer ra = ValueOrThrow(render::BodyRenderer::Create(h, camera, ro));
  render::BodyRenderer rb = ValueOrThrow(render::BodyRenderer::Create(h, camera, ro));
  render::FigurePlayer pa(ra, a.angle_unit), pb(rb, b.angle_unit);
  std::unique_ptr<video::VideoWriter> writer;
  if (!request.output.empty()) writer = ValueOrThrow(video::VideoWriter::Open(request.output, 3 * size.width, size.height, a.fps));
  render::Image ia, ib;
  PictureComparison pictures;
  Progress progress("comparing", count);
  for (size_t i = 0; i < count; ++i) {
    pa.Render(nullptr, &a.frames[i], ia);
    pb.Render(nullptr, &b.frames[i], ib);
    const auto [psnr, ssim] = pictures.Add(ia, ib);
    if (request.per_frame) std::printf("frame %zu: psnr %s dB, ssim %.6f\n", i, render::FormatPsnr(psnr).c_str(), ssim);
    if (writer) ThrowIfError(writer->Write(ValueOrThrow(render::SideBySide(ia, ib))));
    progress.Update(i + 1);
  }
  if (writer) ThrowIfError(writer->Close());
  pictures.Print(size);
  if (writer) std::printf("%s: %zu side-by-side frames (a | b | difference)\n", request.output.c_str(), count);
}

namespace {

struct ConvertArgs {
  std::string input, output, skeleton, bap_dialect = "canonical";
  double fps = 0;
  BodyCliOptions body;
};

void RunConvert(const ConvertArgs& args) {
  const Humanoid& h = Humanoid::Default();
  const std::optional<double> fps = args.fps > 0 ? std::optional<double>(args.fps) : std::nullopt;
  const body::ConvertOptions options = ConvertOptionsFor(args.body, fps);
  std::string text;
  std::string summary;
  if (HasSuffix(args.input, ".bvh") && HasSuffix(args.output, ".bap")) {
    if (!args.skeleton.empty()) throw CliError("--skeleton applies to .bap -> .bvh");
    if (!args.body.bap_angle_unit.empty()) throw CliError("--bap-angle-unit applies to .bap inputs");
    const body::Bvh bvh = ReadBvh(args.input);
    body::BvhToBapResult converted = ValueOrThrow(body::BvhToBap(bvh, JointMapFor(bvh, args.body.joint_map), h, options));
    PrintConversionReport(args.input, converted.report);
    const auto dialect = BapDialectByName(args.bap_dialect);
    if (!dialect) throw CliError("--bap-dialect '" + args.bap_dialect + "': expected one of " + BapDialectNames());
    BapWriteOptions write;
    write.dialect = *dialect;
    BapWriteResult written = ValueOrThrow(WriteBapText(converted.track, write));
    PrintWarnings(written.warnings);
    text = std::move(written.text);
    summary = std::to_string(converted.track.frames.size()) + " frames at " + FormatNumber(converted.track.fps) + " fps";
  } else if (HasSuffix(args.input, ".bap") && HasSuffix(args.output, ".bvh")) {
    const BapTrack track = ReadBap(args.input, args.body);
    // The skeleton to drive: a BVH file's (its motion is ignored), else the humanoid's own.
    body::Bvh skeleton;
    body::JointMap map;
    if (args.skeleton.empty()) {
      skeleton = body::HumanoidSkeleton(h);
      map = args.body.joint_map.empty() ? ValueOrThrow(body::BuiltinJointMap("hanim", h)) : JointMapFor(skeleton, args.body.joint_map);
    } else {
      skeleton = ReadBvh(args.skeleton);
      map = JointMapFor(skeleton, args.body.joint_map);
    }
    const body::Bvh out = ValueOrThrow(body::BapToBvh(track, skeleton, map, h, options));
    text = body::WriteBvhText(out);
    summary = std::to_string(out.frames()) + " frames at " + FormatNumber(out.fps()) + " fps, joint map '" + map.name + "'";
  } else {
    throw CliError("convert: expected IN.bvh -o OUT.bap or IN.bap -o OUT.bvh");
  }
  // Everything is checked before the first byte is written: a failure leaves no output.
  ThrowIfError(WriteFileAtomic(args.output, text));
  std::printf("%s: %s\n", args.output.c_str(), summary.c_str());
}

}  // namespace

void AddConvertCommand(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand("convert", "Convert BVH motion capture to a .bap body track, or a .bap track to BVH");
  cmd->add_option("input", args->input, "IN.bvh or IN.bap")->required();
  cmd->add_option("-o,--output", args->output, "OUT.bap or OUT.bvh")->required();
  cmd->add_option("--fps", args->fps, "resample to this frame rate (default: the input's)");
  cmd->add_option("--skeleton", args->skeleton, ".bap -> .bvh: drive this BVH file's skeleton (default: the humanoid's own)");
  cmd->add_option("--bap-dialect", args->bap_dialect, "the .bap output's dialect: " + BapDialectNames());
  AddBodyOptions(cmd, args->body, false);
  cmd->callback([args] { RunConvert(*args); });
}

}  // namespace fba::cli
