// The rate-distortion benchmark behind `fba bench`: a list of inputs, a list of coding settings
// (codec variants and baselines), and for each pair the size, the FAP-domain error, the error of
// the rendered face and the coding speed. A new encoder variant is one more BenchSetting in the
// list (see CodecSetting); nothing else needs to know about it.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "codec/encoder.h"
#include "fba/fap_track.h"
#include "fba/status.h"

namespace fba::bench {

struct BenchInput {
  std::string name;  // row label: file name, "demo.fap (embedded)", "synth:joy", ...
  FapTrack track;
};

// What a setting turned a track into. `bits` is the exact size (a baseline defined in bits,
// like raw16, need not be a whole number of bytes); `bytes` the payload a decoder reads.
struct Coded {
  uint64_t bits = 0;
  std::vector<uint8_t> bytes;
};

struct BenchSetting {
  std::string name;    // unique, e.g. "q4 i25"; the key of the committed size CSV
  std::string series;  // the curve it belongs to, e.g. "codec i25", "naive i25", "zlib9 text"
  bool baseline = false;
  bool error_bounded = false;  // the encoder's --max-error mode (drawn dotted beside its plain series)
  int quant = -1;         // -1: not a quantiser setting
  int intra_period = 0;   // 0: not applicable
  bool timed = true;      // measure encode/decode speed (false for size-only definitions)
  // `name` (the input's) prefixes error messages.
  std::function<Result<Coded>(const FapTrack& track, const std::string& name)> encode;
  // Null: lossless by construction (the decoded track is the input). Otherwise returns the
  // decoded track, which the bench compares with the input.
  std::function<Result<FapTrack>(const Coded&)> decode;
};

// Quantiser bound of the FAP error a setting may cause: max over the FAPs a track uses of
// floor(QP_i * fap_quant / 2) (fba-bitstream.md §5.1: the quantiser rounds to the nearest level).
int64_t QuantiserBound(const FapTrack& track, int fap_quant);

// The predictive codec with these options (intra every options.intra_period frames), decoded
// without D's left/right mirroring so only the coding error is measured.
BenchSetting CodecSetting(std::string name, std::string series, const codec::EncoderOptions& options,
                          bool baseline = false);

// The codec in error-bounded mode (EncoderOptions::max_error) at the plain quantiser's own
// bound on each input, max_error = QuantiserBound(track, options.fap_quant): its rows promise
// the same maximum error as CodecSetting with the same options, and spend that freedom on bits.
BenchSetting ErrorBoundedSetting(std::string name, std::string series, const codec::EncoderOptions& options);

// Baselines (definitions in tools/BENCH.md):
//   raw16      - 68 mask bits per frame + 16 bits per masked low-level FAP, 16 per masked
//                viseme (FAP 1) and 32 per masked expression (FAP 2); n/a for values beyond int16.
//   fap text   - WriteFapText (canonical 2.1).
//   zlib9 text - the same text through zlib compress2 at level 9.
// zlib compress2 at level 9: the "zlib9 text" baseline's compressor.
Result<std::vector<uint8_t>> ZlibCompress9(std::string_view bytes);

inline constexpr std::string_view kZlibTextSettingName = "zlib9 text";
BenchSetting Raw16Setting();
BenchSetting FapTextSetting();
BenchSetting ZlibTextSetting();

// The default sweep: the codec at every quant x intra period (RangeChoice::kTight), the
// error-bounded codec at every quant > 0 and the first intra period, the codec without
// skip_static at every quant and the last intra period ("noskip qQ iP"), the naive stream
// (RangeChoice::kFull, intra 25, no skips: E never sends them) at every quant, then the three
// baselines.
std::vector<BenchSetting> DefaultSettings(const std::vector<int>& quants, const std::vector<int>& intra_periods);

inline const std::vector<int> kDefaultQuants = {0, 1, 2, 4, 8, 16, 31};
inline const std::vector<int> kDefaultIntraPeriods = {25, 1000};
inline constexpr int kNaiveIntraPeriod = 25;

// FAP-PSNR peak: 1024 FAP units, one whole FAPU-defining distance (a FAPU is 1/1024 of ES, MNS,
// ...; for angles 1024 AU = 0.01 rad). FAP-PSNR = 20 log10(1024 / RMS), +inf when RMS = 0.
inline constexpr double kFapPsnrPeak = 1024;

// CPU time of the calling thread, in seconds (the machine is shared: wall time would count
// other jobs).
double ThreadSeconds();

// Frames per CPU-second of `fn` coding a whole track of `frames` frames, repeated until both
// `min_seconds` and `min_runs` are reached.
template <class F>
double FramesPerSecond(size_t frames, double min_seconds, int min_runs, F&& fn) {
  const double start = ThreadSeconds();
  int runs = 0;
  double elapsed = 0;
  do {
    fn();
    ++runs;
    elapsed = ThreadSeconds() - start;
  } while (elapsed < min_seconds || runs < min_runs);
  return elapsed > 0 ? static_cast<double>(frames) * runs / elapsed : std::numeric_limits<double>::infinity();
}

struct BenchOptions {
  bool render = true;
  int width = 256, height = 256;
  bool timing = true;
  double min_timing_seconds = 0.03;  // per measurement; short tracks are repeated until then
  int min_timing_runs = 3;
  // Called after each input with its index; for progress output.
  std::function<void(size_t done, size_t total)> progress;
};

struct BenchRow {
  std::string input;
  size_t setting = 0;  // index into the settings list
  size_t frames = 0;
  double fps = 0;
  std::optional<std::string> not_available;  // "n/a: <reason>" when the setting cannot code the input
  uint64_t bits = 0, bytes = 0;
  double bits_per_frame = 0, kbit_per_s = 0;
  double vs_zlib9 = 0;  // zlib9-text bytes / these bytes (0 when unknown)
  double fap_max = 0, fap_rms = 0, fap_psnr = 0;
  int64_t quantiser_bound = 0;  // QuantiserBound for codec settings, 0 otherwise
  std::optional<double> psnr, ssim;  // rendered, against the render of the input
  std::optional<double> encode_fps, decode_fps;
};

struct BenchResult {
  std::vector<BenchRow> rows;  // input-major, settings in list order
};

// Runs every setting on every input. Fails only on a broken setting (a stream the decoder
// rejects); a setting that cannot code an input gives an n/a row.
Result<BenchResult> RunBench(const std::vector<BenchInput>& inputs, const std::vector<BenchSetting>& settings,
                             const BenchOptions& options);

}  // namespace fba::bench
