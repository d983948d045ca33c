// `fba demo`: the whole chain on built-in data, no flags needed. It synthesizes the mixed
// timeline, encodes it, decodes it, renders original and decoded side by side (with their
// difference) into an MP4, and prints what the stream costs and how close it comes.
// `fba demo --analysis` runs the other direction (tools/cmd_demo_analysis.cpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "fba/render/face_shapes.h"
#include "fba/render/metrics.h"
#include "fba/render/renderer.h"
#include "fba/track_metrics.h"
#include "fba/video/video_writer.h"
#include "synthesis/synthesize.h"
#include "synthesis/timeline.h"
#include "tools/bench_core.h"
#include "tools/commands.h"
#include "tools/demo.h"

namespace fba::cli {
namespace {

constexpr uint64_t kDemoSeed = 1;

struct DemoArgs {
  std::string output = "fba-demo";
  bool analysis = false;
  std::string landmarks;
};

}  // namespace

RenderQuality RenderSideBySide(const FapTrack& original, const FapTrack& decoded, const std::string& path) {
  render::RenderOptions options;
  options.width = kDemoSide;
  options.height = kDemoSide;
  render::Renderer renderer = ValueOrThrow(render::Renderer::Create(render::DefaultFace(), options));
  auto writer = ValueOrThrow(video::VideoWriter::Open(path, 3 * kDemoSide, kDemoSide, original.fps));
  render::FapHold hold_a, hold_b;
  render::Image a, b;
  RenderQuality q;
  double mse_sum = 0;
  const size_t frames = std::min(original.frames.size(), decoded.frames.size());
  for (size_t i = 0; i < frames; ++i) {
    renderer.Render(hold_a.Apply(original.frames[i]), a);
    renderer.Render(hold_b.Apply(decoded.frames[i]), b);
    const double psnr = ValueOrThrow(render::Psnr(a, b)), ssim = ValueOrThrow(render::Ssim(a, b));
    mse_sum += std::isinf(psnr) ? 0.0 : 255.0 * 255.0 / std::pow(10.0, psnr / 10.0);
    q.min_psnr = std::min(q.min_psnr, psnr);
    q.mean_ssim += ssim;
    q.min_ssim = std::min(q.min_ssim, ssim);
    ThrowIfError(writer->Write(ValueOrThrow(render::SideBySide(a, b))));
  }
  ThrowIfError(writer->Close());
  const double n = static_cast<double>(std::max<size_t>(frames, 1));
  q.mean_psnr = mse_sum > 0 ? 10.0 * std::log10(255.0 * 255.0 * n / mse_sum) : INFINITY;
  q.mean_ssim /= n;
  q.encoder = writer->encoder_name();
  return q;
}

namespace {

std::string Emotions(const synthesis::Timeline& timeline) {
  std::string out;
  for (const synthesis::Keyframe& k : timeline.keys) {
    if (!out.empty()) out += ", ";
    out += k.emotion.name.empty() ? "angle" : k.emotion.name;
  }
  return out;
}

void RunDemo(const DemoArgs& args) {
  namespace fs = std::filesystem;
  if (!args.landmarks.empty() && !args.analysis) throw CliError("demo: --landmarks goes with --analysis");
  if (args.analysis) return RunAnalysisDemo(args.output, args.landmarks);
  const auto start = std::chrono::steady_clock::now();
  const synthesis::Timeline timeline = synthesis::DefaultMixedTimeline();
  synthesis::SynthOptions synth;
  synth.seed = kDemoSeed;
  synth.track_name = "fba demo: mixed timeline";
  const FapTrack original = ValueOrThrow(synthesis::SynthesizeTimeline(timeline, synth));

  codec::EncoderOptions enc;
  enc.fap_quant = kDemoQuant;
  enc.source_name = "demo track";
  const codec::EncodedStream stream = ValueOrThrow(codec::EncodeTrack(original, enc));
  const std::string_view stream_bytes(reinterpret_cast<const char*>(stream.bytes.data()), stream.bytes.size());
  codec::DecoderOptions dec;
  dec.source_name = "stream.fba";
  const codec::DecodeResult decoded = codec::DecodeStream(stream.bytes, dec);
  ThrowIfError(decoded.error);
  if (decoded.track.frames.size() != original.frames.size())
    throw CliError("demo: the decoder returned " + std::to_string(decoded.track.frames.size()) + " frames of " +
                   std::to_string(original.frames.size()));

  std::error_code ec;
  fs::create_directories(args.output, ec);
  if (ec || !fs::is_directory(args.output)) throw CliError(args.output + ": cannot create the output folder");
  const fs::path dir(args.output);
  const std::string original_text = WriteFapText(original), decoded_text = WriteFapText(decoded.track);
  ThrowIfError(WriteFileAtomic((dir / "original.fap").string(), original_text));
  ThrowIfError(WriteFileAtomic((dir / "stream.fba").string(), stream_bytes));
  ThrowIfError(WriteFileAtomic((dir / "decoded.fap").string(), decoded_text));
  const std::vector<uint8_t> zlib = ValueOrThrow(bench::ZlibCompress9(original_text));

  const TrackError error = CompareTracks(original, decoded.track);
  const RenderQuality quality = RenderSideBySide(original, decoded.track, (dir / "side_by_side.mp4").string());

  const double frames = static_cast<double>(original.frames.size());
  const double bits_per_frame = 8.0 * static_cast<double>(stream.bytes.size()) / frames;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  FapMask used;
  for (const FapFrame& f : original.frames) used |= f.mask;

  std::printf("fba demo: synthesize -> encode -> decode -> render, on built-in data\n\n");
  std::printf("track       the built-in mixed timeline (%s), seed %llu\n", Emotions(timeline).c_str(),
              static_cast<unsigned long long>(kDemoSeed));
  std::printf("            %zu frames at %g fps = %.1f s, %zu active FAPs\n", original.frames.size(), original.fps,
              original.duration(), used.count());
  std::printf("stream      fap_quant %d, intra period %d: %zu bytes\n", kDemoQuant, enc.intra_period,
              stream.bytes.size());
  std::printf("bitrate     %.2f kbit/s, %.1f bits/frame\n", bits_per_frame * original.fps / 1000.0, bits_per_frame);
  const double stream_size = static_cast<double>(stream.bytes.size());
  std::printf("vs text     .fap text %zu bytes (%.1fx smaller), zlib-9 of it %zu bytes (%.2fx smaller)\n",
              original_text.size(), static_cast<double>(original_text.size()) / stream_size, zlib.size(),
              static_cast<double>(zlib.size()) / stream_size);
  std::printf("fap error   max %g, rms %.2f FAP units (quantiser bound %lld)\n", error.max_abs, error.rms,
              static_cast<long long>(bench::QuantiserBound(original, kDemoQuant)));
  std::printf("rendered    PSNR mean %s dB (min %s dB), SSIM mean %.4f (min %.4f); luma, %dx%d\n",
              render::FormatPsnr(quality.mean_psnr).c_str(), render::FormatPsnr(quality.min_psnr).c_str(),
              quality.mean_ssim, quality.min_ssim, kDemoSide, kDemoSide);
  std::printf("\nwrote %s/: original.fap, stream.fba, decoded.fap, side_by_side.mp4 (original | decoded |\n"
              "difference, %dx%d, %s) in %.1f s\n",
              args.output.c_str(), 3 * kDemoSide, kDemoSide, quality.encoder.c_str(), seconds);
  for (const std::string& w : stream.warnings) std::fprintf(stderr, "fba: warning: %s\n", w.c_str());
  for (const std::string& w : decoded.warnings) std::fprintf(stderr, "fba: warning: %s\n", w.c_str());
}

}  // namespace

void AddDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* demo = app.add_subcommand(
      "demo", "Synthesize, encode, decode and render the built-in mixed timeline; print bitrate and quality");
  demo->add_option("-o,--output", args->output, "output folder (default fba-demo)");
  demo->add_flag("--analysis", args->analysis,
                 "the analysis side instead (Figure 1): landmarks -> analyse -> recognise -> send -> encode -> decode "
                 "-> render estimate | sent | difference");
  demo->add_option("--landmarks", args->landmarks,
                   "with --analysis: a landmark CSV (e.g. ../shared/corpus/landmarks/openface/OpenFace_Test.csv); "
                   "default, or when the file is absent: a track the demo synthesises and measures itself");
  demo->callback([args] { RunDemo(*args); });
}

}  // namespace fba::cli
