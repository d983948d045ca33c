// fba.BodyTrack and the body functions of the module: .bap files in every dialect the library
// reads and writes, body-only streams. Thin glue over fba/bap_file.h and the codec, with the
// options `fba encode IN.bap` / `fba decode --bap-out` set for the same flags.
#include "tools/python/py_body.h"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdio>
#include <filesystem>
#include <optional>

#include "fba/bap_file.h"
#include "fba/file_io.h"
#include "tools/python/py_codec.h"
#include "tools/python/py_track.h"

namespace fba::python {
namespace {

PyBodyTrack EmptyBodyTrack(size_t frames) {
  const auto n = static_cast<py::ssize_t>(frames);
  PyBodyTrack t;
  t.values = py::array_t<int32_t>({n, py::ssize_t{kNumBaps}});
  t.mask = py::array_t<bool>({n, py::ssize_t{kNumBaps}});
  t.frame_numbers = py::array_t<int64_t>(n);
  std::fill_n(t.values.mutable_data(), t.values.size(), 0);
  bool* mask = t.mask.mutable_data();
  int64_t* numbers = t.frame_numbers.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    numbers[i] = i;
    for (int bap = 1; bap <= kNumBaps; ++bap) mask[i * kNumBaps + bap - 1] = bap <= kNumStandardBaps;
  }
  return t;
}

BapAngleUnit AngleUnitArgument(const std::string& name) {
  const auto unit = BapAngleUnitByName(name);
  if (!unit) throw py::value_error("angle_unit: expected 'rad1e5' (1e-5 rad) or 'halfturn' (100000 = 180 deg), got '" + name + "'");
  return *unit;
}

PyBodyTrack ReadBap(const std::filesystem::path& path, const std::optional<std::string>& angle_unit) {
  BapReadOptions options;
  if (angle_unit) options.angle_unit = AngleUnitArgument(*angle_unit);
  BapReadResult read = ValueOrRaise(ReadBapFile(path.string(), options));
  Warn(read.warnings);
  return FromBapTrack(read.track);
}

void WriteBap(const PyBodyTrack& track, const std::filesystem::path& path, const std::string& dialect,
              bool drop_unwritable) {
  BapWriteOptions options;
  const auto chosen = BapDialectByName(dialect);
  if (!chosen) throw py::value_error("dialect: expected one of " + BapDialectNames() + ", got '" + dialect + "'");
  options.dialect = *chosen;
  options.drop_unwritable = drop_unwritable;
  const BapWriteResult written = ValueOrRaise(WriteBapText(ToBapTrack(track), options));
  Warn(written.warnings);
  ThrowIfError(WriteFileAtomic(path.string(), written.text));
}

// What `fba encode IN.bap` warns: the stream carries no unit, a decoder assumes 1e-5 rad.
void WarnAboutUnit(const BapTrack& body) {
  if (body.angle_unit == BapAngleUnit::kRadian1e5) return;
  Warn({body.name + ": rotations in " + std::string(BapAngleUnitName(body.angle_unit)) +
        " are coded as written; the stream does not say so, and a decoder assumes 1e-5 rad: decode with "
        "angle_unit='" + std::string(BapAngleUnitOption(body.angle_unit)) + "'"});
}

py::bytes EncodeBody(const PyBodyTrack& track, int quant, int intra_period, bool start_codes, const std::string& ranges,
                     const std::string& bqp_table, bool skip_static) {
  const BapTrack body = ToBapTrack(track);
  if (body.frames.empty()) throw py::value_error("encode_body: the track has no frames");
  WarnAboutUnit(body);
  codec::EncoderOptions options;
  options.bap_quant = quant;
  options.bqp_table = BqpTableArgument(bqp_table);
  options.intra_period = intra_period;
  options.plane_start_codes = start_codes;
  options.ranges = RangesArgument(ranges);
  options.skip_static = skip_static;
  options.source_name = body.name;
  return EncodeWithoutGil([&] { return codec::EncodeBodyTrack(body, options); });
}

PyBodyTrack DecodeBody(const py::bytes& data, const std::string& bqp_table, const std::string& angle_unit, bool resync) {
  codec::DecoderOptions options = DecoderOptionsFor(resync, /*lr_copy=*/true);
  options.bqp_table = BqpTableArgument(bqp_table);
  const BapAngleUnit unit = AngleUnitArgument(angle_unit);
  codec::DecodeResult result = DecodeWithoutGil(std::string_view(data), options);
  result.body_track.angle_unit = unit;
  return FromBapTrack(result.body_track);
}

}  // namespace

PyBodyTrack FromBapTrack(const BapTrack& track) {
  PyBodyTrack t = EmptyBodyTrack(track.frames.size());
  t.fps = track.fps;
  t.name = track.name;
  t.angle_unit = track.angle_unit;
  int32_t* values = t.values.mutable_data();
  bool* mask = t.mask.mutable_data();
  int64_t* numbers = t.frame_numbers.mutable_data();
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const BapFrame& f = track.frames[i];
    numbers[i] = f.frame_number;
    for (int bap = 1; bap <= kNumBaps; ++bap) {
      mask[i * kNumBaps + bap - 1] = f.has(bap);
      values[i * kNumBaps + bap - 1] = f.value(bap);
    }
  }
  return t;
}

BapTrack ToBapTrack(const PyBodyTrack& t) {
  const size_t n = t.frames();
  if (Rows(t.mask) != n || Rows(t.frame_numbers) != n) {
    throw py::value_error("BodyTrack: values, mask and frame_numbers must have the same number of frames; they have " +
                          std::to_string(n) + ", " + std::to_string(Rows(t.mask)) + " and " +
                          std::to_string(Rows(t.frame_numbers)));
  }
  CheckFps(t.fps);
  BapTrack track;
  track.fps = t.fps;
  track.name = t.name;
  track.angle_unit = t.angle_unit;
  track.frames.resize(n);
  const int32_t* values = t.values.data();
  const bool* mask = t.mask.data();
  const int64_t* numbers = t.frame_numbers.data();
  for (size_t i = 0; i < n; ++i) {
    BapFrame& f = track.frames[i];
    f.frame_number = numbers[i];
    for (int bap = 1; bap <= kNumBaps; ++bap)
      if (mask[i * kNumBaps + bap - 1]) f.set(bap, values[i * kNumBaps + bap - 1]);
  }
  return track;
}

void BindBody(py::module_& m) {
  py::class_<PyBodyTrack>(m, "BodyTrack", R"doc(
A BAP track: the frames of a body animation, as numpy arrays (the body counterpart of Track).

Attributes (each frames long along axis 0):
  values         int32 (frames, 296): column n-1 holds BAP n as the source wrote it (rotations
                 in angle_unit; translations 181-183 and extension BAPs 187-296 unit-free).
  mask           bool (frames, 296): which BAPs each frame carries. Values outside the mask
                 are not kept: a track read back holds 0 there.
  frame_numbers  int64 (frames,): the numbers the source gave its frames.
  fps            frame rate, in (0, 1000].
  name           the track name written in a .bap header.
  angle_unit     'rad1e5' (1e-5 rad) or 'halfturn' (100000 = 180 deg): the unit of the
                 rotations, as read from the file; write_bap converts when a dialect fixes
                 another. A stream carries no unit.

Assigning an array converts it as Track's setters do (floats rounded, values beyond int32
raise ValueError).
)doc")
      .def(py::init([](py::object values, py::object mask, double fps, py::object frame_numbers, std::string name,
                       const std::string& angle_unit) {
             size_t n = 0;
             if (!values.is_none()) n = Rows(AsArray(values, kNumBaps, "values"));
             else if (!mask.is_none()) n = Rows(AsArray(mask, kNumBaps, "mask"));
             PyBodyTrack t = EmptyBodyTrack(n);
             if (!values.is_none()) t.values = Int32Columns(values, kNumBaps, "values");
             if (!mask.is_none()) t.mask = BoolColumns(mask, kNumBaps, "mask");
             if (!frame_numbers.is_none()) t.frame_numbers = Int64Vector(frame_numbers, "frame_numbers");
             CheckFps(fps);
             t.fps = fps;
             t.name = std::move(name);
             t.angle_unit = AngleUnitArgument(angle_unit);
             ToBapTrack(t);  // every array the same length
             return t;
           }),
           py::arg("values") = py::none(), py::arg("mask") = py::none(), py::arg("fps") = 25.0,
           py::arg("frame_numbers") = py::none(), py::arg("name") = "fba", py::arg("angle_unit") = "rad1e5",
           R"doc(
The frame count comes from `values` (or `mask`). Left out: values are 0; the mask holds the 186
standard BAPs (joints and root, what every .bap player reads) and no extension BAP; frames
are numbered 0, 1, 2, ...
)doc")
      .def_property(
          "values", [](const PyBodyTrack& t) { return t.values; },
          [](PyBodyTrack& t, const py::object& v) { t.values = Int32Columns(v, kNumBaps, "values"); })
      .def_property(
          "mask", [](const PyBodyTrack& t) { return t.mask; },
          [](PyBodyTrack& t, const py::object& v) { t.mask = BoolColumns(v, kNumBaps, "mask"); })
      .def_property(
          "frame_numbers", [](const PyBodyTrack& t) { return t.frame_numbers; },
          [](PyBodyTrack& t, const py::object& v) { t.frame_numbers = Int64Vector(v, "frame_numbers"); })
      .def_property(
          "fps", [](const PyBodyTrack& t) { return t.fps; },
          [](PyBodyTrack& t, double fps) {
            CheckFps(fps);
            t.fps = fps;
          })
      .def_readwrite("name", &PyBodyTrack::name)
      .def_property(
          "angle_unit", [](const PyBodyTrack& t) { return std::string(BapAngleUnitOption(t.angle_unit)); },
          [](PyBodyTrack& t, const std::string& unit) { t.angle_unit = AngleUnitArgument(unit); })
      .def_property_readonly(
          "duration", [](const PyBodyTrack& t) { return static_cast<double>(t.frames()) / t.fps; },
          "Length in seconds: frames / fps.")
      .def("__len__", &PyBodyTrack::frames)
      .def("copy", [](const PyBodyTrack& t) { return FromBapTrack(ToBapTrack(t)); }, "A deep copy (new arrays).")
      .def("__repr__", [](const PyBodyTrack& t) {
        char fps[32];
        std::snprintf(fps, sizeof fps, "%g", t.fps);
        return "fba.BodyTrack(" + std::to_string(t.frames()) + " frames, " + fps + " fps, name=" +
               std::string(py::repr(py::str(t.name))) + ", angle_unit='" + std::string(BapAngleUnitOption(t.angle_unit)) +
               "')";
      });

  m.def("read_bap", &ReadBap, py::arg("path"), py::kw_only(), py::arg("angle_unit") = py::none(), R"doc(
Reads a .bap file with the reader of `fba info` / `fba encode`: every dialect seen in real files
(the reference encoder's 3.1 and 3.2, VREng, Greta 2.1, the EPFL 1999 file). Values are kept as
written; angle_unit ('rad1e5' or 'halfturn') overrides the file's own unit (its "# angle unit:"
comment, else its version's convention). Quirks come as fba.FbaWarning; a file it cannot read
raises ValueError ("file:line: expected ..."), a file it cannot open OSError.
)doc");

  m.def("write_bap", &WriteBap, py::arg("track"), py::arg("path"), py::kw_only(), py::arg("dialect") = "canonical",
        py::arg("drop_unwritable") = false, R"doc(
Writes a .bap file atomically, in the dialect `fba decode --bap-dialect` / `fba convert
--bap-dialect` write: 'canonical' (the values as they are; read back unchanged), 'visage',
'vreng' or 'greta' (fba/bap_file.h; rotations converted where the dialect fixes a unit). A BAP
the dialect cannot hold raises ValueError, or with drop_unwritable=True is left out with a
warning. What a player of the dialect will do differently comes as fba.FbaWarning.
)doc");

  m.def("encode_body", &EncodeBody, py::arg("track"), py::kw_only(), py::arg("quant") = 1,
        py::arg("intra_period") = 1000, py::arg("start_codes") = false, py::arg("ranges") = "tight",
        py::arg("bqp_table") = "reference", py::arg("skip_static") = true, R"doc(
Encodes a body track as a body-only MPEG-4 FBA bitstream: the same bytes as `fba encode IN.bap
-o OUT.fba --bap-quant Q --intra-period N [--start-codes] [--ranges R] [--bqp-table T]
[--no-skip-static]`.

  quant         bap_quant 0..31 (0 = unquantised, for values within +-1860 only).
  intra_period  at most this many frames per intra period (mask changes also start one).
  start_codes   a plane start code before every intra plane.
  ranges        'tight' (smallest range codes per period) or 'full'; a decoder has no default
                BAP ranges, so 'defaults' raises ValueError.
  bqp_table     'reference' (the reference decoder's steps) or 'standard'; not in the stream,
                so decode with the same table.
  skip_static   skip frames that leave every coded value unchanged (the decoded track is the same).

The stream carries no unit: a track in half turns is coded as written, with a warning.
)doc");

  m.def("decode_body", &DecodeBody, py::arg("data"), py::kw_only(), py::arg("bqp_table") = "reference",
        py::arg("angle_unit") = "rad1e5", py::arg("resync") = false, R"doc(
Decodes the body part of an FBA bitstream (bytes; body-only or face + body) to a BodyTrack: the
frames `fba decode --bap-out` writes, from the first plane with body data on. bqp_table is the
one the stream was made with; angle_unit is what the track records for its rotations (the stream
does not say). resync skips damaged planes to the next start code. Raises ValueError naming the
bit offset of the first error.
)doc");
}

}  // namespace fba::python
