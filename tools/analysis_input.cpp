#include "tools/analysis_input.h"

#include <algorithm>
#include <cctype>
#include <exception>

#include "tools/commands.h"

namespace fba::cli {
namespace {

namespace an = fba::analysis;

// --neutral: a frame number as the input numbers its frames, or "template".
void ParseNeutral(const std::string& text, an::AnalysisOptions& options) {
  if (text.empty()) return;
  if (text == "template") {
    options.neutral_template = true;
    return;
  }
  size_t used = 0;
  long long number = 0;
  try {
    number = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) throw CliError("--neutral '" + text + "': expected a frame number or 'template'");
  options.neutral_frame = number;
}

}  // namespace

void AddAnalysisOptions(CLI::App* cmd, AnalysisArgs& args, bool with_fps) {
  cmd->add_option("--method", args.method, "fit (default: the face model's rig) or table2 (the seed's 15 features)")
      ->check(CLI::IsMember({"fit", "table2"}));
  cmd->add_option("--format", args.format, "input format: auto (from the header), openface, py-feat, points")
      ->check(CLI::IsMember({"auto", "openface", "py-feat", "points"}));
  cmd->add_flag("--2d", args.two_d, "use the 2-D image landmarks (OpenFace x_i/y_i; points CSV px/py)");
  cmd->add_option("--neutral", args.neutral, "neutral face: a frame number as the input numbers it, or 'template'");
  cmd->add_option("--neutral-file", args.neutral_file, "neutral face from another landmark file (its most neutral frame)");
  if (with_fps)
    cmd->add_option("--fps", args.fps, "output frame rate (default: from the input's timestamps, else 25)")
        ->check(CLI::Range(0.01, 1000.0));
  cmd->add_option("--smooth", args.smooth, "temporal smoothing: Gaussian sigma in seconds (default 0 = off)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--symmetry", args.symmetry,
                  "fit: least scale of the prior on left-right FAP differences, FAP units (default 7.7; 0 = none)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--model", args.model, "face model of the fit: 'default' or a Candide-3 .wfm file");
}

an::LandmarkReadOptions LandmarkOptionsOf(const AnalysisArgs& args) {
  an::LandmarkReadOptions options;
  options.format = *an::LandmarkFormatByName(args.format);
  options.use_2d = args.two_d;
  return options;
}

AnalysedFile AnalyseLandmarkFile(const std::string& path, const AnalysisArgs& args) {
  AnalysedFile out{ValueOrThrow(render::LoadModel(args.model)), {}, {}};
  an::AnalysisOptions options;
  options.method = args.method == "table2" ? an::Method::kTable2 : an::Method::kFit;
  options.fps = args.fps;
  options.smooth_seconds = args.smooth;
  options.symmetry_stddev = args.symmetry;
  options.model = &out.model;
  ParseNeutral(args.neutral, options);
  out.points = ValueOrThrow(an::ReadLandmarkFile(path, LandmarkOptionsOf(args)));
  std::optional<an::PointTrack> neutral_points;
  if (!args.neutral_file.empty()) {
    if (!args.neutral.empty()) throw CliError("give --neutral or --neutral-file, not both");
    neutral_points = ValueOrThrow(an::ReadLandmarkFile(args.neutral_file, LandmarkOptionsOf(args)));
    options.neutral_track = &*neutral_points;
  }
  out.result = ValueOrThrow(an::AnalyzeTrack(out.points, options));
  return out;
}

bool IsLandmarkCsvPath(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".csv";
}

}  // namespace fba::cli
