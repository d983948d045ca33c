// fba bench: the rate-distortion benchmark (tools/BENCH.md). Thin glue: the measurement is in
// bench_core, the inputs in bench_inputs, the table / CSV / SVG in bench_report.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "fba/file_io.h"
#include "fba/render/renderer.h"
#include "tools/bench_core.h"
#include "tools/bench_inputs.h"
#include "tools/bench_report.h"
#include "tools/body_bench.h"
#include "tools/commands.h"
#include "tools/recognition_bench.h"
#include "tools/render_common.h"

namespace fba::cli {
namespace {

struct BenchArgs {
  std::vector<std::string> inputs;
  std::vector<int> quants = bench::kDefaultQuants;
  std::vector<int> intra_periods = bench::kDefaultIntraPeriods;
  std::string size = "256x256";
  bool no_render = false, no_timing = false;
  std::string csv, sizes_csv, plot;
  bool recognition = false;
  int neutral_frames = bench::kLeadInFrames;
  std::string corpus, lower_lip = "printed";
  bool no_wheel_blends = false;
  std::vector<std::string> body_inputs;
  bool no_body = false, body_only = false;
  std::string body_csv;
  std::string loop = "all";
  bool check = false;
};

void CheckSweep(const BenchArgs& args) {
  for (int q : args.quants)
    if (q < 0 || q > 31) throw CliError("--quant " + std::to_string(q) + ": expected 0..31");
  for (int p : args.intra_periods)
    if (p < 1) throw CliError("--intra " + std::to_string(p) + ": expected a period of at least 1 frame");
}

void Write(const std::string& path, const std::string& text, const char* what) {
  ThrowIfError(WriteFileAtomic(path, text));
  if (path != "-") std::fprintf(stderr, "fba bench: wrote %s %s\n", what, path.c_str());
}

// `fba bench --recognition`: the recognition benchmark (tools/recognition_bench.h).
void RunRecognitionBench(const BenchArgs& args) {
  bench::RecognitionBenchOptions options = args.check ? bench::CheckOptions() : bench::RecognitionBenchOptions{};
  options.corpus_dir = args.corpus;
  options.timing = options.timing && !args.no_timing;
  options.wheel_blends = !args.no_wheel_blends;
  options.neutral_frames = args.neutral_frames;
  if (args.check && args.loop != "all") throw CliError("bench: --check runs the points loop's check set; leave out --loop");
  if (args.loop == "fap-units") options.paths = {bench::LoopPath::kFapUnits};
  if (args.loop == "points") options.paths = {bench::LoopPath::kPoints};
  options.lower_lip =
      args.lower_lip == "physical" ? synthesis::LowerLipReading::kPhysical : synthesis::LowerLipReading::kAsPrinted;
  const bench::RecognitionBenchResult result = ValueOrThrow(bench::RunRecognitionBench(options));
  if (args.csv != "-" && args.plot != "-") {
    std::fputs(result.report.c_str(), stdout);
    if (result.points_chosen_threshold >= 0)
      std::printf("the threshold rule on the points loop's calibration picks %.3f\n", result.points_chosen_threshold);
    if (options.timing) std::printf("speed: %.0f frames/s (Recognizer::Recognize, one thread, CPU time)\n", result.frames_per_second);
    if (options.timing && result.analysis_frames_per_second > 0)
      std::printf("speed: %.0f frames/s of the points loop (posing the points and the analysis's fit, one thread, CPU time)\n",
                  result.analysis_frames_per_second);
  }
  if (!args.csv.empty()) Write(args.csv, result.csv, "CSV");
  if (!args.plot.empty()) Write(args.plot, result.svg, "plot");
}

// The body rows (tools/body_bench.h): after the face table, or alone with --body-only.
void RunBodyBench(const BenchArgs& args, bool table) {
  std::vector<std::string> warnings;
  std::vector<bench::BodyBenchInput> inputs;
  if (args.body_inputs.empty()) inputs.push_back(bench::FullBodyInput());
  else inputs = ValueOrThrow(bench::LoadBodyInputs(args.body_inputs, warnings));
  for (const std::string& w : warnings) std::fprintf(stderr, "fba: warning: %s\n", w.c_str());
  if (inputs.empty()) throw CliError("--body-input: no .bap files");
  bench::BodyBenchOptions options;
  options.timing = !args.no_timing;
  const std::vector<bench::BodyBenchRow> rows = ValueOrThrow(bench::RunBodyBench(inputs, options));
  if (table && args.body_csv != "-") {
    std::printf("\n%s", bench::FormatBodyTable(rows).c_str());
    std::printf(
        "\nbody: body-only streams (object mask 2), reference step table; bq: bap_quant; x zlib9: zlib-9 bytes of the "
        ".bap text / these bytes;\nerr: BAP units over every coded value; deg: the rotations' error in degrees (by the track's angle unit); bound: "
        "max floor(step / 2); f/s: frames per CPU-second,\none thread, whole-track encode / streaming decode.\n");
  }
  if (!args.body_csv.empty()) Write(args.body_csv, bench::BodyCsv(rows), "body CSV");
}

void RunBench(const BenchArgs& args) {
  if (args.recognition) return RunRecognitionBench(args);
  if (args.body_only) return RunBodyBench(args, true);
  CheckSweep(args);
  bench::BenchOptions options;
  options.render = !args.no_render;
  options.timing = !args.no_timing;
  const Size size = ParseSize(args.size);
  options.width = size.width;
  options.height = size.height;
  const bool tty = isatty(2);
  if (tty)
    options.progress = [](size_t done, size_t total) {
      std::fprintf(stderr, "\rfba bench: %zu/%zu inputs", done, total);
      if (done == total) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    };

  const bench::LoadedInputs loaded =
      ValueOrThrow(args.inputs.empty() ? bench::DefaultInputs() : bench::LoadInputs(args.inputs));
  for (const std::string& w : loaded.warnings) std::fprintf(stderr, "fba: warning: %s\n", w.c_str());
  const std::vector<bench::BenchSetting> settings = bench::DefaultSettings(args.quants, args.intra_periods);

  const auto start = std::chrono::steady_clock::now();
  const bench::BenchResult result = ValueOrThrow(bench::RunBench(loaded.inputs, settings, options));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Standard output carries the table unless a file is written there.
  const bool table = args.csv != "-" && args.sizes_csv != "-" && args.plot != "-";
  if (table) {
    std::fputs(bench::FormatTable(result, settings).c_str(), stdout);
    std::printf(
        "\nbits/fr: bits per frame; x zlib9: zlib-9 .fap text bytes / these bytes; fap max/rms: FAP units;\n"
        "fap dB: 20 log10(%g / rms); psnr/ssim: luma of %dx%d renders against the render of the input%s;\n"
        "f/s: frames per CPU-second, one thread, whole-track encode / decode. raw16: 68 mask bits + 16 bits\n"
        "per masked FAP per frame (32 for FAP 2); naive: range code 31 everywhere, intra every %d frames;\n"
        "eb: error-bounded mode (--max-error) at the plain quantiser's maximum error on that input.\n",
        bench::kFapPsnrPeak, options.width, options.height, options.render ? "" : " (not rendered: --no-render)",
        bench::kNaiveIntraPeriod);
    std::printf("%zu inputs x %zu settings in %.1f s\n", loaded.inputs.size(), settings.size(), seconds);
  }
  if (!args.csv.empty()) Write(args.csv, bench::FullCsv(result, settings), "CSV");
  if (!args.sizes_csv.empty()) Write(args.sizes_csv, bench::SizesCsv(result, settings), "size CSV");
  if (!args.plot.empty()) Write(args.plot, bench::RatePlotSvg(result, settings), "plot");
  // Body rows with the default inputs, or for --body-input; not for face files alone.
  if (!args.no_body && (args.inputs.empty() || !args.body_inputs.empty())) RunBodyBench(args, table);
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Rate-distortion benchmark: size, FAP error, rendered PSNR/SSIM and speed over quantisers");
  cmd->add_option("-i,--input", args->inputs,
                  ".fap files or folders of them (default: the embedded demo and a synthesized set)");
  cmd->add_option("-q,--quant", args->quants, "fap_quant values, comma separated (default 0,1,2,4,8,16,31)")
      ->delimiter(',');
  cmd->add_option("--intra", args->intra_periods, "intra periods in frames, comma separated (default 25,1000)")
      ->delimiter(',');
  cmd->add_option("--size", args->size, "render size WxH (default 256x256)");
  cmd->add_flag("--no-render", args->no_render, "skip the rendered PSNR/SSIM");
  cmd->add_flag("--no-timing", args->no_timing, "skip the encode/decode speed measurements");
  cmd->add_option("--csv", args->csv, "write every column as CSV (- for standard output)");
  cmd->add_option("--sizes-csv", args->sizes_csv,
                  "write only the deterministic size columns (the committed tools/data/bench_default.csv)");
  cmd->add_option("--plot", args->plot, "write the rate-distortion curves as SVG");
  cmd->add_flag("--recognition", args->recognition,
                "the recognition benchmark instead (closed loop, threshold table, --corpus real tracks)");
  cmd->add_option("--corpus", args->corpus, "with --recognition: folder holding xface/ and catalan/ .fap files");
  cmd->add_option("--lower-lip", args->lower_lip, "with --recognition: printed (default) or physical F5 reading")
      ->check(CLI::IsMember({"printed", "physical"}));
  cmd->add_flag("--no-wheel-blends", args->no_wheel_blends, "with --recognition: match the profiles only");
  cmd->add_option("--body-input", args->body_inputs,
                  ".bap files or folders of them for the body rows (default: a synthesized full body, 186 BAPs)");
  cmd->add_flag("--no-body", args->no_body, "skip the body rows (given -i alone, there are none)");
  cmd->add_flag("--body-only", args->body_only, "only the body rows");
  cmd->add_option("--body-csv", args->body_csv, "write the body rows as CSV (- for standard output)");
  cmd->add_option("--loop", args->loop,
                  "with --recognition: the closed loop's path: all (default), fap-units (noise in FAP units), points "
                  "(through feature points and the analysis)")
      ->check(CLI::IsMember({"all", "fap-units", "points"}));
  cmd->add_option("--neutral-frames", args->neutral_frames,
                  "with --recognition: the points loop's neutral reference, the mean of the first N frames (1.." +
                      std::to_string(bench::kLeadInFrames) + ", default " + std::to_string(bench::kLeadInFrames) +
                      ": the neutral lead-in; 1: one noisy frame)");
  cmd->add_flag("--check", args->check,
                "with --recognition: only the check set (the points loop on a subset, seed 1, 0 and 1 px, the "
                "default threshold) that tests recompute");
  cmd->callback([args] { RunBench(*args); });
}

}  // namespace fba::cli
