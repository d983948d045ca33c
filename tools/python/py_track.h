// fba.Track: a FAP track as numpy arrays, and its conversion to and from fba::FapTrack. This
// is the Python boundary of the libraries: their Status errors become ValueError / OSError
// here, and their warnings Python warnings (category fba.FbaWarning).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "fba/fap_track.h"
#include "fba/status.h"

namespace fba::python {

namespace py = pybind11;

inline constexpr int kVisemeColumns = 4;      // select1, select2, blend, def
inline constexpr int kExpressionColumns = 6;  // select1, intensity1, select2, intensity2, init_face, def

struct PyTrack {
  py::array_t<int32_t> values;         // frames x 68; column n-1 is FAP n (columns 0, 1 unused)
  py::array_t<bool> mask;              // frames x 68; which FAPs each frame carries
  py::array_t<int32_t> viseme;         // frames x 4, valid where mask[:, 0]
  py::array_t<int32_t> expression;     // frames x 6, valid where mask[:, 1]
  py::array_t<int64_t> frame_numbers;  // frames, as the source numbered them
  double fps = 25.0;
  std::string name = "fba";

  size_t frames() const { return static_cast<size_t>(values.shape(0)); }
};

// A track of `frames` frames: zero values, every low-level FAP (3..68) in the mask, FAP 1/2 out,
// frame numbers 0, 1, 2, ...
PyTrack EmptyTrack(size_t frames);

// `data` as an array of shape (frames, columns), or (frames,) for columns 0; ValueError otherwise.
py::array AsArray(const py::handle& data, int columns, const char* what);
inline size_t Rows(const py::array& a) { return static_cast<size_t>(a.shape(0)); }
// ValueError unless 0 < fps <= 1000.
void CheckFps(double fps);

// Setters' conversion: any array-like of the given width (or 1-D of `frames`, for width 0) to
// the stored dtype; floats are rounded to the nearest integer, values beyond int32 refused.
py::array_t<int32_t> Int32Columns(const py::handle& data, int columns, const char* what);
py::array_t<bool> BoolColumns(const py::handle& data, int columns, const char* what);
py::array_t<int64_t> Int64Vector(const py::handle& data, const char* what);

PyTrack FromFapTrack(const FapTrack& track);
// Checks that every array has the same number of frames; raises ValueError otherwise.
FapTrack ToFapTrack(const PyTrack& track);

// Raises the Python exception for a library error: OSError for I/O, ValueError otherwise.
[[noreturn]] void Raise(const Status& status);
inline void ThrowIfError(const Status& status) {
  if (!status.ok()) Raise(status);
}
template <typename T>
T ValueOrRaise(Result<T> result) {
  if (!result.ok()) Raise(result.status());
  return std::move(result).value();
}

// Each message as a Python warning of category fba.FbaWarning (set up by the module).
void Warn(const std::vector<std::string>& messages);
void SetWarningCategory(PyObject* category);

void BindTrack(py::module_& m);
void BindRecognize(py::module_& m);  // fba.recognize (py_recognize.cpp)
void BindAnalyze(py::module_& m);    // fba.analyze (py_analyze.cpp)

}  // namespace fba::python
