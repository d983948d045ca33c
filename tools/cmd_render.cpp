// fba render: plays a FAP track (.fap, or .fba decoded on the fly) on a face model into an MP4,
// a Y4M or a folder of PNGs; frame by frame, so `fba render - -o -` plays a pipe into a pipe.
// An .fba stream with body data plays on the figure instead (tools/cmd_body.cpp).
// fba compare: FAP-domain error between two tracks and, with --render, PSNR/SSIM of their
// renders and an optional side-by-side video.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>

#include "fba/analysis/landmark_csv.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "fba/render/face_shapes.h"
#include "fba/render/metrics.h"
#include "fba/render/renderer.h"
#include "fba/track_metrics.h"
#include "fba/video/video_writer.h"
#include "tools/body_commands.h"
#include "tools/commands.h"
#include "tools/render_common.h"
#include "tools/track_source.h"

namespace fba::cli {
namespace {

render::Renderer MakeRenderer(const std::string& model, Size size, int supersample) {
  render::RenderOptions options;
  options.width = size.width;
  options.height = size.height;
  options.supersample = supersample;
  return ValueOrThrow(render::Renderer::Create(ValueOrThrow(render::LoadModel(model)), options));
}

// --points-out: every feature point of the posed model that sits on a vertex, in model units
// and projected to the output picture's pixels (the feature-point CSV of fba analyze).
analysis::PointCsvFrame PosedFeaturePoints(const render::Renderer& renderer, int64_t frame_number, double time) {
  analysis::PointCsvFrame out;
  out.frame_number = frame_number;
  out.time = time;
  out.pixels.emplace();
  for (const auto& [id, vertex] : renderer.model().feature_vertices) {
    const render::Vec3f p = renderer.posed_positions()[vertex];
    out.points.set(id, {p.x, p.y, p.z});
    if (const auto px = renderer.ProjectToPixels(p)) out.pixels->set(id, {(*px)[0], (*px)[1], 0});
  }
  return out;
}

struct RenderArgs {
  std::string points_out;
  std::string input, output, model = "default", size = "512x512";
  int frames = -1, supersample = 1;
  bool realtime = false;
  BodyCliOptions body;
};

void RunRender(const RenderArgs& args) {
  const Size size = ParseSize(args.size);
  if (args.frames == 0) throw CliError("--frames 0: nothing to render");
  const bool to_stdout = args.output == "-";
  if (to_stdout) PrepareVideoOnStdout();
  TrackSource source(args.input);
  // A stream with body data plays on the figure (the face, if any, on its neck).
  if (source.IsFigureStream()) {
    if (!args.points_out.empty()) throw CliError("--points-out: feature points are a face's; " + source.name() + " carries a body");
    return RunFigureStreamRender({source.name(), args.output, args.model, args.size, args.frames, args.supersample, args.realtime},
                                 args.body, source);
  }
  if (!args.body.face.empty()) throw CliError("--face applies to body tracks; " + source.name() + " is a face track");
  render::Renderer renderer = MakeRenderer(args.model, size, args.supersample);
  const size_t limit = args.frames > 0 ? static_cast<size_t>(args.frames) : std::numeric_limits<size_t>::max();
  const auto announced = static_cast<size_t>(source.announced_frames());
  std::unique_ptr<video::VideoWriter> writer;
  render::FapHold hold;
  render::Image image;
  FapFrame frame;
  Pacer pacer;
  Progress progress("rendering", std::min(limit, announced));
  size_t count = 0;
  analysis::PointCsvWriter points(true, true, true, false);
  // Each frame is rendered and written as soon as the input completes it.
  while (count < limit && source.Next(frame)) {
    if (!writer) writer = ValueOrThrow(video::VideoWriter::Open(args.output, size.width, size.height, source.fps()));
    renderer.Render(hold.Apply(frame), image);
    if (args.realtime) pacer.Wait(static_cast<int64_t>(count), source.fps());
    if (Status written = writer->Write(image); !written.ok()) {
      if (writer->broken_pipe()) return;  // the player closed the pipe: done, exit 0
      ThrowIfError(written);
    }
    if (!args.points_out.empty()) {
      const double time = source.fps() > 0 ? static_cast<double>(count) / source.fps() : 0.0;
      points.Add(PosedFeaturePoints(renderer, static_cast<int64_t>(count), time));
    }
    progress.Update(++count);
  }
  if (!writer) throw CliError(source.name() + ": the track has no frames");
  if (Status closed = writer->Close(); !closed.ok()) {
    if (writer->broken_pipe()) return;
    ThrowIfError(closed);
  }
  if (!args.points_out.empty()) ThrowIfError(WriteFileAtomic(args.points_out, points.text()));
  // The summary goes to stdout, unless stdout carries the video itself.
  std::fprintf(to_stdout ? stderr : stdout, "%s: %zu frames, %dx%d, %g fps, %s\n",
               to_stdout ? "<stdout>" : args.output.c_str(), count, size.width, size.height, source.fps(),
               writer->encoder_name().c_str());
}

struct CompareArgs {
  std::string a, b, output, model = "default", size = "256x256";
  bool render = false, per_frame = false;
  BodyCliOptions body;
};

void PrintFapErrors(const std::string& a, const std::string& b, const TrackError& e) {
  std::printf("frames: %s %zu, %s %zu, compared %zu\n", a.c_str(), e.frames_a, b.c_str(), e.frames_b, e.frames_compared);
  std::printf("fap error: max %g, rms %.4f (FAP units, over %d active low-level FAPs)\n", e.max_abs, e.rms, e.active_faps);
  for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
    const FapError& f = e.per_fap[static_cast<size_t>(n - 1)];
    if (!f.active) continue;
    const FapInfo& info = Fap(n);
    std::printf("  %2d %-22s max %8g  rms %10.4f  %s\n", n, std::string(info.name).c_str(), f.max_abs, f.rms,
                std::string(FapUnitName(info.unit)).c_str());
  }
  std::printf("high-level: viseme mismatches %lld frames, expression mismatches %lld frames\n",
              static_cast<long long>(e.viseme_mismatches), static_cast<long long>(e.expression_mismatches));
}

void RunCompare(const CompareArgs& args) {
  const FapTrack a = ReadTrack(args.a), b = ReadTrack(args.b);
  const TrackError e = CompareTracks(a, b);
  PrintFapErrors(args.a, args.b, e);
  if (!args.render && args.output.empty()) return;
  const size_t count = e.frames_compared;
  if (count == 0) throw CliError("no frames to render: one of the tracks is empty");
  const Size size = ParseSize(args.size);
  render::Renderer ra = MakeRenderer(args.model, size, 1), rb = MakeRenderer(args.model, size, 1);
  std::unique_ptr<video::VideoWriter> writer;
  if (!args.output.empty())
    writer = ValueOrThrow(video::VideoWriter::Open(args.output, 3 * size.width, size.height, a.fps));
  render::FapHold hold_a, hold_b;
  render::Image ia, ib;
  PictureComparison pictures;
  double vertex_max = 0, vertex_sq = 0;
  Progress progress("comparing", count);
  for (size_t i = 0; i < count; ++i) {
    ra.Render(hold_a.Apply(a.frames[i]), ia);
    rb.Render(hold_b.Apply(b.frames[i]), ib);
    const auto [psnr, ssim] = pictures.Add(ia, ib);
    const render::VertexError ve = ValueOrThrow(render::VertexDisplacement(ra.posed_positions(), rb.posed_positions()));
    vertex_max = std::max(vertex_max, ve.max);
    vertex_sq += ve.rms * ve.rms;
    if (args.per_frame)
      std::printf("frame %zu: psnr %s dB, ssim %.6f, vertex max %.6f\n", i, render::FormatPsnr(psnr).c_str(), ssim, ve.max);
    if (writer) ThrowIfError(writer->Write(ValueOrThrow(render::SideBySide(ia, ib))));
    progress.Update(i + 1);
  }
  if (writer) ThrowIfError(writer->Close());
  pictures.Print(size);
  std::printf("vertex error (model units): max %.6f, rms %.6f\n", vertex_max,
              std::sqrt(vertex_sq / static_cast<double>(count)));
  if (writer) std::printf("%s: %zu side-by-side frames (a | b | difference)\n", args.output.c_str(), count);
}

}  // namespace

void AddRenderCommands(CLI::App& app) {
  auto render_args = std::make_shared<RenderArgs>();
  CLI::App* render = app.add_subcommand("render", "Render a FAP or BAP track (.fap, .fba, .bap, .bvh) to .mp4, .y4m or a folder of PNGs");
  render->add_option("input", render_args->input, "track: .fap or .fba, '-' (standard input, either), or a body: .bap or .bvh")
      ->required();
  render->add_option("-o,--output", render_args->output, "OUT.mp4, OUT.y4m, DIR/ for PNG frames, or '-' (Y4M on stdout)")
      ->required();
  render->add_flag("--realtime", render_args->realtime, "pace the output to the track's frame rate (live playback)");
  render->add_option("--size", render_args->size, "picture size WxH (default 512x512)");
  render->add_option("--model", render_args->model, "face model: 'default' or a Candide-3 .wfm file");
  render->add_option("--frames", render_args->frames, "render only the first N frames");
  render->add_option("--supersample", render_args->supersample, "anti-aliasing: K x K samples per pixel (1..4)");
  render->add_option("--points-out", render_args->points_out,
                     "also write the posed feature points (model units and pixels) as a points CSV");
  AddBodyOptions(render, render_args->body, true);
  render->callback([render_args] {
    const RenderArgs& a = *render_args;
    if (!IsBodyInput(a.input)) return RunRender(a);
    if (!a.points_out.empty()) throw CliError("--points-out: feature points are a face's; " + a.input + " is a body track");
    RunBodyRender({a.input, a.output, a.model, a.size, a.frames, a.supersample, a.realtime}, a.body);
  });

  auto compare_args = std::make_shared<CompareArgs>();
  CLI::App* compare = app.add_subcommand("compare", "Error between two face or two body tracks; with --render, PSNR/SSIM");
  compare->add_option("a", compare_args->a, "reference track (.fap or .fba; a body: .bap or .bvh)")->required();
  compare->add_option("b", compare_args->b, "track to compare (.fap or .fba; a body: .bap or .bvh)")->required();
  compare->add_flag("--render", compare_args->render, "also render both and report PSNR, SSIM and vertex error");
  compare->add_option("-o,--output", compare_args->output, "write a side-by-side video (a | b | difference)");
  compare->add_option("--size", compare_args->size, "render size WxH (default 256x256)");
  compare->add_option("--model", compare_args->model, "face model: 'default' or a Candide-3 .wfm file");
  compare->add_flag("--per-frame", compare_args->per_frame, "print PSNR/SSIM for every frame");
  AddBodyOptions(compare, compare_args->body, false);
  compare->callback([compare_args] {
    const CompareArgs& a = *compare_args;
    if (IsBodyInput(a.a) != IsBodyInput(a.b)) throw CliError("compare: " + a.a + " and " + a.b + " are not both face or both body tracks");
    if (!IsBodyInput(a.a)) return RunCompare(a);
    RunBodyCompare({a.a, a.b, a.output, a.size, a.render, a.per_frame}, a.body);
  });
}

}  // namespace fba::cli
