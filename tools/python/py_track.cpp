#include "tools/python/py_track.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace fba::python {
namespace {

PyObject* g_warning_category = nullptr;

std::string ShapeText(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out += (i ? ", " : "") + std::to_string(a.shape(i));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

// Calls `take(index, value)` for every element as int64, refusing what does not fit [lo, hi];
// floats are rounded to the nearest integer first.
template <typename Take>
void ForEachInteger(const py::array& a, const char* what, int64_t lo, int64_t hi, Take take) {
  const char kind = a.dtype().kind();
  auto bad = [&](const std::string& value, py::ssize_t i) {
    throw py::value_error(std::string(what) + ": value " + value + " at flat index " + std::to_string(i) +
                          " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  };
  if (kind == 'f') {
    auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    const double* p = d.data();
    for (py::ssize_t i = 0; i < d.size(); ++i) {
      const double r = std::round(p[i]);
      if (!(r >= static_cast<double>(lo) && r <= static_cast<double>(hi))) bad(std::to_string(p[i]), i);
      take(i, static_cast<int64_t>(r));
    }
  } else if (kind == 'u' && a.itemsize() == 8) {
    auto d = py::array_t<uint64_t, py::array::c_style | py::array::forcecast>::ensure(a);
    const uint64_t* p = d.data();
    for (py::ssize_t i = 0; i < d.size(); ++i) {
      if (p[i] > static_cast<uint64_t>(hi)) bad(std::to_string(p[i]), i);
      take(i, static_cast<int64_t>(p[i]));
    }
  } else if (kind == 'i' || kind == 'u' || kind == 'b') {
    auto d = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
    const int64_t* p = d.data();
    for (py::ssize_t i = 0; i < d.size(); ++i) {
      if (p[i] < lo || p[i] > hi) bad(std::to_string(p[i]), i);
      take(i, p[i]);
    }
  } else {
    throw py::value_error(std::string(what) + ": expected numbers, got an array of dtype " +
                          std::string(py::str(a.dtype())));
  }
}

}  // namespace

py::array AsArray(const py::handle& data, int columns, const char* what) {
  py::array a = py::array::ensure(data);
  if (!a) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + ": expected an array");
  }
  const bool ok = columns == 0 ? a.ndim() == 1 : a.ndim() == 2 && a.shape(1) == columns;
  if (!ok) {
    throw py::value_error(std::string(what) + ": expected shape " +
                          (columns == 0 ? std::string("(frames,)") : "(frames, " + std::to_string(columns) + ")") +
                          ", got " + ShapeText(a));
  }
  return a;
}

void CheckFps(double fps) {
  if (!(fps > 0 && fps <= 1000)) throw py::value_error("fps: expected a frame rate in (0, 1000], got " + std::to_string(fps));
}

py::array_t<int32_t> Int32Columns(const py::handle& data, int columns, const char* what) {
  const py::array a = AsArray(data, columns, what);
  py::array_t<int32_t> out({a.shape(0), a.shape(1)});
  int32_t* o = out.mutable_data();
  ForEachInteger(a, what, std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max(),
                 [o](py::ssize_t i, int64_t v) { o[i] = static_cast<int32_t>(v); });
  return out;
}

py::array_t<bool> BoolColumns(const py::handle& data, int columns, const char* what) {
  const py::array a = AsArray(data, columns, what);
  py::array_t<bool> out({a.shape(0), a.shape(1)});
  bool* o = out.mutable_data();
  ForEachInteger(a, what, 0, 1, [o](py::ssize_t i, int64_t v) { o[i] = v != 0; });
  return out;
}

py::array_t<int64_t> Int64Vector(const py::handle& data, const char* what) {
  const py::array a = AsArray(data, 0, what);
  py::array_t<int64_t> out(a.shape(0));
  int64_t* o = out.mutable_data();
  ForEachInteger(a, what, std::numeric_limits<int64_t>::min(), std::numeric_limits<int64_t>::max(),
                 [o](py::ssize_t i, int64_t v) { o[i] = v; });
  return out;
}

PyTrack EmptyTrack(size_t frames) {
  const auto n = static_cast<py::ssize_t>(frames);
  PyTrack t;
  t.values = py::array_t<int32_t>({n, py::ssize_t{kNumFaps}});
  t.mask = py::array_t<bool>({n, py::ssize_t{kNumFaps}});
  t.viseme = py::array_t<int32_t>({n, py::ssize_t{kVisemeColumns}});
  t.expression = py::array_t<int32_t>({n, py::ssize_t{kExpressionColumns}});
  t.frame_numbers = py::array_t<int64_t>(n);
  std::fill_n(t.values.mutable_data(), t.values.size(), 0);
  std::fill_n(t.viseme.mutable_data(), t.viseme.size(), 0);
  std::fill_n(t.expression.mutable_data(), t.expression.size(), 0);
  bool* mask = t.mask.mutable_data();
  int64_t* numbers = t.frame_numbers.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    numbers[i] = i;
    for (int fap = 1; fap <= kNumFaps; ++fap) mask[i * kNumFaps + fap - 1] = fap >= kFirstLowLevelFap;
  }
  return t;
}

PyTrack FromFapTrack(const FapTrack& track) {
  PyTrack t = EmptyTrack(track.frames.size());
  t.fps = track.fps;
  t.name = track.name;
  int32_t* values = t.values.mutable_data();
  bool* mask = t.mask.mutable_data();
  int32_t* viseme = t.viseme.mutable_data();
  int32_t* expression = t.expression.mutable_data();
  int64_t* numbers = t.frame_numbers.mutable_data();
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const FapFrame& f = track.frames[i];
    numbers[i] = f.frame_number;
    for (int fap = 1; fap <= kNumFaps; ++fap) {
      mask[i * kNumFaps + fap - 1] = f.has(fap);
      values[i * kNumFaps + fap - 1] = fap >= kFirstLowLevelFap ? f.value(fap) : 0;
    }
    const VisemeParams& v = f.viseme;
    const int vis[kVisemeColumns] = {v.select1, v.select2, v.blend, v.def};
    std::copy(vis, vis + kVisemeColumns, viseme + i * kVisemeColumns);
    const ExpressionParams& e = f.expression;
    const int ex[kExpressionColumns] = {e.select1, e.intensity1, e.select2, e.intensity2, e.init_face, e.def};
    std::copy(ex, ex + kExpressionColumns, expression + i * kExpressionColumns);
  }
  return t;
}

FapTrack ToFapTrack(const PyTrack& t) {
  const size_t n = t.frames();
  if (Rows(t.mask) != n || Rows(t.viseme) != n || Rows(t.expression) != n || Rows(t.frame_numbers) != n) {
    throw py::value_error("Track: values, mask, viseme, expression and frame_numbers must have the same number of "
                          "frames; they have " + std::to_string(n) + ", " + std::to_string(Rows(t.mask)) + ", " +
                          std::to_string(Rows(t.viseme)) + ", " + std::to_string(Rows(t.expression)) + " and " +
                          std::to_string(Rows(t.frame_numbers)));
  }
  CheckFps(t.fps);
  FapTrack track;
  track.fps = t.fps;
  track.name = t.name;
  track.frames.resize(n);
  const int32_t* values = t.values.data();
  const bool* mask = t.mask.data();
  const int32_t* viseme = t.viseme.data();
  const int32_t* expression = t.expression.data();
  const int64_t* numbers = t.frame_numbers.data();
  for (size_t i = 0; i < n; ++i) {
    FapFrame& f = track.frames[i];
    f.frame_number = numbers[i];
    for (int fap = 1; fap <= kNumFaps; ++fap) {
      if (mask[i * kNumFaps + fap - 1]) f.mask.set(static_cast<size_t>(fap - 1));
      if (fap >= kFirstLowLevelFap) f.values[static_cast<size_t>(fap - 1)] = values[i * kNumFaps + fap - 1];
    }
    const int32_t* v = viseme + i * kVisemeColumns;
    f.viseme = {v[0], v[1], v[2], v[3]};
    const int32_t* e = expression + i * kExpressionColumns;
    f.expression = {e[0], e[1], e[2], e[3], e[4], e[5]};
  }
  return track;
}

void Raise(const Status& status) {
  if (status.code() == StatusCode::kIoError) {
    PyErr_SetString(PyExc_OSError, status.message().c_str());
    throw py::error_already_set();
  }
  throw py::value_error(status.message());
}

void SetWarningCategory(PyObject* category) { g_warning_category = category; }

void Warn(const std::vector<std::string>& messages) {
  for (const std::string& m : messages) {
    if (PyErr_WarnEx(g_warning_category ? g_warning_category : PyExc_UserWarning, m.c_str(), 2) != 0)
      throw py::error_already_set();  // the warning filter turned it into an error
  }
}

void BindTrack(py::module_& m) {
  py::class_<PyTrack>(m, "Track", R"doc(
A FAP track: the frames of a face animation, as numpy arrays.

Attributes (each frames long along axis 0):
  values         int32 (frames, 68): column n-1 holds FAP n in FAP units (FAPs 3..68;
                 columns 0 and 1, FAP 1 and 2, are the high-level fields below).
  mask           bool (frames, 68): which FAPs each frame carries. A FAP outside the mask
                 holds its last value when played (MPEG-4 decoder behaviour).
  viseme         int32 (frames, 4): FAP 1 as select1, select2, blend, def (valid where mask[:, 0]).
  expression     int32 (frames, 6): FAP 2 as select1, intensity1, select2, intensity2,
                 init_face, def (valid where mask[:, 1]).
  frame_numbers  int64 (frames,): the numbers the source gave its frames (frames are timed
                 by their index and fps, never by these).
  fps            frame rate, in (0, 1000].
  name           the track name written in a .fap header.

The arrays belong to the track: change them in place, or assign any array-like of the same
shape (assigning converts: floats are rounded to the nearest integer, and values beyond
int32 raise ValueError). All arrays must have the same number of frames when the track is
used.
)doc")
      .def(py::init([](py::object values, py::object mask, double fps, py::object viseme, py::object expression,
                       py::object frame_numbers, std::string name) {
             size_t n = 0;
             if (!values.is_none()) n = Rows(AsArray(values, kNumFaps, "values"));
             else if (!mask.is_none()) n = Rows(AsArray(mask, kNumFaps, "mask"));
             PyTrack t = EmptyTrack(n);
             if (!values.is_none()) t.values = Int32Columns(values, kNumFaps, "values");
             if (!mask.is_none()) t.mask = BoolColumns(mask, kNumFaps, "mask");
             if (!viseme.is_none()) t.viseme = Int32Columns(viseme, kVisemeColumns, "viseme");
             if (!expression.is_none()) t.expression = Int32Columns(expression, kExpressionColumns, "expression");
             if (!frame_numbers.is_none()) t.frame_numbers = Int64Vector(frame_numbers, "frame_numbers");
             CheckFps(fps);
             t.fps = fps;
             t.name = std::move(name);
             ToFapTrack(t);  // every array the same length
             return t;
           }),
           py::arg("values") = py::none(), py::arg("mask") = py::none(), py::arg("fps") = 25.0,
           py::arg("viseme") = py::none(), py::arg("expression") = py::none(), py::arg("frame_numbers") = py::none(),
           py::arg("name") = "fba",
           R"doc(
The frame count comes from `values` (or `mask`). Left out: values are 0; the mask holds every
low-level FAP (3..68) and neither FAP 1 nor 2; viseme and expression fields are 0; frames are
numbered 0, 1, 2, ...
)doc")
      .def_property(
          "values", [](const PyTrack& t) { return t.values; },
          [](PyTrack& t, const py::object& v) { t.values = Int32Columns(v, kNumFaps, "values"); })
      .def_property(
          "mask", [](const PyTrack& t) { return t.mask; },
          [](PyTrack& t, const py::object& v) { t.mask = BoolColumns(v, kNumFaps, "mask"); })
      .def_property(
          "viseme", [](const PyTrack& t) { return t.viseme; },
          [](PyTrack& t, const py::object& v) { t.viseme = Int32Columns(v, kVisemeColumns, "viseme"); })
      .def_property(
          "expression", [](const PyTrack& t) { return t.expression; },
          [](PyTrack& t, const py::object& v) { t.expression = Int32Columns(v, kExpressionColumns, "expression"); })
      .def_property(
          "frame_numbers", [](const PyTrack& t) { return t.frame_numbers; },
          [](PyTrack& t, const py::object& v) { t.frame_numbers = Int64Vector(v, "frame_numbers"); })
      .def_property(
          "fps", [](const PyTrack& t) { return t.fps; },
          [](PyTrack& t, double fps) {
            CheckFps(fps);
            t.fps = fps;
          })
      .def_readwrite("name", &PyTrack::name)
      .def_property_readonly(
          "duration", [](const PyTrack& t) { return static_cast<double>(t.frames()) / t.fps; },
          "Length in seconds: frames / fps.")
      .def("__len__", &PyTrack::frames)
      .def("copy",
           [](const PyTrack& t) { return FromFapTrack(ToFapTrack(t)); }, "A deep copy (new arrays).")
      .def("__repr__", [](const PyTrack& t) {
        char fps[32];
        std::snprintf(fps, sizeof fps, "%g", t.fps);
        return "fba.Track(" + std::to_string(t.frames()) + " frames, " + fps + " fps, name=" +
               std::string(py::repr(py::str(t.name))) + ")";
      });
}

}  // namespace fba::python
