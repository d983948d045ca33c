// fba.BodyTrack: a BAP track as numpy arrays, the body counterpart of fba.Track (py_track.h),
// and the .bap files and body streams on it (py_body.cpp).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "fba/bap_track.h"

namespace fba::python {

namespace py = pybind11;

struct PyBodyTrack {
  py::array_t<int32_t> values;         // frames x 296; column n-1 is BAP n
  py::array_t<bool> mask;              // frames x 296; which BAPs each frame carries
  py::array_t<int64_t> frame_numbers;  // frames, as the source numbered them
  double fps = 25.0;
  std::string name = "fba";
  BapAngleUnit angle_unit = BapAngleUnit::kRadian1e5;

  size_t frames() const { return static_cast<size_t>(values.shape(0)); }
};

PyBodyTrack FromBapTrack(const BapTrack& track);
// Checks that every array has the same number of frames (ValueError otherwise); values outside
// a frame's mask are dropped (a BapFrame holds 0 there).
BapTrack ToBapTrack(const PyBodyTrack& track);

void BindBody(py::module_& m);  // fba.BodyTrack, read_bap, write_bap, encode_body, decode_body

}  // namespace fba::python
