// fba render: plays a FAP track (.fap, or .fba decoded on the fly) on a face model into an MP4,
// a Y4M or a folder of PNGs. fba compare: FAP-domain error between two tracks and, with
// --render, PSNR/SSIM of their renders and an optional side-by-side video.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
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
#include "tools/commands.h"

#if __has_include("codec/decoder.h")
#include "codec/decoder.h"
#define FBA_RENDER_HAS_DECODER 1
#endif

namespace fba::cli {
namespace {

struct Size {
  int width = 512, height = 512;
};

Size ParseSize(const std::string& text) {
  Size s;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &s.width, &x, &s.height, &extra) != 3 || (x != 'x' && x != 'X') ||
      s.width < 1 || s.height < 1 || s.width > render::kMaxImageSide || s.height > render::kMaxImageSide)
    throw CliError("--size '" + text + "': expected WxH with each side 1.." + std::to_string(render::kMaxImageSide));
  return s;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

FapTrack LoadTrack(const std::string& path) {
  const std::string ext = Lower(std::filesystem::path(path).extension().string());
  if (ext == ".fap") {
    FapReadResult read = ValueOrThrow(ReadFapFile(path));
    for (const std::string& w : read.warnings) std::fprintf(stderr, "fba: warning: %s\n", w.c_str());
    return std::move(read.track);
  }
  if (ext == ".fba") {
#ifdef FBA_RENDER_HAS_DECODER
    const std::string bytes = ValueOrThrow(ReadWholeFile(path));
    codec::DecoderOptions options;
    options.source_name = path;
    codec::DecodeResult decoded = codec::DecodeStream(bytes, options);
    for (const std::string& w : decoded.warnings) std::fprintf(stderr, "fba: warning: %s\n", w.c_str());
    ThrowIfError(decoded.error);
    return std::move(decoded.track);
#else
    throw CliError(path + ": .fba input needs the codec, which this build does not have");
#endif
  }
  throw CliError(path + ": expected a .fap or .fba file");
}

// A progress bar on stderr, only when stderr is a terminal.
class Progress {
 public:
  Progress(const char* label, size_t total) : label_(label), total_(total), enabled_(isatty(2) && total > 1) {}
  void Update(size_t done) {
    if (!enabled_) return;
    const int percent = static_cast<int>(100 * done / total_);
    if (percent == last_) return;
    last_ = percent;
    const int filled = percent * 30 / 100;
    std::fprintf(stderr, "\r%s [%.*s%.*s] %3d%% %zu/%zu", label_, filled, "##############################", 30 - filled,
                 "..............................", percent, done, total_);
    std::fflush(stderr);
  }
  ~Progress() {
    if (enabled_ && last_ >= 0) std::fprintf(stderr, "\n");
  }

 private:
  const char* label_;
  size_t total_;
  bool enabled_;
  int last_ = -1;
};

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
};

void RunRender(const RenderArgs& args) {
  const Size size = ParseSize(args.size);
  const FapTrack track = LoadTrack(args.input);
  if (track.frames.empty()) throw CliError(args.input + ": the track has no frames");
  size_t count = track.frames.size();
  if (args.frames >= 0) count = std::min(count, static_cast<size_t>(args.frames));
  if (count == 0) throw CliError("--frames 0: nothing to render");
  render::Renderer renderer = MakeRenderer(args.model, size, args.supersample);
  auto writer = ValueOrThrow(video::VideoWriter::Open(args.output, size.width, size.height, track.fps));
  render::FapHold hold;
  render::Image image;
  Progress progress("rendering", count);
  analysis::PointCsvWriter points(true, true, true, false);
  for (size_t i = 0; i < count; ++i) {
    renderer.Render(hold.Apply(track.frames[i]), image);
    ThrowIfError(writer->Write(image));
    if (!args.points_out.empty()) points.Add(PosedFeaturePoints(renderer, static_cast<int64_t>(i), track.time_of(i)));
    progress.Update(i + 1);
  }
  ThrowIfError(writer->Close());
  if (!args.points_out.empty()) ThrowIfError(WriteFileAtomic(args.points_out, points.text()));
  std::printf("%s: %zu frames, %dx%d, %g fps, %s\n", args.output.c_str(), count, size.width, size.height, track.fps,
              writer->encoder_name().c_str());
}

struct CompareArgs {
  std::string a, b, output, model = "default", size = "256x256";
  bool render = false, per_frame = false;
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
  const FapTrack a = LoadTrack(args.a), b = LoadTrack(args.b);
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
  double mse_sum = 0, min_psnr = INFINITY, ssim_sum = 0, min_ssim = 1, vertex_max = 0, vertex_sq = 0;
  Progress progress("comparing", count);
  for (size_t i = 0; i < count; ++i) {
    ra.Render(hold_a.Apply(a.frames[i]), ia);
    rb.Render(hold_b.Apply(b.frames[i]), ib);
    const double psnr = ValueOrThrow(render::Psnr(ia, ib)), ssim = ValueOrThrow(render::Ssim(ia, ib));
    const render::VertexError ve = ValueOrThrow(render::VertexDisplacement(ra.posed_positions(), rb.posed_positions()));
    mse_sum += std::isinf(psnr) ? 0.0 : 255.0 * 255.0 / std::pow(10.0, psnr / 10.0);
    min_psnr = std::min(min_psnr, psnr);
    ssim_sum += ssim;
    min_ssim = std::min(min_ssim, ssim);
    vertex_max = std::max(vertex_max, ve.max);
    vertex_sq += ve.rms * ve.rms;
    if (args.per_frame)
      std::printf("frame %zu: psnr %s dB, ssim %.6f, vertex max %.6f\n", i, render::FormatPsnr(psnr).c_str(), ssim, ve.max);
    if (writer) ThrowIfError(writer->Write(ValueOrThrow(render::SideBySide(ia, ib))));
    progress.Update(i + 1);
  }
  if (writer) ThrowIfError(writer->Close());
  const double mean_mse = mse_sum / static_cast<double>(count);
  const double mean_psnr = mean_mse == 0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mean_mse);
  std::printf("psnr (luma, %dx%d): mean %s dB (from the mean MSE), min %s dB\n", size.width, size.height,
              render::FormatPsnr(mean_psnr).c_str(), render::FormatPsnr(min_psnr).c_str());
  std::printf("ssim (luma, 8x8 windows): mean %.6f, min %.6f\n", ssim_sum / static_cast<double>(count), min_ssim);
  std::printf("vertex error (model units): max %.6f, rms %.6f\n", vertex_max,
              std::sqrt(vertex_sq / static_cast<double>(count)));
  if (writer) std::printf("%s: %zu side-by-side frames (a | b | difference)\n", args.output.c_str(), count);
}

}  // namespace

void AddRenderCommands(CLI::App& app) {
  auto render_args = std::make_shared<RenderArgs>();
  CLI::App* render = app.add_subcommand("render", "Render a FAP track (.fap or .fba) to .mp4, .y4m or a folder of PNGs");
  render->add_option("input", render_args->input, "FAP track: .fap or .fba")->required();
  render->add_option("-o,--output", render_args->output, "OUT.mp4, OUT.y4m, or DIR/ for PNG frames")->required();
  render->add_option("--size", render_args->size, "picture size WxH (default 512x512)");
  render->add_option("--model", render_args->model, "face model: 'default' or a Candide-3 .wfm file");
  render->add_option("--frames", render_args->frames, "render only the first N frames");
  render->add_option("--supersample", render_args->supersample, "anti-aliasing: K x K samples per pixel (1..4)");
  render->add_option("--points-out", render_args->points_out,
                     "also write the posed feature points (model units and pixels) as a points CSV");
  render->callback([render_args] { RunRender(*render_args); });

  auto compare_args = std::make_shared<CompareArgs>();
  CLI::App* compare = app.add_subcommand("compare", "FAP-domain error between two tracks; with --render, PSNR/SSIM");
  compare->add_option("a", compare_args->a, "reference track (.fap or .fba)")->required();
  compare->add_option("b", compare_args->b, "track to compare (.fap or .fba)")->required();
  compare->add_flag("--render", compare_args->render, "also render both and report PSNR, SSIM and vertex error");
  compare->add_option("-o,--output", compare_args->output, "write a side-by-side video (a | b | difference)");
  compare->add_option("--size", compare_args->size, "render size WxH (default 256x256)");
  compare->add_option("--model", compare_args->model, "face model: 'default' or a Candide-3 .wfm file");
  compare->add_flag("--per-frame", compare_args->per_frame, "print PSNR/SSIM for every frame");
  compare->callback([compare_args] { RunCompare(*compare_args); });
}

}  // namespace fba::cli
