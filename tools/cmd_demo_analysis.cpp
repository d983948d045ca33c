// `fba demo --analysis`: the analysis side of the seed's Figure 1 end to end. Landmarks (a
// tracker's CSV, or a track the demo synthesises and measures itself) are analysed into FAPs,
// recognised, and what Figure 1 sends (the recognised profile where one is recognised, the
// estimate elsewhere) is encoded, decoded and rendered beside the estimate.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/analysis/analyze.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "fba/render/face_model.h"
#include "fba/render/metrics.h"
#include "fba/track_metrics.h"
#include "synthesis/recognize.h"
#include "synthesis/send.h"
#include "synthesis/synthesize.h"
#include "synthesis/timeline.h"
#include "tools/analysis_bench/closed_loop.h"
#include "tools/analysis_input.h"
#include "tools/bench_core.h"
#include "tools/commands.h"
#include "tools/demo.h"
#include "tools/profile_limits.h"
#include "tools/recognition_report.h"

namespace fba::cli {
namespace {

namespace fs = std::filesystem;
namespace syn = fba::synthesis;

constexpr uint64_t kMeasuredSeed = 1;
constexpr double kMeasuredNoisePx = 0.5;  // landmark noise of the self-measured track, px at 512x512

struct Measured {
  std::string description;
  FapTrack estimate;
  std::vector<std::string> warnings;
  syn::FapNoise noise;  // of the estimate (AnalysedTrackNoise)
};

// The built-in mixed timeline, its feature points posed on the default face as `fba render
// --points-out` poses them (every feature point, 3-D model units) with Gaussian landmark noise,
// then analysed by the model fit against the mean of the neutral frames before the first
// keyframe (`fba analyze --neutral 0-N`).
Measured SynthesisedAndMeasured() {
  syn::SynthOptions synth;
  synth.seed = kMeasuredSeed;
  synth.track_name = "fba demo --analysis: mixed timeline";
  const syn::Timeline timeline = syn::DefaultMixedTimeline();
  const FapTrack truth = ValueOrThrow(syn::SynthesizeTimeline(timeline, synth));
  // The frames strictly before the first keyframe's onset are neutral.
  const auto lead_in = static_cast<int64_t>(std::ceil(timeline.keys.front().time * synth.fps - 1e-9));
  const render::FaceModel model = render::DefaultFace();
  bench::LoopCondition condition;
  condition.points = "model";
  condition.dims = 3;
  condition.noise_px = kMeasuredNoisePx;
  const analysis::PointTrack points = bench::PointsOf(truth, model, condition, kMeasuredSeed);
  analysis::AnalysisOptions options;
  options.neutral_frame = 0;
  if (lead_in > 1) options.neutral_last_frame = lead_in - 1;
  options.model = &model;
  options.fap_limits = ProfileFapLimits();  // as fba analyze does by default
  analysis::AnalysisResult result = ValueOrThrow(analysis::AnalyzeTrack(points, options));
  if (auto warning = LimitWarning(points.source, result, options.fap_limits)) result.warnings.push_back(std::move(*warning));
  char line[320];
  std::snprintf(line, sizeof line,
                "the built-in mixed timeline (seed %llu), its feature points posed on the default face with %.1f px "
                "of landmark noise (512x512), fit; neutral %s",
                static_cast<unsigned long long>(kMeasuredSeed), kMeasuredNoisePx, result.neutral.rule.c_str());
  const syn::FapNoise noise = AnalysedTrackNoise(result);
  return {line, std::move(result.track), std::move(result.warnings), noise};
}

Measured FromLandmarks(const std::string& path) {
  AnalysisArgs args;
  AnalysedFile analysed = AnalyseLandmarkFile(path, args);
  const syn::FapNoise noise = AnalysedTrackNoise(analysed.result);
  return {path + " (" + analysed.points.format + "), fit; neutral " + analysed.result.neutral.rule,
          std::move(analysed.result.track), std::move(analysed.result.warnings), noise};
}

std::string Segments(const syn::TrackRecognition& recognition, const syn::Recognizer& recognizer, double fps) {
  std::string out;
  for (const syn::RecognisedSegment& s : recognition.segments) {
    char line[200];
    std::string what(syn::LabelName(s.label));
    if (s.label != syn::kNone && s.word >= 0) {
      char activation[32];
      std::snprintf(activation, sizeof activation, "%.2f", s.activation);
      what += " (" + recognizer.words().all()[static_cast<size_t>(s.word)].word + ", activation " + activation + ")";
    }
    std::snprintf(line, sizeof line, "            %5.2f-%5.2f s  %s\n", static_cast<double>(s.first) / fps,
                  static_cast<double>(s.last + 1) / fps, what.c_str());
    out += line;
  }
  return out;
}

}  // namespace

void RunAnalysisDemo(const std::string& output_dir, const std::string& landmarks) {
  const auto start = std::chrono::steady_clock::now();
  std::error_code exists_error;
  const bool have_file = !landmarks.empty() && fs::is_regular_file(landmarks, exists_error);
  if (!landmarks.empty() && !have_file)
    std::fprintf(stderr, "fba: warning: %s: no such file; the demo synthesises and measures its own track\n",
                 landmarks.c_str());
  const Measured measured = have_file ? FromLandmarks(landmarks) : SynthesisedAndMeasured();
  const FapTrack& estimate = measured.estimate;

  const syn::ProfileSet profiles;
  const syn::WordTable words;
  const syn::Recognizer recognizer = ValueOrThrow(syn::Recognizer::Create(profiles, words, {}));
  const syn::TrackRecognition recognition = syn::RecognizeTrack(estimate, recognizer, &measured.noise);
  const syn::SentTrack sent = ValueOrThrow(syn::ComposeSentTrack(estimate, recognition, recognizer, {}));

  codec::EncoderOptions enc;
  enc.fap_quant = kDemoQuant;
  enc.source_name = "sent track";
  const codec::EncodedStream stream = ValueOrThrow(codec::EncodeTrack(sent.track, enc));
  codec::DecoderOptions dec;
  dec.source_name = "stream.fba";
  const codec::DecodeResult decoded = codec::DecodeStream(stream.bytes, dec);
  ThrowIfError(decoded.error);
  if (decoded.track.frames.size() != sent.track.frames.size())
    throw CliError("demo: the decoder returned " + std::to_string(decoded.track.frames.size()) + " frames of " +
                   std::to_string(sent.track.frames.size()));

  std::error_code ec;
  fs::create_directories(output_dir, ec);
  if (ec || !fs::is_directory(output_dir)) throw CliError(output_dir + ": cannot create the output folder");
  const fs::path dir(output_dir);
  const std::string_view stream_bytes(reinterpret_cast<const char*>(stream.bytes.data()), stream.bytes.size());
  ThrowIfError(WriteFileAtomic((dir / "estimate.fap").string(), WriteFapText(estimate)));
  ThrowIfError(WriteFileAtomic((dir / "sent.fap").string(), WriteFapText(sent.track)));
  ThrowIfError(WriteFileAtomic((dir / "stream.fba").string(), stream_bytes));
  ThrowIfError(WriteFileAtomic((dir / "decoded.fap").string(), WriteFapText(decoded.track)));
  ThrowIfError(WriteFileAtomic((dir / "recognition.csv").string(), RecognitionCsv(estimate, recognition, recognizer)));
  const RenderQuality quality = RenderSideBySide(estimate, decoded.track, (dir / "side_by_side.mp4").string());

  const TrackError sent_error = CompareTracks(estimate, sent.track);
  const TrackError received_error = CompareTracks(estimate, decoded.track);
  const TrackError codec_error = CompareTracks(sent.track, decoded.track);
  const double frames = static_cast<double>(estimate.frames.size());
  const double bits_per_frame = frames > 0 ? 8.0 * static_cast<double>(stream.bytes.size()) / frames : 0;
  size_t driven = 0;
  for (double w : sent.profile_weight) driven += w > 0;
  const syn::LabelCounts counts = syn::CountLabels(estimate, recognition, recognizer);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("fba demo --analysis: analyse -> recognise -> send (Figure 1) -> encode -> decode -> render\n\n");
  std::printf("landmarks   %s\n", measured.description.c_str());
  std::printf("estimate    %zu frames at %g fps, %zu FAPs estimated\n", estimate.frames.size(), estimate.fps,
              estimate.frames.empty() ? size_t{0} : estimate.frames[0].mask.count());
  std::printf("labels      majority %s over %zu expressive frames (threshold %g); segments:\n",
              std::string(syn::LabelName(counts.majority)).c_str(), counts.expressive_frames,
              recognizer.options().threshold);
  std::fputs(Segments(recognition, recognizer, estimate.fps).c_str(), stdout);
  std::printf("sent        auto: %zu recognised segment(s) sent as profiles, %zu of %zu frames driven by them\n",
              sent.timeline.keys.size(), driven, estimate.frames.size());
  std::printf("stream      fap_quant %d: %zu bytes, %.1f bits/frame, %.2f kbit/s\n", kDemoQuant, stream.bytes.size(),
              bits_per_frame, bits_per_frame * estimate.fps / 1000.0);
  std::printf("fap error   sent vs estimate: max %g, rms %.2f FAP units; decoded vs estimate: max %g, rms %.2f; "
              "codec alone: max %g (quantiser bound %lld)\n",
              sent_error.max_abs, sent_error.rms, received_error.max_abs, received_error.rms, codec_error.max_abs,
              static_cast<long long>(bench::QuantiserBound(sent.track, kDemoQuant)));
  std::printf("rendered    estimate vs decoded sent: PSNR mean %s dB (min %s dB), SSIM mean %.4f (min %.4f)\n",
              render::FormatPsnr(quality.mean_psnr).c_str(), render::FormatPsnr(quality.min_psnr).c_str(),
              quality.mean_ssim, quality.min_ssim);
  std::printf("\nwrote %s/: estimate.fap, sent.fap, stream.fba, decoded.fap, recognition.csv, side_by_side.mp4\n"
              "(estimate | sent | difference, %dx%d, %s) in %.1f s\n",
              output_dir.c_str(), 3 * kDemoSide, kDemoSide, quality.encoder.c_str(), seconds);
  std::fflush(stdout);
  for (const std::string& w : measured.warnings) std::fprintf(stderr, "fba: warning: %s\n", w.c_str());
  for (const std::string& w : stream.warnings) std::fprintf(stderr, "fba: warning: %s\n", w.c_str());
  for (const std::string& w : decoded.warnings) std::fprintf(stderr, "fba: warning: %s\n", w.c_str());
}

}  // namespace fba::cli
