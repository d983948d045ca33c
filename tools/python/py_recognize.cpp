// fba.recognize: the recognizer of synthesis/recognize.h on a Track, with the options and the
// results of `fba recognize IN.fap --report` (the same recognizer, the same neutral hypothesis,
// the same per-frame values), as numpy arrays and Python lists.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fba/fap_table.h"
#include "synthesis/recognize.h"
#include "tools/python/py_track.h"
#include "tools/recognizer_build.h"

namespace fba::python {
namespace {

namespace syn = fba::synthesis;

py::object WordOrNone(const syn::Recognizer& recognizer, int word) {
  if (word < 0) return py::none();
  return py::str(recognizer.words().all()[static_cast<size_t>(word)].word);
}

py::object CandidateOrNone(const syn::Recognizer& recognizer, int candidate) {
  if (candidate < 0) return py::none();
  return py::str(recognizer.candidates()[static_cast<size_t>(candidate)].name);
}

py::dict Recognize(const PyTrack& track, std::optional<double> threshold,
                   const std::vector<std::filesystem::path>& profile_files,
                   const std::vector<std::filesystem::path>& word_files, const std::string& lower_lip,
                   const std::string& angles, bool wheel_blends, bool neutral_hypothesis, double hysteresis,
                   double reference_frames) {
  if (!(reference_frames >= 0 && reference_frames <= 1e9))
    throw py::value_error("reference_frames: expected 0 (values as given) or the neutral reference's frame count");
  if (lower_lip != "printed" && lower_lip != "physical")
    throw py::value_error("lower_lip: expected 'printed' or 'physical', got '" + lower_lip + "'");
  if (angles != "whissell" && angles != "grid")
    throw py::value_error("angles: expected 'whissell' or 'grid', got '" + angles + "'");
  cli::RecognizerArgs args;
  for (const auto& path : profile_files) args.profile_files.push_back(path.string());
  for (const auto& path : word_files) args.word_files.push_back(path.string());
  args.threshold = threshold;
  args.hysteresis = hysteresis;
  args.angles = angles;
  args.lower_lip = lower_lip;
  args.no_wheel_blends = !wheel_blends;
  args.no_neutral_hypothesis = !neutral_hypothesis;
  const syn::Recognizer recognizer = ValueOrRaise(cli::MakeRecognizer(args));
  const FapTrack fap = ToFapTrack(track);
  // As `fba recognize`: the noise from the track, plus an analysed track's neutral reference.
  const syn::FapNoise noise = syn::EstimateFapNoise(fap, reference_frames);
  const syn::TrackRecognition recognition = syn::RecognizeTrack(fap, recognizer, &noise);

  const auto n = static_cast<py::ssize_t>(recognition.frames.size());
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  py::array_t<double> beliefs({n, py::ssize_t{syn::kNumArchetypes}});
  py::array_t<double> activation(n), neutral(n);
  py::array_t<int32_t> measured(n), profile_size(n);
  py::list labels, top, profile, word;
  for (py::ssize_t i = 0; i < n; ++i) {
    const syn::FrameRecognition& f = recognition.frames[static_cast<size_t>(i)];
    for (int a = 1; a <= syn::kNumArchetypes; ++a) beliefs.mutable_at(i, a - 1) = f.belief[static_cast<size_t>(a)];
    activation.mutable_at(i) = f.top ? f.activation : kNan;
    neutral.mutable_at(i) = f.neutral >= 0 ? f.neutral : kNan;
    measured.mutable_at(i) = f.measured;
    profile_size.mutable_at(i) = f.profile_size;
    labels.append(std::string(syn::LabelName(f.label)));
    top.append(f.top ? py::object(py::str(std::string(syn::LabelName(f.top)))) : py::none());
    profile.append(CandidateOrNone(recognizer, f.candidate));
    word.append(WordOrNone(recognizer, f.word));
  }
  py::list segments;
  for (const syn::RecognisedSegment& s : recognition.segments) {
    py::dict segment;
    segment["first"] = s.first;
    segment["last"] = s.last;
    segment["label"] = std::string(syn::LabelName(s.label));
    segment["belief"] = s.belief;
    segment["activation"] = s.label == syn::kNone ? kNan : s.activation;
    segment["word"] = WordOrNone(recognizer, s.word);
    segment["profile"] = CandidateOrNone(recognizer, s.candidate);
    segments.append(segment);
  }
  py::list archetypes;
  for (int a = 1; a <= syn::kNumArchetypes; ++a) archetypes.append(std::string(syn::LabelName(a)));
  py::dict out;
  out["label"] = labels;
  out["top"] = top;
  out["archetypes"] = py::tuple(archetypes);
  out["beliefs"] = beliefs;
  out["profile"] = profile;
  out["activation"] = activation;
  out["word"] = word;
  out["measured"] = measured;
  out["profile_size"] = profile_size;
  out["neutral"] = neutral;
  out["segments"] = segments;
  out["threshold"] = recognition.threshold;
  return out;
}

}  // namespace

void BindRecognize(py::module_& m) {
  m.def("recognize", &Recognize, py::arg("track"), py::kw_only(), py::arg("threshold") = py::none(),
        py::arg("profiles") = std::vector<std::filesystem::path>{},
        py::arg("words") = std::vector<std::filesystem::path>{}, py::arg("lower_lip") = "printed",
        py::arg("angles") = "whissell", py::arg("wheel_blends") = true, py::arg("neutral_hypothesis") = true,
        py::arg("hysteresis") = 0.1, py::arg("reference_frames") = 0.0, R"doc(
Recognises the expression of every frame: the synthesis profiles, inverted (synthesis/README.md
section 7), as `fba recognize IN.fap --report` does with the same options. Returns a dict:
  label         per frame: 'none' or the archetype (list of str)
  top           the archetype with the highest belief, None where no profile could take part
  archetypes    the column names of beliefs: ('joy', 'sadness', 'anger', 'fear', 'disgust', 'surprise')
  beliefs       float64 (frames, 6): each archetype's best profile degree
  profile       the best candidate's name (a profile, or a wheel blend such as 'fear+sadness 0.30')
  activation    float64: the estimated activation on Whissell's scale (nan without a top)
  word          the nearest emotion word of top's category (None where there is none)
  measured, profile_size   int32: the best candidate's FAPs the frame carried / its FAPs
  neutral       float64: the neutral hypothesis' degree (nan where it was not tested)
  segments      list of dicts: first, last (frame indices), label, belief, activation, word, profile
  threshold     the belief threshold used
threshold (0..1, default 0.5), profile and word files (lists of paths), lower_lip, angles,
wheel_blends, neutral_hypothesis and hysteresis (seconds) are the CLI's options. reference_frames:
for a track from fba.analyze, the frames its neutral reference averages (1 for a frame, n for
neutral=(first, last), 0 for 'template'); the neutral hypothesis then adds that reference's noise,
as `fba recognize IN.csv` does; 0 (the default) for a track whose values are as given. A bad value raises
ValueError, a file that cannot be read OSError, a malformed file ValueError ("file:line: ...").
)doc");
}

}  // namespace fba::python
