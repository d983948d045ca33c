#include "tools/analysis_input.h"

#include <algorithm>
#include <cctype>
#include <exception>

#include "fba/fap_table.h"
#include "tools/commands.h"

namespace fba::cli {
namespace {

namespace an = fba::analysis;

// --neutral: a frame number as the input numbers its frames, FIRST-LAST (the mean of those
// frames), or "template".
void ParseNeutral(const std::string& text, an::AnalysisOptions& options) {
  if (text.empty()) return;
  if (text == "template") {
    options.neutral_template = true;
    return;
  }
  const std::string expected = "--neutral '" + text + "': expected a frame number, FIRST-LAST or 'template'";
  auto number_of = [&](const std::string& part) {
    size_t used = 0;
    long long number = 0;
    try {
      number = std::stoll(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size()) throw CliError(expected);
    return static_cast<int64_t>(number);
  };
  const size_t dash = text.find('-', 1);  // a leading '-' is a sign
  if (dash == std::string::npos) {
    options.neutral_frame = number_of(text);
    return;
  }
  options.neutral_frame = number_of(text.substr(0, dash));
  options.neutral_last_frame = number_of(text.substr(dash + 1));
  if (*options.neutral_last_frame < *options.neutral_frame)
    throw CliError("--neutral '" + text + "': the last frame is before the first");
}

}  // namespace

void AddAnalysisOptions(CLI::App* cmd, AnalysisArgs& args, bool with_fps) {
  cmd->add_option("--method", args.method, "fit (default: the face model's rig) or table2 (the seed's 15 features)")
      ->check(CLI::IsMember({"fit", "table2"}));
  cmd->add_option("--format", args.format, "input format: auto (from the header), openface, py-feat, points")
      ->check(CLI::IsMember({"auto", "openface", "py-feat", "points"}));
  cmd->add_flag("--2d", args.two_d, "use the 2-D image landmarks (OpenFace x_i/y_i; points CSV px/py)");
  cmd->add_option("--neutral", args.neutral, "neutral face: a frame number as the input numbers it, FIRST-LAST (the mean of those frames, each aligned to "
                  "the first), or 'template'");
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
  cmd->add_flag("--no-clamp", args.no_clamp,
                "keep estimates beyond the ranges the synthesis profiles allow (default: limit them, with a warning)");
}

an::LandmarkReadOptions LandmarkOptionsOf(const AnalysisArgs& args) {
  an::LandmarkReadOptions options;
  options.format = *an::LandmarkFormatByName(args.format);
  options.use_2d = args.two_d;
  return options;
}

AnalysedFile AnalyseLandmarkFile(const std::string& path, const AnalysisArgs& args) {
  if (!args.neutral_file.empty() && !args.neutral.empty()) throw CliError("give --neutral or --neutral-file, not both");
  LandmarkAnalysisRequest request;
  request.options.method = args.method == "table2" ? an::Method::kTable2 : an::Method::kFit;
  request.options.fps = args.fps;
  request.options.smooth_seconds = args.smooth;
  request.options.symmetry_stddev = args.symmetry;
  ParseNeutral(args.neutral, request.options);
  request.read = LandmarkOptionsOf(args);
  request.model = args.model;
  request.neutral_file = args.neutral_file;
  request.clamp = !args.no_clamp;
  return ValueOrThrow(AnalyseLandmarks(path, std::move(request)));
}

bool IsLandmarkCsvPath(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".csv";
}

synthesis::FapNoise AnalysedTrackNoise(const analysis::AnalysisResult& result) {
  return synthesis::EstimateFapNoise(result.track, result.neutral.measured_frames);
}

}  // namespace fba::cli
