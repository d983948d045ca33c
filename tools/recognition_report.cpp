#include "tools/recognition_report.h"
#include "tools/text_format.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "fba/fap_table.h"

namespace fba::cli {
namespace {

namespace syn = fba::synthesis;

std::string WordName(const syn::Recognizer& recognizer, int word) {
  return word < 0 ? std::string() : recognizer.words().all()[static_cast<size_t>(word)].word;
}

std::string WordActivation(const syn::Recognizer& recognizer, int word) {
  if (word < 0) return {};
  const auto& activation = recognizer.words().all()[static_cast<size_t>(word)].activation;
  return activation ? FormatPrintf("%.1f", *activation) : std::string();
}

std::string CandidateName(const syn::Recognizer& recognizer, int candidate) {
  return candidate < 0 ? std::string() : recognizer.candidates()[static_cast<size_t>(candidate)].name;
}

// Whether the neutral hypothesis was tested, the noise it assumed (the median over the profiles'
// FAPs whose noise the track showed) and how many frames it called none.
std::string NeutralHypothesisLine(const syn::TrackRecognition& recognition, const syn::Recognizer& recognizer) {
  if (!recognition.noise) return "neutral hypothesis: off (--no-neutral-hypothesis)\n";
  std::vector<double> known;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
    if (recognizer.expressive_faps().test(static_cast<size_t>(fap - 1)) && recognition.noise->known(fap))
      known.push_back(recognition.noise->stddev[static_cast<size_t>(fap - 1)]);
  size_t called_none = 0;
  for (const syn::FrameRecognition& f : recognition.frames)
    called_none += f.neutral_won();
  if (known.empty()) return "neutral hypothesis: no FAP's noise could be estimated (too few frames), not tested\n";
  std::sort(known.begin(), known.end());
  return "neutral hypothesis: noise estimated from the track on " + std::to_string(known.size()) +
         " FAPs (median " + FormatPrintf("%.2f", known[known.size() / 2]) + " FAP units); " +
         std::to_string(called_none) + " frames it explains as well as the best profile are 'none'\n";
}

}  // namespace

std::string RecognitionCsv(const FapTrack& track, const syn::TrackRecognition& recognition,
                           const syn::Recognizer& recognizer) {
  std::string csv = "frame,time,label,segment_label,top";
  for (int a = 1; a <= syn::kNumArchetypes; ++a) csv += ",belief_" + std::string(ExpressionName(a));
  csv += ",profile,activation,word,word_activation,faps_measured,profile_faps,neutral\n";
  size_t segment = 0;
  for (size_t i = 0; i < recognition.frames.size(); ++i) {
    const syn::FrameRecognition& f = recognition.frames[i];
    while (segment + 1 < recognition.segments.size() && recognition.segments[segment].last < i) ++segment;
    const int segment_label = recognition.segments.empty() ? f.label : recognition.segments[segment].label;
    const int64_t number = i < track.frames.size() ? track.frames[i].frame_number : static_cast<int64_t>(i);
    csv += std::to_string(number) + "," + FormatPrintf("%.3f", track.time_of(i)) + "," + std::string(syn::LabelName(f.label)) +
           "," + std::string(syn::LabelName(segment_label)) + "," + std::string(syn::LabelName(f.top));
    for (int a = 1; a <= syn::kNumArchetypes; ++a) csv += "," + FormatPrintf("%.4f", f.belief[static_cast<size_t>(a)]);
    csv += "," + CandidateName(recognizer, f.candidate) + "," + (f.top ? FormatPrintf("%.2f", f.activation) : std::string()) +
           "," + WordName(recognizer, f.word) + "," + WordActivation(recognizer, f.word) + "," +
           std::to_string(f.measured) + "," + std::to_string(f.profile_size) + "," +
           (f.neutral >= 0 ? FormatPrintf("%.4f", f.neutral) : std::string()) + "\n";
  }
  return csv;
}

std::string RecognitionSummary(const std::string& source, const FapTrack& track,
                               const syn::TrackRecognition& recognition, const syn::Recognizer& recognizer) {
  const syn::RecognizerOptions& options = recognizer.options();
  std::string out = "fba recognize: " + source + " (" + std::to_string(track.frames.size()) + " frames at " +
                    FormatPrintf("%g", track.fps) + " fps)\n";
  out += "threshold " + FormatPrintf("%g", recognition.threshold) + " (a frame whose best belief is below it is 'none'), " +
         std::to_string(recognizer.profiles().all().size()) + " profiles and " +
         std::to_string(recognizer.candidates().size() - recognizer.profiles().all().size()) +
         " wheel blends, activation searched " +
         FormatPrintf("%g", syn::kMinRecognisedActivation) + ".." + FormatPrintf("%g", syn::kMaxRecognisedActivation) +
         ", hysteresis " + std::to_string(syn::HysteresisFrames(options.hysteresis_seconds, track.fps)) + " frames\n";

  out += NeutralHypothesisLine(recognition, recognizer);

  const syn::LabelCounts counts = syn::CountLabels(track, recognition, recognizer);
  out += "frames per label (" + std::to_string(counts.expressive_frames) + " of " +
         std::to_string(track.frames.size()) + " frames show an expression):";
  for (int label = 1; label <= syn::kNumArchetypes + 1; ++label) {
    const int l = label % (syn::kNumArchetypes + 1);  // the archetypes, then none
    if (counts.frames[static_cast<size_t>(l)] == 0) continue;
    out += "  " + std::string(syn::LabelName(l)) + " " + std::to_string(counts.frames[static_cast<size_t>(l)]);
  }
  out += "\n";
  if (counts.expressive_frames > 0) {
    out += "majority label: " + std::string(syn::LabelName(counts.majority)) + " (" +
           std::to_string(counts.frames[static_cast<size_t>(counts.majority)]) + " of " +
           std::to_string(counts.expressive_frames) + " expressive frames)";
    // How the benchmark judges a labelled file: among the frames some profile was recognised on.
    if (counts.majority == syn::kNone && counts.recognised_majority != syn::kNone)
      out += "; among the " + std::to_string(counts.recognised_frames) +
             " recognised: " + std::string(syn::LabelName(counts.recognised_majority)) + " (" +
             std::to_string(counts.frames[static_cast<size_t>(counts.recognised_majority)]) + ")";
    out += "\n";
  } else {
    out += "majority label: none (every frame is neutral)\n";
  }

  out += "segments:\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-11s %-13s %-9s %6s %10s  %-22s %s\n", "frames", "seconds", "label", "belief",
                "activation", "word (activation)", "profile");
  out += line;
  for (const syn::RecognisedSegment& s : recognition.segments) {
    const std::string frames = std::to_string(s.first) + "-" + std::to_string(s.last);
    const std::string seconds =
        FormatPrintf("%.2f", static_cast<double>(s.first) / track.fps) + "-" +
        FormatPrintf("%.2f", static_cast<double>(s.last + 1) / track.fps);
    std::string word;
    if (s.word >= 0) word = WordName(recognizer, s.word) + " (" + WordActivation(recognizer, s.word) + ")";
    std::snprintf(line, sizeof line, "  %-11s %-13s %-9s %6.3f %10s  %-22s %s\n", frames.c_str(), seconds.c_str(),
                  std::string(syn::LabelName(s.label)).c_str(), s.belief,
                  s.label ? FormatPrintf("%.2f", s.activation).c_str() : "", word.c_str(),
                  CandidateName(recognizer, s.candidate).c_str());
    out += line;
  }
  return out;
}

}  // namespace fba::cli
