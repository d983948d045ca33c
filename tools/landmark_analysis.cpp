#include "tools/landmark_analysis.h"

#include <optional>
#include <utility>

#include "tools/profile_limits.h"

namespace fba::cli {

namespace an = fba::analysis;

Result<AnalysedFile> AnalyseLandmarks(const std::string& path, LandmarkAnalysisRequest request) {
  FBA_ASSIGN_OR_RETURN(render::FaceModel model, render::LoadModel(request.model));
  AnalysedFile out{std::move(model), {}, {}};
  an::AnalysisOptions& options = request.options;
  if (request.clamp) options.fap_limits = ProfileFapLimits();
  options.model = &out.model;
  FBA_ASSIGN_OR_RETURN(out.points, an::ReadLandmarkFile(path, request.read));
  std::optional<an::PointTrack> neutral_points;
  if (!request.neutral_file.empty()) {
    FBA_ASSIGN_OR_RETURN(neutral_points, an::ReadLandmarkFile(request.neutral_file, request.read));
    options.neutral_track = &*neutral_points;
  }
  FBA_ASSIGN_OR_RETURN(out.result, an::AnalyzeTrack(out.points, options));
  if (auto warning = LimitWarning(out.points.source, out.result, options.fap_limits))
    out.result.warnings.push_back(std::move(*warning));
  return out;
}

}  // namespace fba::cli
