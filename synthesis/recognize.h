// Recognition: the profiles of the synthesis layer, inverted (paper Figure 1, spec analysis.md §4).
// Given the FAPs of a frame (estimated from a real face, or read from a .fap file), every profile
// of every archetype is matched as a fuzzy set, and the frame gets a belief per archetype, the best
// profile, an activation estimate on Whissell's scale and the nearest emotion word of that
// category, or "none".
//
//   fba::synthesis::ProfileSet profiles;               // the same profiles synthesis animates
//   fba::synthesis::WordTable words;
//   auto recognizer = fba::synthesis::Recognizer::Create(profiles, words, {});
//   auto result = fba::synthesis::RecognizeTrack(track, *recognizer);
//
// The method (synthesis/README.md §7 gives the reasons and the measured tables):
//  * Each range [l, h] of a profile is a fuzzy set: 1 on [l, h], falling linearly to 0 a further
//    half-length beyond each end (the trapezoid of analysis.md §4).
//  * A profile's degree is the product of its FAPs' memberships (product t-norm). FAPs the frame
//    does not carry are left out of the product, never counted as 0; the result says how many of
//    the profile's FAPs were measured.
//  * Intermediate emotions are the archetype's profiles scaled by a / a_profile (paper §4.1), so
//    each profile is matched at the activation a in [1, 7] that maximises its degree (an exact
//    1-D search, see ProfileMatch); an archetype's belief is the best degree of its profiles.
//  * Emotions between two neighbouring archetypes of the wheel are the synthesis layer's blends of
//    their profiles (synthesis.md §3); with `wheel_blends`, blends at secondary weights 0.1..0.9
//    take part too, each labelled with its larger share's archetype.
//  * "none" when the best belief is below the threshold, or when no profile had at least half of
//    its FAPs measured (such profiles take no part).
//  * The neutral face as a competing hypothesis, where the measurement noise is known (FapNoise;
//    RecognizeTrack estimates it from the track): profiled as Table 3 profiles are, mean ± one
//    standard deviation — every FAP in [-s, s] with the same trapezoid — and matched on the best
//    profile's own measured FAPs. A frame the neutral face explains at least as well as the best
//    profile is "none": noise alone would show it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fba/fap_track.h"
#include "fba/status.h"
#include "synthesis/archetype_data.h"
#include "synthesis/emotion_resolve.h"
#include "synthesis/emotion_words.h"
#include "synthesis/profile.h"

namespace fba::synthesis {

// The activation range searched (Whissell's scale runs about 1..7; analysis.md §4).
inline constexpr double kMinRecognisedActivation = 1.0;
inline constexpr double kMaxRecognisedActivation = 7.0;

// The default belief threshold below which a frame is "none". Chosen by the rule of
// synthesis/README.md §7 from the calibration table that `fba bench --recognition` measures
// (tools/data/recognition_threshold.csv); tests/bench checks that the rule still picks it.
inline constexpr double kDefaultRecognitionThreshold = 0.5;

// The trapezoid: 1 on [low, high], linear to 0 at low - L/2 and high + L/2 (L = high - low,
// at least 1 FAP unit so that a one-value range still has a slope).
double RangeMembership(const FapRange& range, double value);

// The outer-lip FAPs 51..60 are the inner-lip FAPs 4..13 moved at the outer contour. Table 3's
// lip statistics were measured at outer-lip points (Table 2: f3 = s(9.3, 8.1), f4 = s(9.3, 8.2),
// f14 = s(8.4, 8.3); 8.x is the outer contour), so where a profile's lip FAP is missing, its
// counterpart stands in: 4 <-> 51, 5 <-> 52, ..., 13 <-> 60. 0 for FAPs without a counterpart.
int LipCounterpart(int fap);

struct RecognizerOptions {
  double threshold = kDefaultRecognitionThreshold;  // [0, 1]
  // A profile takes part only when at least this share of its FAPs was measured.
  double min_measured_fraction = 0.5;
  bool lip_stand_ins = true;  // LipCounterpart for missing lip FAPs
  AngleSet angles = AngleSet::kWhissell;  // word categories and wheel neighbours (emotion_resolve.h)
  bool wheel_blends = true;               // match the blends of neighbouring archetypes too
  // Segments: a new label must hold this long before it starts a segment (at least 2 frames),
  // so one noisy frame never splits a segment.
  double hysteresis_seconds = 0.1;
  // The neutral hypothesis: RecognizeTrack estimates each FAP's noise from the track and a frame
  // the neutral face explains as well as the best profile is "none". Off: belief and threshold only.
  bool neutral_hypothesis = true;
};

// Per FAP, the standard deviation of its measurement noise in FAP units; negative where unknown.
struct FapNoise {
  std::array<double, kNumFaps> stddev;  // [fap - 1]
  FapNoise() { stddev.fill(-1); }
  bool known(int fap) const { return fap >= 1 && fap <= kNumFaps && stddev[static_cast<size_t>(fap - 1)] >= 0; }
};

// The pairs of consecutive frames a FAP needs before its noise is estimated.
inline constexpr size_t kMinNoisePairs = 8;

// Each FAP's measurement noise, from the track itself: noise independent from frame to frame
// doubles its variance in a frame-to-frame difference, while a face moves little in 1/25 s, so
// s = 1.4826 median |v[i] - v[i-1]| / sqrt(2) over the consecutive frames that both carry the FAP
// (the median of absolute deviations, robust to the few frames of fast movement; needs
// kMinNoisePairs). reference_frames: when the values are differences from a neutral reference
// measured on that many frames with the same noise (the analysis' neutral: 1), that reference's
// error is in every frame alike, so no difference shows it: its variance s^2 / n is added.
// 0: the values are as given (a .fap file).
FapNoise EstimateFapNoise(const FapTrack& track, double reference_frames = 0);

// How one profile matches one frame.
struct ProfileMatch {
  double degree = 0;      // product of the memberships at `activation`
  double activation = 0;  // the activation whose scaled profile fits best (0 when nothing was measured)
  int measured = 0;       // how many of the profile's FAPs the frame carried (stand-ins included)
  int size = 0;           // how many FAPs the profile has
};

inline constexpr int kNone = 0;  // the label of a frame no profile matches

// What the recognizer matches: every profile of the set (candidates 0..N-1 are ProfileSet::all()
// in order), then the wheel blends.
struct Candidate {
  std::string name;       // the profile's name, or "fear+sadness 0.30" for a blend
  int archetype = 0;      // the label it gives: its archetype, or the larger share's
  int profile = -1;       // index into ProfileSet::all(); -1 for a blend
  double activation = 0;  // the activation its ranges stand for (1 for a blend: ranges per unit)
  // A blend: its two archetypes (below and above on the wheel), the share of the second, and the
  // wheel angle that resolves to it (ResolveEmotion with that angle gives the same ranges).
  int primary = 0, secondary = 0;
  double secondary_weight = 0, angle = 0;
};

struct FrameRecognition {
  std::array<double, kNumArchetypes + 1> belief{};  // [1..6]: best degree of the archetype's profiles
  int top = 0;        // the archetype with the highest belief (0: no profile could take part)
  int label = kNone;  // top if it passes the threshold, else kNone
  int candidate = -1;  // index into Recognizer::candidates() of top's best match; -1 if none
  double activation = 0;
  int measured = 0, profile_size = 0;  // of that candidate
  int word = -1;                       // index into WordTable::all(): nearest word of top's category
  // The neutral hypothesis' degree on the best candidate's measured FAPs whose noise is known
  // (-1: not tested). label is kNone when it reaches top's belief.
  double neutral = -1;

  // Whether the neutral hypothesis called the frame "none": it explains the frame at least as
  // well as top's best profile (then none at every threshold).
  bool neutral_won() const { return top != 0 && neutral >= belief[static_cast<size_t>(top)]; }
};

// A run of frames with one label, after hysteresis.
struct RecognisedSegment {
  size_t first = 0, last = 0;  // frame indices, inclusive
  int label = kNone;
  int candidate = -1;      // the candidate most frames of the segment matched best (-1 for none)
  double belief = 0;       // mean belief of the label (for none: of the top archetype)
  double activation = 0;   // median activation of the frames carrying the label (0 for none)
  int word = -1;           // nearest word of the category at that activation
};

struct TrackRecognition {
  double fps = 25;
  double threshold = 0;
  std::optional<FapNoise> noise;  // what the neutral hypothesis used (none: not tested)
  std::vector<FrameRecognition> frames;
  std::vector<RecognisedSegment> segments;
};

class Recognizer {
 public:
  // Errors: a threshold outside [0, 1], a measured fraction outside (0, 1], a negative hysteresis.
  static Result<Recognizer> Create(const ProfileSet& profiles, const WordTable& words,
                                   const RecognizerOptions& options = {});

  // One frame: low-level values where the mask is set (FAPs 1 and 2 are ignored). With `noise`,
  // the neutral hypothesis is tested too (whatever options().neutral_hypothesis says).
  FrameRecognition Recognize(const FapFrame& frame, const FapNoise* noise = nullptr) const;
  // One candidate against one frame (for tests and the report).
  ProfileMatch Match(size_t candidate, const FapFrame& frame) const;

  const std::vector<Candidate>& candidates() const { return candidates_; }
  const ProfileSet& profiles() const { return profiles_; }
  const WordTable& words() const { return words_; }
  const RecognizerOptions& options() const { return options_; }

  // The nearest word by activation among the words of an archetype's category (-1 if none).
  int NearestWord(int archetype, double activation) const;
  // Every FAP some profile holds, and the lip counterparts that may stand in for them.
  const FapMask& expressive_faps() const { return expressive_faps_; }

 private:
  struct CompiledRange {
    int fap = 0, stand_in = 0;
    double low = 0, high = 0, ramp = 0;  // ramp: the width of each sloping side
    double centre = 0, inv_length_sq = 0;
  };
  struct CompiledProfile {
    int archetype = 0;
    double activation = 0;
    std::vector<CompiledRange> ranges;
  };
  Recognizer(const ProfileSet& profiles, const WordTable& words, const RecognizerOptions& options);
  ProfileMatch MatchCompiled(const CompiledProfile& profile, const FapFrame& frame) const;
  static double NeutralDegree(const CompiledProfile& profile, const FapFrame& frame, const FapNoise& noise);

  ProfileSet profiles_;
  WordTable words_;
  RecognizerOptions options_;
  void Compile(const Profile& profile, Candidate candidate);
  bool Better(const ProfileMatch& a, size_t a_index, const ProfileMatch& b, size_t b_index) const;

  std::vector<Candidate> candidates_;
  std::vector<CompiledProfile> compiled_;  // one per candidate
  FapMask expressive_faps_;
  // Per archetype: (activation, word index) ascending.
  std::array<std::vector<std::pair<double, int>>, kNumArchetypes + 1> category_words_;
};

// Every frame, then the segments (hysteresis from the recognizer's options). With
// options().neutral_hypothesis, the neutral hypothesis uses `noise`, or without one
// EstimateFapNoise(track); otherwise it is not tested, whatever `noise` says.
TrackRecognition RecognizeTrack(const FapTrack& track, const Recognizer& recognizer, const FapNoise* noise = nullptr);

// Groups per-frame labels into segments: a label different from the current segment's starts a
// new segment only once it has held min_frames frames in a row; shorter runs stay in the
// segment around them (a short run at the very start joins the segment after it).
std::vector<RecognisedSegment> SegmentLabels(const std::vector<FrameRecognition>& frames, int min_frames,
                                             const Recognizer& recognizer);

// The hysteresis in frames at a frame rate: max(2, ceil(seconds * fps)).
int HysteresisFrames(double seconds, double fps);

// A frame is neutral when none of the FAPs the profiles hold (nor a lip counterpart standing in
// for one) is away from 0: no expression is shown, whatever the head or the eyeballs do.
bool IsNeutralFrame(const FapFrame& frame, const Recognizer& recognizer);

// Per-frame labels counted over the frames that are not neutral. majority: the most frequent
// label there, "none" included (ties: the lower label); kNone with 0 frames when every frame is
// neutral. recognised_majority: the most frequent archetype among the frames that got one (how
// `fba bench --recognition` judges the labelled real tracks); kNone when none did.
struct LabelCounts {
  std::array<size_t, kNumArchetypes + 1> frames{};  // [0] none, [1..6] the archetypes
  size_t expressive_frames = 0;
  int majority = kNone;
  size_t recognised_frames = 0;  // expressive frames with an archetype's label
  int recognised_majority = kNone;
};
LabelCounts CountLabels(const FapTrack& track, const TrackRecognition& recognition, const Recognizer& recognizer);

// "none", or the archetype's name.
std::string_view LabelName(int label);

}  // namespace fba::synthesis
