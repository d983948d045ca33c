// A landmark CSV to its estimated FAP track, as `fba analyze`, `fba recognize IN.csv`, `fba demo
// --analysis` and the Python module's fba.analyze all do it: read the points (and a separate
// neutral recording), analyse them (fba/analysis/analyze.h), limit the output to the ranges the
// synthesis profiles allow unless asked not to, and add the one-line limit warning. No CLI11:
// tools/analysis_input.h turns flags into the request, the Python module keyword arguments.
#pragma once

#include <string>

#include "fba/analysis/analyze.h"
#include "fba/analysis/landmark_csv.h"
#include "fba/analysis/point_track.h"
#include "fba/render/face_model.h"
#include "fba/status.h"

namespace fba::cli {

struct LandmarkAnalysisRequest {
  analysis::AnalysisOptions options;  // the method's choices; model, neutral_track and fap_limits are set here
  analysis::LandmarkReadOptions read;  // of the input and of neutral_file
  std::string model = "default";       // 'default' or a Candide-3 .wfm file
  std::string neutral_file;            // a separate neutral recording; empty: none
  bool clamp = true;                   // limit to the profiles' ranges (tools/profile_limits.h)
};

struct AnalysedFile {
  render::FaceModel model;
  analysis::PointTrack points;
  analysis::AnalysisResult result;
};

// Errors: the model's, the readers' or the analysis' one-line message.
Result<AnalysedFile> AnalyseLandmarks(const std::string& path, LandmarkAnalysisRequest request);

}  // namespace fba::cli
