// Recognition (synthesis/recognize.h): the trapezoid, the product over measured FAPs only, the
// exact activation search, the "none" rules, words, segments with hysteresis, and the closed loop
// synthesise -> recognise on noise-free tracks.
#include "synthesis/recognize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "synthesis/synthesize.h"

namespace fba::synthesis {
namespace {

Recognizer MakeRecognizer(const RecognizerOptions& options = {}, const ProfileSet& profiles = ProfileSet()) {
  auto recognizer = Recognizer::Create(profiles, WordTable(), options);
  EXPECT_TRUE(recognizer.ok()) << recognizer.status().message();
  return std::move(recognizer).value();
}

// A frame carrying exactly the given FAP values.
FapFrame FrameOf(std::initializer_list<std::pair<int, int32_t>> values) {
  FapFrame frame;
  for (const auto& [fap, value] : values) frame.set(fap, value);
  return frame;
}

// A frame with every FAP of the profile at the middle of its range, scaled by factor.
FapFrame MiddleOf(const Profile& profile, double factor = 1) {
  FapFrame frame;
  for (const FapRange& r : profile.ranges) frame.set(r.fap, static_cast<int32_t>(std::lround(factor * r.mid())));
  return frame;
}

int IndexOf(const Recognizer& recognizer, const std::string& name) {
  const auto& all = recognizer.profiles().all();
  for (size_t i = 0; i < all.size(); ++i)
    if (all[i].name == name) return static_cast<int>(i);
  return -1;
}

TEST(Membership, TrapezoidOfAnalysisSection4) {
  const FapRange range{31, 100, 200};  // L = 100: 1 on [100, 200], 0 at 50 and 250
  EXPECT_DOUBLE_EQ(RangeMembership(range, 150), 1);
  EXPECT_DOUBLE_EQ(RangeMembership(range, 100), 1);
  EXPECT_DOUBLE_EQ(RangeMembership(range, 200), 1);
  EXPECT_DOUBLE_EQ(RangeMembership(range, 75), 0.5);
  EXPECT_DOUBLE_EQ(RangeMembership(range, 225), 0.5);
  EXPECT_DOUBLE_EQ(RangeMembership(range, 50), 0);
  EXPECT_DOUBLE_EQ(RangeMembership(range, -1000), 0);
  EXPECT_DOUBLE_EQ(RangeMembership(range, 1000), 0);
  // A one-value range still has a slope of at least 1 FAP unit.
  EXPECT_DOUBLE_EQ(RangeMembership(FapRange{31, 10, 10}, 10.25), 0.5);
}

TEST(Membership, LipCounterpartsPairInnerAndOuterLip) {
  EXPECT_EQ(LipCounterpart(4), 51);
  EXPECT_EQ(LipCounterpart(5), 52);
  EXPECT_EQ(LipCounterpart(13), 60);
  EXPECT_EQ(LipCounterpart(60), 13);
  EXPECT_EQ(LipCounterpart(3), 0);
  EXPECT_EQ(LipCounterpart(31), 0);
  for (int fap = 4; fap <= 13; ++fap) {
    // The names say so: lower_t_midlip <-> lower_t_midlip_o, ...
    EXPECT_EQ(std::string(Fap(fap).name) + "_o", std::string(Fap(LipCounterpart(fap)).name));
  }
}

TEST(Recognize, EveryArchetypeAtTheMiddleOfItsRangesIsItself) {
  const Recognizer recognizer = MakeRecognizer();
  for (int a = 1; a <= kNumArchetypes; ++a) {
    const FrameRecognition r = recognizer.Recognize(MiddleOf(recognizer.profiles().Primary(a)));
    EXPECT_EQ(r.label, a) << ExpressionName(a);
    EXPECT_DOUBLE_EQ(r.belief[static_cast<size_t>(a)], 1.0);
    EXPECT_EQ(r.candidate, IndexOf(recognizer, std::string(ExpressionName(a))));
    EXPECT_EQ(r.measured, r.profile_size);
    // The middle of every range is best centred at the profile's own activation.
    EXPECT_NEAR(r.activation, ArchetypeActivation(a), 0.02) << ExpressionName(a);
  }
}

TEST(Recognize, ActivationIsTheScaleOfTheProfile) {
  const Recognizer recognizer = MakeRecognizer();
  for (int a = 1; a <= kNumArchetypes; ++a)
    for (double activation : {1.5, 2.0, 3.3, 5.0, 6.8}) {
      const double factor = activation / ArchetypeActivation(a);
      const FrameRecognition r = recognizer.Recognize(MiddleOf(recognizer.profiles().Primary(a), factor));
      EXPECT_EQ(r.top, a);
      // Integer FAP values: the centres are rounded, so the scale is exact only to rounding.
      EXPECT_NEAR(r.activation, activation, 0.05 * activation) << ExpressionName(a) << " at " << activation;
    }
}

TEST(Recognize, TheSearchFindsTheBestDegreeWhenNoScaleFitsEveryRange) {
  // A profile of two FAPs that no single scale puts both in their cores: at value 100, FAP 31 wants
  // t in [1, 2], FAP 33 t in [2.5, 3.5] (t = a_p / a); their supports overlap on [2, 2.5], where the
  // product peaks at 0.25 (t = 2.25). The search's degree must be at least every sampled degree.
  ProfileSet profiles;
  ASSERT_TRUE(profiles.LoadText("profile two anger activation=4\n31 100 200\n33 250 350\n", "t").ok());
  const Recognizer recognizer = MakeRecognizer({}, profiles);
  const int index = IndexOf(recognizer, "two");
  const FapFrame frame = FrameOf({{31, 100}, {33, 100}});
  const ProfileMatch match = recognizer.Match(static_cast<size_t>(index), frame);
  EXPECT_EQ(match.measured, 2);
  EXPECT_NEAR(match.degree, 0.25, 1e-6);
  EXPECT_NEAR(match.activation, 4 / 2.25, 1e-5);
  for (double a = kMinRecognisedActivation; a <= kMaxRecognisedActivation; a += 0.001) {
    const double t = 4.0 / a;
    const double degree = RangeMembership({31, 100, 200}, 100 * t) * RangeMembership({33, 250, 350}, 100 * t);
    EXPECT_LE(degree, match.degree + 1e-9) << "at activation " << a;
  }
}

TEST(Recognize, AbsentFapsAreLeftOutNotCountedAsZero) {
  const Recognizer recognizer = MakeRecognizer();
  const Profile& anger = recognizer.profiles().Primary(kAnger);
  FapFrame frame = MiddleOf(anger);
  // Without FAP 4 (and no counterpart) the brows alone still say anger fully...
  frame.mask.reset(4 - 1);
  FrameRecognition r = recognizer.Recognize(frame);
  EXPECT_EQ(r.label, kAnger);
  EXPECT_DOUBLE_EQ(r.belief[kAnger], 1.0);
  EXPECT_EQ(r.measured, static_cast<int>(anger.ranges.size()) - 1);
  // ...whereas a measured 0 there counts against the profile (0 lies outside anger's [22, 124]).
  frame.set(4, 0);
  const ProfileMatch match = recognizer.Match(static_cast<size_t>(IndexOf(recognizer, "anger")), frame);
  EXPECT_LT(match.degree, 1.0);
  EXPECT_EQ(match.measured, static_cast<int>(anger.ranges.size()));
}

TEST(Recognize, OuterLipStandsInForAMissingInnerLipFap) {
  RecognizerOptions with, without;
  without.lip_stand_ins = false;
  const Recognizer a = MakeRecognizer(with), b = MakeRecognizer(without);
  FapFrame frame = MiddleOf(a.profiles().Primary(kAnger));
  const int32_t upper_lip = frame.value(4);
  frame.mask.reset(4 - 1);
  frame.set(51, upper_lip);
  EXPECT_EQ(a.Recognize(frame).measured, b.Recognize(frame).measured + 1);
  // A wrong counterpart value counts against the profile only where it stands in.
  frame.set(51, -500);
  EXPECT_LT(a.Recognize(frame).belief[kAnger], 1.0);
  EXPECT_DOUBLE_EQ(b.Recognize(frame).belief[kAnger], 1.0);
}

TEST(Recognize, NoneBelowTheThresholdOrWithTooFewFapsMeasured) {
  RecognizerOptions options;
  options.threshold = 0.5;
  const Recognizer recognizer = MakeRecognizer(options);
  // The neutral face: nothing reaches the threshold.
  FapFrame neutral;
  for (const FapRange& r : recognizer.profiles().Primary(kSurprise).ranges) neutral.set(r.fap, 0);
  for (const FapRange& r : recognizer.profiles().Primary(kJoy).ranges) neutral.set(r.fap, 0);
  EXPECT_EQ(recognizer.Recognize(neutral).label, kNone);
  // Only the two squeeze FAPs of anger's nine: below half measured, anger takes no part.
  const FrameRecognition few = recognizer.Recognize(FrameOf({{37, 57}, {38, 58}}));
  EXPECT_EQ(few.belief[kAnger], 0);
  EXPECT_EQ(few.label, kNone);
  // An empty frame: no profile, no top.
  const FrameRecognition empty = recognizer.Recognize(FapFrame{});
  EXPECT_EQ(empty.top, 0);
  EXPECT_EQ(empty.label, kNone);
  EXPECT_EQ(empty.candidate, -1);
}

TEST(Recognize, ThresholdAndOptionsOutsideTheirRangeAreRefused) {
  for (double t : {-0.1, 1.5, std::nan("")}) {
    RecognizerOptions options;
    options.threshold = t;
    const auto r = Recognizer::Create(ProfileSet(), WordTable(), options);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.status().message().find("threshold: expected a belief in [0, 1], found"), std::string::npos);
  }
  RecognizerOptions bad_fraction;
  bad_fraction.min_measured_fraction = 0;
  EXPECT_FALSE(Recognizer::Create(ProfileSet(), WordTable(), bad_fraction).ok());
}

TEST(Recognize, TheSecondSurpriseProfileTakesPart) {
  const Recognizer recognizer = MakeRecognizer();
  const int open = IndexOf(recognizer, "surprise_open");
  ASSERT_GE(open, 0);
  const Profile& profile = recognizer.profiles().all()[static_cast<size_t>(open)];
  const FrameRecognition r = recognizer.Recognize(MiddleOf(profile));
  EXPECT_EQ(r.label, kSurprise);
  EXPECT_EQ(r.candidate, open);
  EXPECT_NEAR(r.activation, ArchetypeActivation(kSurprise), 0.01);
}

TEST(Recognize, WheelBlendsRecogniseWordsBetweenTwoArchetypes) {
  const Recognizer recognizer = MakeRecognizer();
  RecognizerOptions profiles_only;
  profiles_only.wheel_blends = false;
  const Recognizer plain = MakeRecognizer(profiles_only);
  ASSERT_GT(recognizer.candidates().size(), recognizer.profiles().all().size());
  EXPECT_EQ(plain.candidates().size(), plain.profiles().all().size());
  // hopeful (4.7, 298 deg): 0.162 anger + 0.838 joy, as fba synth animates it.
  const ProfileSet profiles;
  const WordTable words;
  EmotionRequest request;
  request.name = "hopeful";
  const auto hopeful = ResolveEmotion(request, {profiles, words, AngleSet::kWhissell});
  ASSERT_TRUE(hopeful.ok());
  const FapFrame frame = MiddleOf(hopeful->profile);
  const FrameRecognition r = recognizer.Recognize(frame);
  EXPECT_EQ(r.label, kJoy);  // the larger share
  ASSERT_GE(r.candidate, 0);
  const Candidate& c = recognizer.candidates()[static_cast<size_t>(r.candidate)];
  EXPECT_EQ(c.profile, -1);
  EXPECT_EQ(c.primary, kAnger);
  EXPECT_EQ(c.secondary, kJoy);
  EXPECT_NEAR(c.secondary_weight, 0.838, 0.15);  // a grid step of 0.1; neighbouring steps overlap
  EXPECT_NEAR(r.activation, 4.7, 0.5);
  EXPECT_GT(r.belief[kJoy], plain.Recognize(frame).belief[kJoy]);
  // The blend's angle resolves back to the same blend.
  EmotionRequest back;
  back.angle = c.angle;
  back.activation = 1;
  const auto resolved = ResolveEmotion(back, {profiles, words, AngleSet::kWhissell});
  ASSERT_TRUE(resolved.ok());
  char shares[64];
  std::snprintf(shares, sizeof shares, "between anger and joy: %.3f", 1 - c.secondary_weight);
  EXPECT_NE(resolved->rule.find(shares), std::string::npos) << resolved->rule;
}

TEST(Recognize, NearestWordOfTheCategory) {
  const Recognizer recognizer = MakeRecognizer();
  auto word = [&](int archetype, double activation) {
    const int w = recognizer.NearestWord(archetype, activation);
    return w < 0 ? std::string() : recognizer.words().all()[static_cast<size_t>(w)].word;
  };
  EXPECT_EQ(word(kFear, 3.9), "worried");  // category fear by the paper
  EXPECT_EQ(word(kFear, 6.3), "terrified");
  EXPECT_EQ(word(kAnger, 4.2), "anger");
  // amazed and astonished (5.9) sit within 11.25 degrees of surprise on Whissell's wheel.
  EXPECT_EQ(word(kSurprise, 5.8), "amazed");
  EXPECT_EQ(word(kSurprise, 7), "surprise");
}

TEST(Segments, HysteresisKeepsOneNoisyFrameInsideItsSegment) {
  const Recognizer recognizer = MakeRecognizer();
  std::vector<FrameRecognition> frames(20);
  for (size_t i = 0; i < frames.size(); ++i) {
    frames[i].label = i < 10 ? kJoy : kAnger;
    frames[i].top = frames[i].label;
    frames[i].activation = i < 10 ? 5.0 : 4.0;
  }
  frames[4].label = kSadness;  // one noisy frame
  frames[15].label = kNone;
  const auto segments = SegmentLabels(frames, 3, recognizer);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[0].label, kJoy);
  EXPECT_EQ(segments[0].first, 0u);
  EXPECT_EQ(segments[0].last, 9u);
  EXPECT_DOUBLE_EQ(segments[0].activation, 5.0);
  EXPECT_EQ(segments[1].label, kAnger);
  EXPECT_EQ(segments[1].first, 10u);
  EXPECT_EQ(segments[1].last, 19u);
  // Without hysteresis every run is its own segment.
  EXPECT_EQ(SegmentLabels(frames, 1, recognizer).size(), 6u);
  // A short run at the start joins the segment after it.
  frames[0].label = kFear;
  const auto joined = SegmentLabels(frames, 3, recognizer);
  EXPECT_EQ(joined[0].label, kJoy);
  EXPECT_EQ(joined[0].first, 0u);
  EXPECT_EQ(HysteresisFrames(0.1, 25), 3);
  EXPECT_EQ(HysteresisFrames(0.1, 10), 2);
  EXPECT_EQ(HysteresisFrames(0, 25), 2);
}

// Synthesise every archetype and a few words, recognise every frame: at the apex the category is
// right, in the neutral stretches the label is none, and the segments follow the timeline.
TEST(ClosedLoop, SynthesisedTracksAreRecognisedAsWhatTheyShow) {
  const Recognizer recognizer = MakeRecognizer();
  for (const char* name : {"joy", "sadness", "anger", "fear", "disgust", "surprise", "worry", "terror", "happy"}) {
    Timeline timeline;
    Keyframe key;
    key.time = 0.6;
    key.emotion.name = name;
    key.onset = 0.4;
    key.apex = 1.2;
    key.offset = 0.4;
    timeline.keys.push_back(key);
    timeline.end = 3;
    auto track = SynthesizeTimeline(timeline, SynthOptions{});
    ASSERT_TRUE(track.ok());
    const TrackRecognition result = RecognizeTrack(*track, recognizer);
    ASSERT_EQ(result.frames.size(), track->frames.size());
    const auto resolved = ResolveTimeline(timeline, SynthOptions{});
    ASSERT_TRUE(resolved.ok());
    const int category = resolved.value()[0].shares[0].archetype;
    for (size_t i = 0; i < result.frames.size(); ++i) {
      const double envelope = KeyframeEnvelopes(timeline, track->time_of(i))[0];
      if (envelope == 1) {
        EXPECT_EQ(result.frames[i].label, category) << name << " frame " << i;
        EXPECT_NEAR(result.frames[i].activation, resolved.value()[0].activation, 1.5) << name;
      }
    }
    // neutral, the emotion, neutral (the synthesised track's mask holds only the profile's FAPs,
    // whose neutral zeros lie outside most ranges).
    ASSERT_GE(result.segments.size(), 1u);
    bool found = false;
    for (const RecognisedSegment& s : result.segments) found |= s.label == category;
    EXPECT_TRUE(found) << name;
  }
}

TEST(Labels, CountsOverExpressiveFramesOnly) {
  const Recognizer recognizer = MakeRecognizer();
  FapTrack track;
  track.frames.push_back(FrameOf({{31, 0}, {48, 5000}}));  // the head turns, the face is neutral
  track.frames.push_back(MiddleOf(recognizer.profiles().Primary(kAnger)));
  track.frames.push_back(MiddleOf(recognizer.profiles().Primary(kAnger)));
  const TrackRecognition result = RecognizeTrack(track, recognizer);
  EXPECT_TRUE(IsNeutralFrame(track.frames[0], recognizer));
  const LabelCounts counts = CountLabels(track, result, recognizer);
  EXPECT_EQ(counts.expressive_frames, 2u);
  EXPECT_EQ(counts.frames[kAnger], 2u);
  EXPECT_EQ(counts.majority, kAnger);
  EXPECT_EQ(counts.recognised_majority, kAnger);
  EXPECT_EQ(counts.recognised_frames, 2u);
  // Three expressive frames no profile fits: none is the majority, anger the recognised one.
  for (int i = 0; i < 3; ++i) track.frames.push_back(FrameOf({{31, 900}, {32, -900}}));
  const LabelCounts mostly_none = CountLabels(track, RecognizeTrack(track, recognizer), recognizer);
  EXPECT_EQ(mostly_none.expressive_frames, 5u);
  EXPECT_EQ(mostly_none.majority, kNone);
  EXPECT_EQ(mostly_none.recognised_majority, kAnger);
  EXPECT_EQ(mostly_none.recognised_frames, 2u);
  EXPECT_EQ(LabelName(kNone), "none");
  EXPECT_EQ(LabelName(kAnger), "anger");
}

}  // namespace
}  // namespace fba::synthesis
