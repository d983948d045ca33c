// The timeline text format: parsing, errors with file:line, limits, the example file.
#include "synthesis/timeline.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "synthesis/synthesize.h"
#include "test_support.h"

namespace fba::synthesis {
namespace {

TEST(Timeline, ParsesKeyframesAndOptions) {
  const auto timeline = ParseTimeline(
      "# comment\r\n"
      "0    joy intensity=0.8 onset=0.4\r\n"
      "1.5  worry   # trailing comment\n"
      "3    angle=100 activation=4.5\n"
      "4.5  disdain activation=4 apex=1 offset=0.25\n"
      "end 7\n",
      "t.timeline");
  ASSERT_TRUE(timeline.ok()) << timeline.status().message();
  ASSERT_EQ(timeline->keys.size(), 4u);
  EXPECT_EQ(timeline->keys[0].emotion.name, "joy");
  EXPECT_DOUBLE_EQ(timeline->keys[0].intensity, 0.8);
  EXPECT_DOUBLE_EQ(timeline->keys[0].onset, 0.4);
  EXPECT_DOUBLE_EQ(timeline->keys[1].onset, kDefaultOnsetSeconds);
  EXPECT_FALSE(timeline->keys[1].apex.has_value());
  EXPECT_TRUE(timeline->keys[2].emotion.name.empty());
  EXPECT_DOUBLE_EQ(timeline->keys[2].emotion.angle.value(), 100);
  EXPECT_DOUBLE_EQ(timeline->keys[3].apex.value(), 1);
  EXPECT_DOUBLE_EQ(timeline->keys[3].offset.value(), 0.25);
  EXPECT_EQ(timeline->keys[3].line, 5);
  EXPECT_DOUBLE_EQ(timeline->end.value(), 7);
}

TEST(Timeline, FormatRoundTrips) {
  const Timeline original = DefaultMixedTimeline();
  const auto reparsed = ParseTimeline(FormatTimeline(original), "formatted");
  ASSERT_TRUE(reparsed.ok()) << reparsed.status().message();
  EXPECT_EQ(FormatTimeline(*reparsed), FormatTimeline(original));
}

TEST(Timeline, ExampleFileIsTheBuiltInMixedTimeline) {
  std::ifstream in(testing::SourceDir() / "synthesis/examples/mixed.timeline");
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const auto parsed = ParseTimeline(text.str(), "mixed.timeline");
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  EXPECT_EQ(FormatTimeline(*parsed), FormatTimeline(DefaultMixedTimeline()));
  EXPECT_DOUBLE_EQ(TimelineDuration(*parsed), 8.0);
}

TEST(Timeline, EveryExampleSynthesizes) {
  for (const auto& entry : std::filesystem::directory_iterator(testing::SourceDir() / "synthesis/examples")) {
    if (entry.path().extension() != ".timeline") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const auto parsed = ParseTimeline(text.str(), entry.path().filename().string());
    ASSERT_TRUE(parsed.ok()) << parsed.status().message();
    const auto track = SynthesizeTimeline(*parsed, SynthOptions{});
    ASSERT_TRUE(track.ok()) << track.status().message();
    EXPECT_GT(track->frames.size(), 25u) << entry.path();
  }
}

TEST(Timeline, ErrorsNameFileAndLine) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"0 joy\nfoo bar\n", "x.timeline:2: expected 'TIME EMOTION"},
      {"0 joy\n1 anger speed=3\n", "x.timeline:2: unknown option 'speed'"},
      {"2 joy\n1 anger\n", "x.timeline:2: time 1 is before the previous keyframe's 2"},
      {"0 joy onset=-1\n", "x.timeline:1: onset '-1' is not a number of seconds"},
      {"0 joy intensity=2\n", "x.timeline:1: intensity must be in [0, 1]"},
      {"0 angle=100\n", "x.timeline:1: angle= needs activation="},
      {"0 joy angle=10\n", "x.timeline:1: give either an emotion name or angle="},
      {"0 joy activation=abc\n", "x.timeline:1: activation 'abc' is not a number"},
      {"0 joy offset=1\n", "x.timeline:1: offset= needs apex="},
      {"0\n", "x.timeline:1: keyframe without an emotion"},
      {"0 joy\nend 1\nend 2\n", "x.timeline:3: 'end' given twice"},
      {"700 joy\n", "x.timeline:1: time '700' is not a number of seconds in [0, 600]"},
      {"0 jo$y\n", "x.timeline:1: 'jo$y' is not an emotion name"},
      {"0 joy\x01\n", "x.timeline:1: control character"},
      {"# nothing\n", "x.timeline: no keyframes"},
      {"5 joy\nend 4\n", "x.timeline: 'end' 4 is not after the last keyframe (5)"},
  };
  for (const Case& c : cases) {
    const auto parsed = ParseTimeline(c.text, "x.timeline");
    ASSERT_FALSE(parsed.ok()) << c.text;
    EXPECT_EQ(parsed.status().message().rfind(c.expected, 0), 0u) << parsed.status().message();
    EXPECT_EQ(parsed.status().message().find('\n'), std::string::npos);
  }
}

TEST(Timeline, UnknownEmotionIsReportedAtItsLine) {
  const auto parsed = ParseTimeline("0 joy\n1.0 terrrified\n", "y.timeline");
  ASSERT_TRUE(parsed.ok());
  const auto track = SynthesizeTimeline(*parsed, SynthOptions{});
  ASSERT_FALSE(track.ok());
  const std::string& message = track.status().message();
  EXPECT_EQ(message.rfind("y.timeline:2: unknown emotion 'terrrified'", 0), 0u) << message;
  EXPECT_NE(message.find("terrified"), std::string::npos) << message;
  const auto disdain = SynthesizeTimeline(*ParseTimeline("0 disdain\n", "z.timeline"), SynthOptions{});
  ASSERT_FALSE(disdain.ok());
  EXPECT_EQ(disdain.status().message().rfind("z.timeline:1: emotion 'disdain' has no published activation", 0), 0u)
      << disdain.status().message();
}

TEST(Timeline, HostileInputIsBounded) {
  std::string many;
  for (size_t i = 0; i <= kMaxKeyframes; ++i) many += "0 joy\n";
  const auto too_many = ParseTimeline(many, "many");
  ASSERT_FALSE(too_many.ok());
  EXPECT_NE(too_many.status().message().find("more than 10000 keyframes"), std::string::npos);
  EXPECT_FALSE(ParseTimeline(std::string(5u << 20, ' '), "big").ok());
  EXPECT_FALSE(ParseTimeline("0 joy " + std::string(5000, 'x') + "\n", "long").ok());
  std::string fields = "0 joy";
  for (int i = 0; i < 100; ++i) fields += " intensity=1";
  EXPECT_FALSE(ParseTimeline(fields, "fields").ok());
  // Valid lines whose envelopes add up beyond the maximum length are refused when synthesizing.
  const auto long_apex = ParseTimeline("600 joy apex=600\n", "apex");
  ASSERT_TRUE(long_apex.ok());
  EXPECT_FALSE(SynthesizeTimeline(*long_apex, SynthOptions{}).ok());
}

}  // namespace
}  // namespace fba::synthesis
