// fba.analyze: a face tracker's landmark CSV to a FAP track (fba/analysis), with the options of
// `fba analyze IN.csv -o OUT.fap` and the same track: the output limited to the ranges the
// synthesis profiles allow unless clamp=False, warnings as fba.FbaWarning.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "fba/analysis/analyze.h"
#include "fba/analysis/landmark_csv.h"
#include "tools/landmark_analysis.h"
#include "tools/python/py_track.h"

namespace fba::python {
namespace {

namespace an = fba::analysis;

// neutral=: None (the automatic rule), a frame number, (first, last) for the mean of those
// frames, or "template".
using NeutralChoice = std::optional<std::variant<int64_t, std::pair<int64_t, int64_t>, std::string>>;

void SetNeutral(const NeutralChoice& neutral, an::AnalysisOptions& options) {
  if (!neutral) return;
  if (const auto* frame = std::get_if<int64_t>(&*neutral)) {
    options.neutral_frame = *frame;
  } else if (const auto* range = std::get_if<std::pair<int64_t, int64_t>>(&*neutral)) {
    if (range->second < range->first) throw py::value_error("neutral: the last frame is before the first");
    options.neutral_frame = range->first;
    options.neutral_last_frame = range->second;
  } else if (std::get<std::string>(*neutral) == "template") {
    options.neutral_template = true;
  } else {
    throw py::value_error("neutral: expected a frame number, (first, last) or 'template', got '" +
                          std::get<std::string>(*neutral) + "'");
  }
}

PyTrack Analyze(const std::filesystem::path& path, const std::string& method, const std::string& format, bool two_d,
                const NeutralChoice& neutral, std::optional<std::filesystem::path> neutral_file, double fps,
                double smooth, double symmetry, const std::string& model, bool clamp) {
  if (method != "fit" && method != "table2")
    throw py::value_error("method: expected 'fit' or 'table2', got '" + method + "'");
  const auto landmark_format = an::LandmarkFormatByName(format);
  if (!landmark_format) throw py::value_error("format: expected 'auto', 'openface', 'py-feat' or 'points', got '" + format + "'");
  if (!(fps == 0 || (fps >= 0.01 && fps <= 1000))) throw py::value_error("fps: expected 0 (from the input) or 0.01..1000");
  if (!(smooth >= 0 && smooth <= 60)) throw py::value_error("smooth: expected 0..60 seconds");
  if (!(symmetry >= 0 && symmetry <= 1e6)) throw py::value_error("symmetry: expected 0..1e6 FAP units");
  if (neutral && neutral_file) throw py::value_error("give neutral= or neutral_file=, not both");
  cli::LandmarkAnalysisRequest request;
  request.options.method = method == "table2" ? an::Method::kTable2 : an::Method::kFit;
  request.options.fps = fps;
  request.options.smooth_seconds = smooth;
  request.options.symmetry_stddev = symmetry;
  SetNeutral(neutral, request.options);
  request.read.format = *landmark_format;
  request.read.use_2d = two_d;
  request.model = model;
  if (neutral_file) request.neutral_file = neutral_file->string();
  request.clamp = clamp;
  const an::AnalysisResult result = ValueOrRaise(cli::AnalyseLandmarks(path.string(), std::move(request))).result;
  Warn(result.warnings);
  return FromFapTrack(result.track);
}

}  // namespace

void BindAnalyze(py::module_& m) {
  m.def("analyze", &Analyze, py::arg("path"), py::kw_only(), py::arg("method") = "fit", py::arg("format") = "auto",
        py::arg("two_d") = false, py::arg("neutral") = py::none(), py::arg("neutral_file") = py::none(),
        py::arg("fps") = 0.0, py::arg("smooth") = 0.0, py::arg("symmetry") = an::kDefaultSymmetryStddev,
        py::arg("model") = "default", py::arg("clamp") = true, R"doc(
Estimates the FAPs of a landmark CSV (OpenFace 2.x, py-feat, or the points CSV of
`fba render --points-out`): the track `fba analyze IN.csv -o OUT.fap` writes for the same options
(fba/analysis/README.md). neutral: None (the automatic rule, with a warning when the input shows
no neutral face), a frame number as the input numbers it, (first, last) for the mean of those
frames, or 'template'; neutral_file: the most neutral frame of another recording. method 'fit'
or 'table2'; two_d uses the image landmarks; clamp=False keeps estimates beyond the ranges the
synthesis profiles allow (by default limited, with a warning). Warnings are fba.FbaWarning; a
file that cannot be read raises OSError, a malformed one or a bad option ValueError.
)doc");
}

}  // namespace fba::python
