// The outputs of `fba bench`: the aligned terminal table, the full CSV, the deterministic size
// CSV (committed as tools/data/bench_default.csv and checked by tests/bench), and the SVG
// rate-distortion plot.
#pragma once

#include <string>
#include <vector>

#include "tools/bench_core.h"

namespace fba::bench {

std::string FormatTable(const BenchResult& result, const std::vector<BenchSetting>& settings);

// input,setting,series,quant,intra_period,frames,fps,bits,bytes,bits_per_frame,kbit_s,vs_zlib9,
// fap_max,fap_rms,fap_psnr_db,quant_bound,psnr_db,ssim,encode_fps,decode_fps,note
// Numbers not measured are empty; infinities are "inf"; note holds "n/a: <reason>".
std::string FullCsv(const BenchResult& result, const std::vector<BenchSetting>& settings);

// input,setting,frames,bits,bits_per_frame: only what is the same on every machine and run.
// bits is "n/a" where the setting cannot code the input.
std::string SizesCsv(const BenchResult& result, const std::vector<BenchSetting>& settings);

// Two panels: kbit/s against rendered PSNR and against FAP RMS error; one curve per input for
// each codec series, baselines as markers. Without render metrics, only the FAP panel.
std::string RatePlotSvg(const BenchResult& result, const std::vector<BenchSetting>& settings);

// A CSV field, quoted when it holds a comma, quote or line break.
std::string CsvField(const std::string& s);

}  // namespace fba::bench
