// The body rows of `fba bench` (tools/BENCH.md, "Body streams"): body-only streams of .bap
// tracks at several bap_quant values and intra periods, against the .bap text and zlib -9 of
// it: size, joint error in BAP units and in degrees, and encode / decode speed (one thread, CPU
// time). By default a synthesized full body (all 186 standard BAPs), or the .bap files given.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fba/bap_track.h"
#include "fba/status.h"

namespace fba::bench {

struct BodyBenchInput {
  std::string name;
  BapTrack track;
  std::string text;  // the .bap text the baselines compress: the file's own, or the canonical writing
};

// 250 frames at 25 fps of every one of the 186 standard BAPs moving (rotations within +-60
// degrees in 1e-5 rad, the root's translations within its reference-table limit), fixed.
BodyBenchInput FullBodyInput();

// .bap files, or folders of them (every .bap below, sorted, named relative to the folder).
Result<std::vector<BodyBenchInput>> LoadBodyInputs(const std::vector<std::string>& paths,
                                                   std::vector<std::string>& warnings);

struct BodyBenchRow {
  std::string input, setting;  // setting: "bq4 i25", "bap text", "zlib9 text"
  int bap_quant = -1, intra_period = 0;
  size_t frames = 0;
  double fps = 0;
  std::optional<std::string> not_available;
  uint64_t bits = 0;
  double bits_per_frame = 0, kbit_per_s = 0, vs_zlib9 = 0;
  double max_error = 0, rms_error = 0;          // BAP units, every coded value
  double max_degrees = 0, rms_degrees = 0;      // rotations only, in the track's angle unit
  int64_t bound = 0;                            // max floor(step / 2) over the BAPs used
  std::optional<double> encode_fps, decode_fps;
};

struct BodyBenchOptions {
  std::vector<int> bap_quants = {1, 2, 4, 8, 16, 31};
  std::vector<int> intra_periods = {25, 1000};
  bool timing = true;
  double min_timing_seconds = 0.05;  // per measurement (and at least 3 runs)
};

Result<std::vector<BodyBenchRow>> RunBodyBench(const std::vector<BodyBenchInput>& inputs,
                                               const BodyBenchOptions& options);

std::string FormatBodyTable(const std::vector<BodyBenchRow>& rows);
// input,setting,bap_quant,intra_period,frames,fps,bits,bits_per_frame,kbit_s,vs_zlib9,max_error,
// rms_error,max_degrees,rms_degrees,quant_bound,encode_fps,decode_fps,note
std::string BodyCsv(const std::vector<BodyBenchRow>& rows);

}  // namespace fba::bench
