// The landmark-analysis options that `fba analyze`, `fba recognize IN.csv` and `fba demo
// --analysis` share, and the one function that turns a landmark CSV into the estimated FAP track
// with them (fba/analysis/analyze.h does the work).
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "fba/analysis/analyze.h"
#include "fba/analysis/landmark_csv.h"
#include "fba/analysis/point_track.h"
#include "fba/render/face_model.h"
#include "synthesis/recognize.h"
#include "tools/landmark_analysis.h"

namespace fba::cli {

struct AnalysisArgs {
  std::string method = "fit", format = "auto", neutral, neutral_file, model = "default";
  bool two_d = false;
  double fps = 0, smooth = 0;  // fps: the output's frame rate, 0 = from the input
  double symmetry = analysis::kDefaultSymmetryStddev;  // fit: least scale of the paired-FAP prior
  bool no_clamp = false;  // keep estimates beyond the ranges the synthesis profiles allow
};

// --method, --format, --2d, --neutral, --neutral-file, --smooth, --symmetry, --model, --no-clamp (and --fps when asked:
// `fba recognize` keeps --fps for a headerless .fap).
void AddAnalysisOptions(CLI::App* cmd, AnalysisArgs& args, bool with_fps);

analysis::LandmarkReadOptions LandmarkOptionsOf(const AnalysisArgs& args);

// The noise of an analysed track's values, for the recognizer's neutral hypothesis: estimated
// from the track, plus its neutral reference's (synthesis::EstimateFapNoise).
synthesis::FapNoise AnalysedTrackNoise(const analysis::AnalysisResult& result);

// Reads the landmark file and estimates its FAP track (AnalyseLandmarks, tools/landmark_analysis.h);
// throws CliError with the reader's or the analysis' one-line message. Unless args.no_clamp, the estimates are limited to the ranges the
// synthesis profiles allow (tools/profile_limits.h), with LimitWarning's line among the warnings.
AnalysedFile AnalyseLandmarkFile(const std::string& path, const AnalysisArgs& args);

// True when a path names a landmark CSV (by its extension .csv, any case): the inputs `fba
// recognize` hands to the analysis first.
bool IsLandmarkCsvPath(const std::string& path);

}  // namespace fba::cli
