// What the analysis side sends (synthesis/send.h, the seed's Figure 1), on FAP tracks: a track that
// holds an expression between two stretches of other movement.
#include "synthesis/send.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "synthesis/synthesize.h"

namespace fba::synthesis {
namespace {

constexpr int kHeadYaw = 49;  // not in any profile: carries on as estimated

// 4 s at 25 fps: anger from 1.0 s to 3.0 s (full envelope), and a head that turns all along.
FapTrack Estimated() {
  Timeline timeline;
  Keyframe key;
  key.time = 1.0;
  key.emotion.name = "anger";
  key.onset = 0.3;
  key.apex = 1.4;
  key.offset = 0.3;
  timeline.keys.push_back(key);
  timeline.end = 4;
  SynthOptions options;
  options.seed = 5;
  auto track = SynthesizeTimeline(timeline, options);
  EXPECT_TRUE(track.ok());
  FapTrack out = std::move(track).value();
  for (size_t i = 0; i < out.frames.size(); ++i) out.frames[i].set(kHeadYaw, static_cast<int32_t>(40 * i));
  return out;
}

struct Fixture {
  ProfileSet profiles;
  WordTable words;
  Recognizer recognizer = std::move(Recognizer::Create(profiles, words, {})).value();
  FapTrack estimated = Estimated();
  TrackRecognition recognition = RecognizeTrack(estimated, recognizer);
};

const RecognisedSegment* AngerSegment(const TrackRecognition& recognition) {
  for (const RecognisedSegment& s : recognition.segments)
    if (s.label == kAnger) return &s;
  return nullptr;
}

TEST(Send, EstimatedModeSendsTheEstimateUnchanged) {
  Fixture f;
  SendOptions options;
  options.mode = SendMode::kEstimated;
  const auto sent = ComposeSentTrack(f.estimated, f.recognition, f.recognizer, options);
  ASSERT_TRUE(sent.ok()) << sent.status().message();
  EXPECT_EQ(sent->track, f.estimated);
  EXPECT_TRUE(sent->timeline.keys.empty());
}

TEST(Send, AutoSendsTheProfileWhereRecognisedAndTheEstimateElsewhere) {
  Fixture f;
  const RecognisedSegment* anger = AngerSegment(f.recognition);
  ASSERT_NE(anger, nullptr);
  const auto sent = ComposeSentTrack(f.estimated, f.recognition, f.recognizer, {});
  ASSERT_TRUE(sent.ok()) << sent.status().message();
  ASSERT_EQ(sent->track.frames.size(), f.estimated.frames.size());
  ASSERT_EQ(sent->timeline.keys.size(), 1u);
  EXPECT_EQ(sent->timeline.keys[0].emotion.name, "anger");
  EXPECT_NEAR(*sent->timeline.keys[0].emotion.activation, anger->activation, 1e-12);

  // Inside the segment, away from its edges: every anger FAP inside anger's ranges scaled to the
  // estimated activation; the head carries on as estimated.
  const Profile scaled = ScaleProfile(f.profiles.Primary(kAnger), anger->activation / ArchetypeActivation(kAnger));
  const size_t ramp_frames = 3;  // the 0.2 s cross-fade is centred on the edge: 0.1 s = 2.5 frames inside
  for (size_t i = anger->first + ramp_frames; i + ramp_frames <= anger->last; ++i) {
    const FapFrame& frame = sent->track.frames[i];
    EXPECT_DOUBLE_EQ(sent->profile_weight[i], 1.0);
    for (const FapRange& range : scaled.ranges) {
      ASSERT_TRUE(frame.has(range.fap));
      EXPECT_GE(frame.value(range.fap), std::floor(range.low)) << "frame " << i << " FAP " << range.fap;
      EXPECT_LE(frame.value(range.fap), std::ceil(range.high)) << "frame " << i << " FAP " << range.fap;
    }
    EXPECT_EQ(frame.value(kHeadYaw), f.estimated.frames[i].value(kHeadYaw));
  }
  // Outside every segment's cross-fade: the estimate, bit for bit.
  for (size_t i = 0; i + ramp_frames < anger->first; ++i) {
    EXPECT_DOUBLE_EQ(sent->profile_weight[i], 0.0);
    EXPECT_EQ(sent->track.frames[i].values, f.estimated.frames[i].values) << "frame " << i;
  }
}

TEST(Send, TheSentTrackCrossFadesThroughTheTimelineEnvelopes) {
  Fixture f;
  const auto sent = ComposeSentTrack(f.estimated, f.recognition, f.recognizer, {});
  ASSERT_TRUE(sent.ok());
  // The profile's share never steps: smoothstep's steepest slope is 1.5 per ramp (0.2 s = 5 frames).
  size_t fading = 0;
  for (size_t i = 1; i < sent->profile_weight.size(); ++i) {
    EXPECT_LE(std::abs(sent->profile_weight[i] - sent->profile_weight[i - 1]), 1.5 / 5 + 1e-9) << "frame " << i;
    fading += sent->profile_weight[i] > 0 && sent->profile_weight[i] < 1;
  }
  EXPECT_GE(fading, 4u);  // two edges, each crossed over several frames
  // Every sent value is the timeline's synthesis plus the estimate's remaining share.
  SynthOptions synth;
  synth.fps = f.estimated.fps;
  const auto profile_track = SynthesizeTimeline(sent->timeline, synth);
  ASSERT_TRUE(profile_track.ok());
  for (size_t i = 0; i < sent->track.frames.size(); ++i)
    for (const FapRange& range : f.profiles.Primary(kAnger).ranges) {
      const double w = sent->profile_weight[i];
      const double expected = profile_track->frames[i].value(range.fap) + (1 - w) * f.estimated.frames[i].value(range.fap);
      EXPECT_EQ(sent->track.frames[i].value(range.fap), static_cast<int32_t>(std::floor(expected + 0.5)))
          << "frame " << i << " FAP " << range.fap;
    }
}

TEST(Send, ProfileModeSendsOnlyTheProfiles) {
  Fixture f;
  SendOptions options;
  options.mode = SendMode::kProfile;
  const auto sent = ComposeSentTrack(f.estimated, f.recognition, f.recognizer, options);
  ASSERT_TRUE(sent.ok());
  const RecognisedSegment* anger = AngerSegment(f.recognition);
  ASSERT_NE(anger, nullptr);
  for (size_t i = 0; i < sent->track.frames.size(); ++i) {
    const FapFrame& frame = sent->track.frames[i];
    EXPECT_FALSE(frame.has(kHeadYaw));
    for (const FapRange& range : f.profiles.Primary(kAnger).ranges) EXPECT_TRUE(frame.has(range.fap));
    if (sent->profile_weight[i] == 0) {
      for (const FapRange& range : f.profiles.Primary(kAnger).ranges) EXPECT_EQ(frame.value(range.fap), 0);
    }
  }
}

TEST(Send, NothingRecognisedSendsTheEstimate) {
  Fixture f;
  RecognizerOptions strict;
  strict.threshold = 1;
  const Recognizer recognizer = std::move(Recognizer::Create(f.profiles, f.words, strict)).value();
  FapTrack turning = f.estimated;
  for (FapFrame& frame : turning.frames) frame.mask.reset(), frame.set(kHeadYaw, 100);
  const TrackRecognition recognition = RecognizeTrack(turning, recognizer);
  const auto sent = ComposeSentTrack(turning, recognition, recognizer, {});
  ASSERT_TRUE(sent.ok());
  EXPECT_EQ(sent->track, turning);
}

TEST(Send, ErrorsForMismatchedInput) {
  Fixture f;
  FapTrack shorter = f.estimated;
  shorter.frames.pop_back();
  EXPECT_FALSE(ComposeSentTrack(shorter, f.recognition, f.recognizer, {}).ok());
  SendOptions bad;
  bad.ramp_seconds = -1;
  EXPECT_FALSE(ComposeSentTrack(f.estimated, f.recognition, f.recognizer, bad).ok());
  EXPECT_EQ(ParseSendMode("auto"), SendMode::kAuto);
  EXPECT_EQ(ParseSendMode("profile"), SendMode::kProfile);
  EXPECT_EQ(ParseSendMode("estimated"), SendMode::kEstimated);
  EXPECT_FALSE(ParseSendMode("both").has_value());
  EXPECT_EQ(SendModeName(SendMode::kEstimated), "estimated");
}

TEST(Send, SegmentsBecomeKeyframesWithCentredRamps) {
  Fixture f;
  TrackRecognition recognition = f.recognition;
  recognition.segments = {{0, 24, kNone}, {25, 74, kJoy, 0, 1.0, 5.0, -1}, {75, 99, kNone}};
  recognition.segments[1].candidate = 0;  // joy's default profile
  const Timeline timeline = SegmentsToTimeline(recognition, 100, f.recognizer, 0.2);
  ASSERT_EQ(timeline.keys.size(), 1u);
  const Keyframe& key = timeline.keys[0];
  EXPECT_EQ(key.emotion.name, "joy");
  EXPECT_DOUBLE_EQ(*key.emotion.activation, 5.0);
  EXPECT_NEAR(key.time, 0.9, 1e-12);   // frame 25 = 1.0 s, ramp centred there
  EXPECT_NEAR(key.onset, 0.2, 1e-12);
  EXPECT_NEAR(key.time + key.onset + *key.apex, 2.9, 1e-12);  // frame 75 = 3.0 s, minus half the ramp
  EXPECT_NEAR(*key.offset, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(*timeline.end, 4.0);
}

}  // namespace
}  // namespace fba::synthesis
