// The Python module `fba`: the codec, the synthesis layer, the .fap files and the reference
// rasterizer on numpy arrays, without a subprocess. Thin glue: every rule lives in the
// libraries; this file converts arguments and results and documents them.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "fba/render/face_shapes.h"
#include "fba/render/metrics.h"
#include "fba/render/renderer.h"
#include "codec/track_align.h"
#include "synthesis/synthesize.h"
#include "tools/python/py_body.h"
#include "tools/python/py_codec.h"
#include "tools/python/py_track.h"

namespace fba::python {
namespace {

PyTrack ReadFap(const std::filesystem::path& path, double headerless_fps) {
  FapReadOptions options;
  options.headerless_fps = headerless_fps;
  FapReadResult read = ValueOrRaise(ReadFapFile(path.string(), options));
  Warn(read.warnings);
  return FromFapTrack(read.track);
}

void WriteFap(const PyTrack& track, const std::filesystem::path& path) {
  ThrowIfError(WriteFileAtomic(path.string(), WriteFapText(ToFapTrack(track))));
}

py::bytes Encode(const PyTrack& track, int quant, int intra_period, std::optional<int> max_error, bool start_codes,
                 const std::string& ranges, bool mirror_pairs, const std::optional<PyBodyTrack>& body, int bap_quant,
                 const std::string& bqp_table) {
  FapTrack fap = ToFapTrack(track);
  if (fap.frames.empty()) throw py::value_error("encode: the track has no frames");
  // The options `fba encode` sets for the same flags, so the bytes are the CLI's.
  codec::EncoderOptions options;
  options.fap_quant = quant;
  options.intra_period = intra_period;
  options.max_error = max_error.value_or(0);
  options.plane_start_codes = start_codes;
  options.ranges = RangesArgument(ranges);
  options.mirror_pairs = mirror_pairs;
  options.bap_quant = bap_quant;
  options.bqp_table = BqpTableArgument(bqp_table);
  options.source_name = fap.name;
  BapTrack bap;
  if (body) {
    // As `fba encode IN.fap --bap IN.bap`: the body at the face's rate, the shorter track held.
    codec::AlignedTracks aligned = codec::AlignBodyToFace(fap, ToBapTrack(*body), fap.name, body->name);
    Warn(aligned.warnings);
    fap = std::move(aligned.face);
    bap = std::move(aligned.body);
  }
  return EncodeWithoutGil([&] { return body ? codec::EncodeTracks(fap, bap, options) : codec::EncodeTrack(fap, options); });
}

PyTrack Decode(const py::bytes& data, bool resync, bool lr_copy) {
  const codec::DecodeResult result = DecodeWithoutGil(std::string_view(data), DecoderOptionsFor(resync, lr_copy));
  return FromFapTrack(result.track);
}

// fba.Decoder: the stream decoder fed chunks.
class PyDecoder {
 public:
  PyDecoder(bool resync, bool lr_copy) : decoder_(DecoderOptionsFor(resync, lr_copy)) {}

  PyTrack Push(const py::bytes& data) {
    if (finished_) throw py::value_error("Decoder: push() after finish()");
    decoder_.Push(std::string_view(data));
    return Drain();
  }
  PyTrack Finish() {
    if (!finished_) decoder_.PushEnd();
    finished_ = true;
    return Drain();
  }
  double fps() const { return fps_; }
  bool done() const { return done_; }
  const std::vector<std::string>& warnings() const { return decoder_.warnings(); }

 private:
  // Every frame the input so far completes. An error raises at once when no frame came out
  // before it in this call; otherwise those frames are returned and the next call raises.
  PyTrack Drain() {
    if (!pending_error_.ok()) Raise(pending_error_);
    FapTrack track;
    codec::DecodedFrame frame;
    for (;;) {
      auto event = decoder_.Next(frame);
      if (!event.ok()) {
        if (track.frames.empty()) {
          Warn(NewWarnings());
          Raise(event.status());
        }
        pending_error_ = event.status();
        break;
      }
      if (*event == codec::DecodeEvent::kEndOfStream) {
        done_ = true;
        // The frame slots skipped after the last plane, as fba.decode gives them.
        ThrowIfError(builder_.Finish(decoder_.frame_slots(), track.frames, "<bytes>"));
        break;
      }
      if (*event != codec::DecodeEvent::kFrame) break;
      if (!have_fps_) fps_ = frame.plane.frame_rate;
      have_fps_ = true;
      // The frames fba.decode gives: skipped slots repeat the held frame, held values explicit.
      ThrowIfError(builder_.Add(frame, track.frames, "<bytes>"));
    }
    Warn(NewWarnings());
    track.fps = fps_;
    return FromFapTrack(track);
  }
  std::vector<std::string> NewWarnings() {
    const std::vector<std::string>& all = decoder_.warnings();
    std::vector<std::string> fresh(all.begin() + static_cast<ptrdiff_t>(warned_), all.end());
    warned_ = all.size();
    return fresh;
  }

  codec::StreamDecoder decoder_;
  codec::TrackBuilder builder_;
  Status pending_error_;
  double fps_ = codec::kDefaultStreamFrameRate;
  bool have_fps_ = false, finished_ = false, done_ = false;
  size_t warned_ = 0;
};

PyTrack Synthesize(std::optional<std::string> emotion, std::optional<double> activation, std::optional<double> angle,
                   double intensity, double duration, double fps, uint64_t seed, bool blinks,
                   std::optional<std::string> timeline_text, const std::string& fap2, const std::string& angles,
                   const std::string& lower_lip) {
  namespace syn = fba::synthesis;
  const int modes = emotion.has_value() + angle.has_value() + timeline_text.has_value();
  if (modes != 1) throw py::value_error("synthesize: give exactly one of emotion=, angle= or timeline=");
  syn::Timeline timeline;
  if (timeline_text) {
    if (activation) throw py::value_error("synthesize: a timeline sets activation= per line, not as an argument");
    timeline = ValueOrRaise(syn::ParseTimeline(*timeline_text, "<timeline>"));
  } else {
    if (!(intensity >= 0 && intensity <= 1)) throw py::value_error("intensity: expected 0..1, got " + std::to_string(intensity));
    if (!(duration > 0)) throw py::value_error("duration: expected seconds > 0, got " + std::to_string(duration));
    syn::EmotionRequest request;
    request.name = emotion.value_or("");
    request.angle = angle;
    request.activation = activation;
    timeline = syn::SingleEmotionTimeline(request, duration, intensity);
  }
  if (angles != "whissell" && angles != "grid")
    throw py::value_error("angles: expected 'whissell' or 'grid', got '" + angles + "'");
  if (lower_lip != "printed" && lower_lip != "physical")
    throw py::value_error("lower_lip: expected 'printed' or 'physical', got '" + lower_lip + "'");
  const syn::ProfileSet profiles(lower_lip == "physical" ? syn::LowerLipReading::kPhysical
                                                         : syn::LowerLipReading::kAsPrinted);
  syn::SynthOptions options;
  options.profiles = &profiles;
  options.angles = angles == "grid" ? syn::AngleSet::kGrid : syn::AngleSet::kWhissell;
  options.fps = fps;
  options.seed = seed;
  options.blinks = blinks;
  if (fap2 == "off") options.output = syn::FapOutput::kLowLevel;
  else if (fap2 == "only") options.output = syn::FapOutput::kExpression;
  else if (fap2 == "also") options.output = syn::FapOutput::kBoth;
  else throw py::value_error("fap2: expected 'off', 'only' or 'also', got '" + fap2 + "'");
  return FromFapTrack(ValueOrRaise(syn::SynthesizeTimeline(timeline, options)));
}

py::array_t<uint8_t> Render(const PyTrack& track, std::pair<int, int> size, const std::string& model, int supersample) {
  const FapTrack fap = ToFapTrack(track);
  render::RenderOptions options;
  options.width = size.first;
  options.height = size.second;
  options.supersample = supersample;
  render::Renderer renderer = ValueOrRaise(render::Renderer::Create(ValueOrRaise(render::LoadModel(model)), options));
  const size_t frame_bytes = static_cast<size_t>(size.first) * static_cast<size_t>(size.second) * 3;
  py::array_t<uint8_t> out({static_cast<py::ssize_t>(fap.frames.size()), py::ssize_t{size.second},
                            py::ssize_t{size.first}, py::ssize_t{3}});
  uint8_t* pixels = out.mutable_data();
  {
    py::gil_scoped_release unlocked;
    render::FapHold hold;
    render::Image image;
    for (size_t i = 0; i < fap.frames.size(); ++i) {
      renderer.Render(hold.Apply(fap.frames[i]), image);
      std::copy(image.rgb.begin(), image.rgb.end(), pixels + i * frame_bytes);
    }
  }
  return out;
}

// Pictures for the metrics: (h, w, 3) uint8, or a stack (n, h, w, 3).
std::vector<render::Image> Pictures(const py::handle& data, const char* what) {
  auto a = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(data);
  if (!a) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + ": expected a uint8 array of RGB pictures");
  }
  const bool stack = a.ndim() == 4;
  if (!(a.ndim() == 3 || stack) || a.shape(a.ndim() - 1) != 3)
    throw py::value_error(std::string(what) + ": expected shape (height, width, 3) or (frames, height, width, 3)");
  const py::ssize_t n = stack ? a.shape(0) : 1, h = a.shape(a.ndim() - 3), w = a.shape(a.ndim() - 2);
  std::vector<render::Image> pictures;
  const uint8_t* p = a.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    render::Image image(static_cast<int>(w), static_cast<int>(h));
    std::copy(p + i * w * h * 3, p + (i + 1) * w * h * 3, image.rgb.begin());
    pictures.push_back(std::move(image));
  }
  return pictures;
}

template <typename Metric>
py::object PictureMetric(const py::handle& a, const py::handle& b, Metric metric) {
  const std::vector<render::Image> pa = Pictures(a, "a"), pb = Pictures(b, "b");
  if (pa.size() != pb.size()) throw py::value_error("a and b must hold the same number of pictures");
  const bool stack = py::array::ensure(a).ndim() == 4;
  py::array_t<double> out(static_cast<py::ssize_t>(pa.size()));
  for (size_t i = 0; i < pa.size(); ++i) out.mutable_data()[i] = ValueOrRaise(metric(pa[i], pb[i]));
  if (!stack) return py::float_(out.data()[0]);
  return out;
}

}  // namespace
}  // namespace fba::python

PYBIND11_MODULE(fba, m) {
  using namespace fba;          // NOLINT: the module's definitions read better unqualified
  using namespace fba::python;  // NOLINT
  m.doc() = R"doc(
fba: MPEG-4 Face Animation on numpy arrays.

The codec (FAP bitstreams, bit-exact to the reference decoder), expressive synthesis from
emotion words and timelines, .fap files and the reference rasterizer, from the C++ toolkit.

    import fba
    track = fba.synthesize(emotion="joy", duration=2.0, seed=7)   # fba.Track
    stream = fba.encode(track, quant=4)                           # bytes, as `fba encode`
    back = fba.decode(stream)
    frames = fba.render(back, size=(256, 256))                    # uint8 (frames, 256, 256, 3)

A track's arrays: track.values (int32, frames x 68; column n-1 is FAP n), track.mask (bool,
frames x 68), track.viseme / track.expression (FAP 1 / 2 fields), track.fps. Errors raise
ValueError (bad input) or OSError (files) with the library's one-line message; warnings are
Python warnings of category fba.FbaWarning.
)doc";
  m.attr("__version__") = FBA_VERSION;
  static PyObject* warning = PyErr_NewExceptionWithDoc(
      "fba.FbaWarning", "A warning from the fba libraries (a quirk of the input that was read anyway).",
      PyExc_UserWarning, nullptr);
  m.attr("FbaWarning") = py::handle(warning);
  SetWarningCategory(warning);

  BindTrack(m);
  BindRecognize(m);
  BindAnalyze(m);
  BindBody(m);

  m.def("read_fap", &ReadFap, py::arg("path"), py::kw_only(), py::arg("headerless_fps") = 25.0, R"doc(
Reads a .fap file: the tolerant reader of `fba info` / `fba encode` (versions 2.0-2.2, comments,
CRLF, Greta's 69-entry masks and one-value FAP 1/2, float values, headerless SEMAINE messages read
at `headerless_fps`). Quirks come as fba.FbaWarning; a file it cannot read raises ValueError
("file:line: expected ..., found ..."), a file it cannot open OSError.
)doc");

  m.def("write_fap", &WriteFap, py::arg("track"), py::arg("path"), R"doc(
Writes canonical .fap version 2.1, the bytes `fba synth` / `fba decode` write for the same
track, atomically (a temporary file renamed into place). Raises OSError when it cannot write.
)doc");

  m.def("encode", &Encode, py::arg("track"), py::arg("quant") = 1, py::arg("intra_period") = 1000,
        py::arg("max_error") = py::none(), py::arg("start_codes") = false, py::kw_only(),
        py::arg("ranges") = "tight", py::arg("mirror_pairs") = false, py::arg("body") = py::none(),
        py::arg("bap_quant") = 1, py::arg("bqp_table") = "reference", R"doc(
Encodes a track as an MPEG-4 FAP bitstream (.fba): the same bytes as
`fba encode IN.fap -o OUT.fba --quant Q --intra-period N [--max-error E] [--start-codes]`;
with body=BodyTrack, face + body planes in one stream, as `fba encode IN.fap --bap IN.bap
--bap-quant B --bqp-table T` (a body at another rate is resampled to the face's, the shorter
track holds its last frame, with a warning). encode_body() makes a body-only stream.

  quant         fap_quant 0..31 (0 = lossless); each value stays within floor(QP * quant / 2).
  intra_period  at most this many frames per intra period (mask changes also start one).
  max_error     error-bounded mode: code the cheapest level within this many FAP units.
  start_codes   a plane start code before every intra plane (random access, resync).
  ranges        'tight' (smallest range codes per period), 'full' or 'defaults'.
  mirror_pairs  leave out right FAPs equal to their left twin (needs a decoder's L/R copy).
  bap_quant     bap_quant 0..31 of the body planes; bqp_table 'reference' or 'standard'.

Raises ValueError for a value no range code can represent or options out of range.
)doc");

  m.def("decode", &Decode, py::arg("data"), py::kw_only(), py::arg("resync") = false, py::arg("lr_copy") = true,
        R"doc(
Decodes a whole FAP bitstream (bytes): the frames `fba decode` writes (the coded mask plus the
FAPs the left/right copy filled). `resync` skips damaged planes to the next plane start code
(with a warning); `lr_copy=False` turns off the reference decoder's left/right copy. Raises
ValueError naming the bit offset of the first error. The body part of a face + body stream:
decode_body().
)doc");

  py::class_<PyDecoder>(m, "Decoder", R"doc(
Decoder(*, resync=False, lr_copy=True)

The streaming decoder: feed a stream in chunks as it arrives (a socket, a pipe), get the frames
each chunk completes. A plane is decoded as soon as its bytes (and at most one plane's worst
case after them) have come, in constant memory.

    dec = fba.Decoder()
    for chunk in chunks:
        part = dec.push(chunk)        # fba.Track of the frames this chunk completed
    rest = dec.finish()               # end of input: the last frames

A damaged stream raises ValueError: at once when the chunk gave no frame before the damage,
else on the next call (after the good frames were returned).
)doc")
      .def(py::init<bool, bool>(), py::kw_only(), py::arg("resync") = false, py::arg("lr_copy") = true)
      .def("push", &PyDecoder::Push, py::arg("data"), "The frames these bytes complete, as a Track (often none, sometimes several).")
      .def("finish", &PyDecoder::Finish, "Ends the input; returns the frames that were still waiting for bytes.")
      .def_property_readonly("fps", &PyDecoder::fps, "The stream's frame rate (from its first plane).")
      .def_property_readonly("done", &PyDecoder::done, "True once the stream's end code has been read.")
      .def_property_readonly("warnings", &PyDecoder::warnings, "Every warning so far (also issued as FbaWarning).");

  m.def("synthesize", &Synthesize, py::arg("emotion") = py::none(), py::kw_only(), py::arg("activation") = py::none(),
        py::arg("angle") = py::none(), py::arg("intensity") = 1.0, py::arg("duration") = 4.0, py::arg("fps") = 25.0,
        py::arg("seed") = 1, py::arg("blinks") = false, py::arg("timeline") = py::none(), py::arg("fap2") = "off",
        py::arg("angles") = "whissell", py::arg("lower_lip") = "printed", R"doc(
An expressive track after Raouzaiou, Tsapatsoulis and Kollias: the same track as
`fba synth --emotion E [--activation A] --duration D --fps F --seed S`. Give one of:

  emotion   an archetype (joy, sadness, anger, fear, disgust, surprise), a profile or an
            emotion word ("terror", "worry", ...); `activation` (Whissell scale, about 1..7)
            overrides the word's own.
  angle     a bare angle on the emotion wheel, in degrees.
  timeline  the text of a keyframe timeline (synthesis/README.md); duration comes from it.

fap2 is 'off' (low-level FAPs), 'only' (the expression FAP 2 instead) or 'also'; angles and
lower_lip are `fba synth --angles` (whissell or grid) and `--lower-lip` (printed or physical).
The same arguments and seed give the same track on every platform.
)doc");

  m.def("render", &Render, py::arg("track"), py::arg("size") = std::pair<int, int>(256, 256), py::kw_only(),
        py::arg("model") = "default", py::arg("supersample") = 1, R"doc(
Plays a track on a face model with the reference rasterizer, like `fba render`: uint8 RGB of
shape (frames, height, width, 3) for size=(width, height). FAPs outside a frame's mask hold
their last value. model is "default" (the built-in face) or a Candide-3 .wfm path;
supersample 1..4 anti-aliases. Bit-identical output on every run.
)doc");

  m.def(
      "psnr", [](const py::array& a, const py::array& b) { return PictureMetric(a, b, render::Psnr); },
      py::arg("a"), py::arg("b"), R"doc(
Luma PSNR of b against a in dB (peak 255; inf for identical pictures), as `fba compare --render`.
Pictures are uint8 RGB (height, width, 3), as render() gives them: a float for two pictures,
a float64 array of one value per frame for two stacks (frames, height, width, 3).
)doc");
  m.def(
      "ssim", [](const py::array& a, const py::array& b) { return PictureMetric(a, b, render::Ssim); },
      py::arg("a"), py::arg("b"), R"doc(
Mean luma SSIM over 8x8 windows (Wang et al. 2004; 1 for identical pictures), as
`fba compare --render`: a float for two (height, width, 3) uint8 pictures, a float64 array of
one value per frame for two stacks (frames, height, width, 3).
)doc");
}
