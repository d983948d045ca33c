// Hostile timeline files (GitHub issue 7): nesting-like syntax, lines at and past the length
// limit, numbers far outside any sensible range. Each gives a one-line "file:line:" error or a
// timeline whose synthesis stays within the documented limits (600 s, 10 000 keyframes).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "synthesis/synthesize.h"
#include "synthesis/text_lines.h"
#include "synthesis/timeline.h"

namespace fba::synthesis {
namespace {

std::string ErrorOf(const std::string& text, const std::string& expected_prefix) {
  auto r = ParseTimeline(text, "h.timeline");
  EXPECT_FALSE(r.ok()) << "accepted: " << text.substr(0, 120);
  if (r.ok()) return {};
  const std::string& msg = r.status().message();
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_EQ(msg.rfind(expected_prefix, 0), 0u) << msg;
  return msg;
}

TEST(HostileTimeline, NestingLikeSyntaxIsRefusedAtItsLine) {
  // The format has no nesting; brackets, nested key=value and stacked comments must not be
  // taken for structure, nor recurse.
  ErrorOf("0 joy\n1 " + std::string(2000, '(') + "joy" + std::string(2000, ')') + "\n", "h.timeline:2: ");
  ErrorOf("0 joy intensity=intensity=intensity=1\n", "h.timeline:1: intensity 'intensity=intensity=1' is not a number");
  ErrorOf("0 joy " + std::string(60, '=') + "\n", "h.timeline:1: ");
  ErrorOf("0 {joy {anger {fear}}}\n", "h.timeline:1: ");
  // Comments inside comments are still one comment.
  auto ok = ParseTimeline("0 joy # a # b ## (c\n# # #\n1 anger\n", "h.timeline");
  ASSERT_TRUE(ok.ok()) << ok.status().message();
  EXPECT_EQ(ok->keys.size(), 2u);
}

TEST(HostileTimeline, LineLengthLimitIsExact) {
  const std::string head = "0 joy";
  const std::string at_limit = head + std::string(kMaxLineBytes - head.size(), ' ');
  EXPECT_TRUE(ParseTimeline(at_limit + "\n", "h.timeline").ok());
  const std::string msg = ErrorOf("0 joy\n" + at_limit + " \n", "h.timeline:2: line is longer than 4096");
  // A single 4 MiB line without a newline is caught by the same check, not read field by field.
  ErrorOf(std::string(kMaxTextBytes - 1, '7'), "h.timeline:1: line is longer than 4096");
  // One byte over the file limit is refused before any line is looked at.
  const std::string big(kMaxTextBytes + 1, '\n');
  ErrorOf(big, "h.timeline: file is 4194305 bytes");
}

TEST(HostileTimeline, HugeAndNonFiniteNumbersAreRefused) {
  for (const char* time : {"1e308", "1e400", "-1e400", "601", "-0.001", "nan", "inf", "-inf", "0x10",
                           "99999999999999999999999999999999"}) {
    SCOPED_TRACE(time);
    ErrorOf(std::string(time) + " joy\n", "h.timeline:1: ");
  }
  for (const char* option : {"intensity=1e308", "intensity=nan", "intensity=-1e-300", "onset=1e400",
                             "onset=inf", "apex=-5", "activation=1e30", "activation=0", "apex=1 offset=1e9"}) {
    SCOPED_TRACE(option);
    ErrorOf(std::string("0 joy ") + option + "\n", "h.timeline:1: ");
  }
  ErrorOf("0 angle=1e300 activation=4\n", "h.timeline:1: angle must be in degrees");
  ErrorOf("0 joy\nend 1e300\n", "h.timeline:2: end '1e300' is not a number of seconds");
  // The smallest positive double is a legal time; it must not break the order check.
  auto tiny = ParseTimeline("4.9e-324 joy\n4.9e-324 anger\nend 1\n", "h.timeline");
  ASSERT_TRUE(tiny.ok()) << tiny.status().message();
}

TEST(HostileTimeline, MaximalValidTimelineSynthesizesWithinTheLimits) {
  // The longest timeline the limits allow, at a low frame rate: its frame count follows the
  // 600 s cap, whatever the keyframes ask for.
  std::string text;
  for (int i = 0; i < 50; ++i) text += std::to_string(i * 12) + " joy onset=12\n";
  text += "end 600\n";
  auto timeline = ParseTimeline(text, "h.timeline");
  ASSERT_TRUE(timeline.ok()) << timeline.status().message();
  SynthOptions options;
  options.fps = 1;
  auto track = SynthesizeTimeline(*timeline, options);
  ASSERT_TRUE(track.ok()) << track.status().message();
  EXPECT_LE(track->frames.size(), 601u);
  EXPECT_GE(track->frames.size(), 600u);
  // Envelopes that would run past 600 s are refused instead of synthesized.
  auto over = ParseTimeline("599 joy apex=600 offset=600\n", "h.timeline");
  ASSERT_TRUE(over.ok());
  EXPECT_FALSE(SynthesizeTimeline(*over, options).ok());
}

TEST(HostileTimeline, ManyKeyframesAtOneInstantAreBounded) {
  // 10 000 keyframes all at t = 0 (the maximum): they parse, and synthesis of a zero-length
  // cross-fade chain ends with a bounded track.
  std::string text;
  for (size_t i = 0; i < kMaxKeyframes; ++i) text += i % 2 ? "0 joy onset=0\n" : "0 anger onset=0\n";
  text += "end 0.2\n";
  auto timeline = ParseTimeline(text, "h.timeline");
  ASSERT_TRUE(timeline.ok()) << timeline.status().message();
  EXPECT_EQ(timeline->keys.size(), kMaxKeyframes);
  auto track = SynthesizeTimeline(*timeline, SynthOptions{});
  if (track.ok()) {
    EXPECT_LE(track->frames.size(), 6u);
  } else {
    EXPECT_EQ(track.status().message().find('\n'), std::string::npos);
  }
}

TEST(HostileTimeline, RandomTextNeverCrashes) {
  std::mt19937 rng(11);
  static constexpr char kAlphabet[] = "0123456789 .-+e=#\n\tjoyangerfar=intensityonsetapexoffsetend()";
  int errors = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text(rng() % 200, ' ');
    for (char& c : text) c = trial % 4 == 0 ? static_cast<char>(rng()) : kAlphabet[rng() % (sizeof kAlphabet - 1)];
    auto r = ParseTimeline(text, "g.timeline");
    if (r.ok()) continue;
    ++errors;
    ASSERT_EQ(r.status().message().rfind("g.timeline", 0), 0u) << r.status().message();
    ASSERT_EQ(r.status().message().find('\n'), std::string::npos) << r.status().message();
  }
  EXPECT_GT(errors, 1000);
}

}  // namespace
}  // namespace fba::synthesis
