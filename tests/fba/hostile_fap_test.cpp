// Hostile .fap text (GitHub issue 7): inputs built to make the reader allocate what they claim,
// overflow an integer or trip on bytes no producer writes. Each must give a one-line error
// naming file:line, or a result whose size follows the text actually present.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include "fap_test_text.h"
#include "fba/fap_file.h"

namespace fba {
namespace {

using testing::Mask;
using testing::Named;

// The error of a text the reader must refuse: one line, starting with "<name>:<line>: ".
std::string ErrorOf(const std::string& text, const std::string& expected_prefix) {
  auto r = ReadFapText(text, Named("h.fap"));
  EXPECT_FALSE(r.ok()) << "accepted: " << text.substr(0, 120);
  if (r.ok()) return {};
  const std::string& msg = r.status().message();
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_EQ(msg.rfind(expected_prefix, 0), 0u) << msg;
  EXPECT_LT(msg.size(), 300u) << msg;  // long tokens are shortened, never echoed whole
  return msg;
}

TEST(HostileFap, BillionFrameHeaderAllocatesOnlyWhatIsPresent) {
  for (const char* claim : {"1000000000", "2147483647"}) {
    SCOPED_TRACE(claim);
    std::string text = std::string("2.1 claims 25 ") + claim + "\n";
    for (int i = 0; i < 3; ++i) text += Mask({3, 48}) + "\n" + std::to_string(i) + " 10 -20\n";
    auto r = ReadFapText(text, Named("h.fap"));
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->track.frames.size(), 3u);
    EXPECT_LT(r->track.frames.capacity(), 64u);  // not the claimed count
    EXPECT_EQ(r->declared_frames, std::stoll(claim));
    ASSERT_FALSE(r->warnings.empty());
    EXPECT_NE(r->warnings[0].find("h.fap:1: header declares"), std::string::npos) << r->warnings[0];
  }
  // The claim alone, with no frame at all, is an error rather than an empty track.
  ErrorOf("2.1 claims 25 1000000000\n", "h.fap:1: header declares 1000000000 frames");
}

TEST(HostileFap, MillionEntryMaskLinesAreErrors) {
  // 2 MB lines: beyond kMaxFapLineBytes, refused before they are parsed.
  ErrorOf("2.1 a 25 1\n" + Mask({3}, 1000000) + "\n0 1\n", "h.fap:2: expected a line of at most 1048576 bytes");
  std::string ones;
  for (int i = 0; i < 1000000; ++i) ones += "1 ";
  ErrorOf("2.1 a 25 1\n" + ones + "\n0 1\n", "h.fap:2: expected a line of at most 1048576 bytes");
  // Within the limit the count is named: 100 000 entries, the same count of ones (every FAP
  // "present" 100 000 times over).
  ErrorOf("2.1 a 25 1\n" + Mask({3}, 100000) + "\n0 1\n", "h.fap:2: expected a mask line of 68 entries");
  ones.resize(200000);
  ErrorOf("2.1 a 25 1\n" + ones + "\n0 1\n", "h.fap:2: expected a mask line of 68 entries");
  // One million-character token where a mask entry should be.
  ErrorOf("2.1 a 25 1\n" + std::string(1000000, '1') + "\n0 1\n", "h.fap:2: expected mask entry 1 to be 0 or 1");
  // A valid mask followed by a value line of 100 000 values.
  std::string values = "0";
  for (int i = 0; i < 100000; ++i) values += " 7";
  ErrorOf("2.1 a 25 1\n" + Mask({3}) + "\n" + values + "\n", "h.fap:3: expected 1 values after frame number 0");
}

TEST(HostileFap, Int32EdgesAreKeptAndBeyondAreRefused) {
  const auto ok = ReadFapText("2.1 a 25 1\n" + Mask({3, 4}) + "\n0 2147483647 -2147483648\n", Named("h.fap"));
  ASSERT_TRUE(ok.ok()) << ok.status().message();
  EXPECT_EQ(ok->track.frames[0].value(3), 2147483647);
  EXPECT_EQ(ok->track.frames[0].value(4), -2147483647 - 1);

  const std::string frame_prefix = "2.1 a 25 1\n" + Mask({3}) + "\n";
  for (const char* value : {"2147483648", "-2147483649", "4294967296", "9223372036854775808",
                            "-99999999999999999999999999999", "1e10", "-3e9", "2147483647.6"}) {
    SCOPED_TRACE(value);
    const std::string msg = ErrorOf(frame_prefix + "0 " + value + "\n", "h.fap:3: expected FAP 3 (open_jaw)");
    EXPECT_NE(msg.find(value), std::string::npos) << msg;  // the token is named
  }
  // Not a finite number at all.
  ErrorOf(frame_prefix + "0 1e400\n", "h.fap:3: expected an integer for FAP 3 (open_jaw), found '1e400'");
  // Frame numbers beyond int64 (the reader keeps them as given, so they must fit).
  ErrorOf(frame_prefix + "99999999999999999999999 1\n", "h.fap:3: expected an integer frame number");
  // A float far beyond int32 in a high-level field.
  ErrorOf("2.1 a 25 1\n" + Mask({1}) + "\n0 1e300 0 0 0\n", "h.fap:3: expected viseme_select1");
}

TEST(HostileFap, NonFiniteAndAbsurdHeaderNumbersAreErrors) {
  const std::string frame = Mask({3}) + "\n0 1\n";
  for (const char* fps : {"nan", "inf", "-inf", "1e400", "0", "-0", "1e-400"}) {
    SCOPED_TRACE(fps);
    ErrorOf(std::string("2.1 a ") + fps + " 1\n" + frame, "h.fap:1: expected a frame rate in (0, 1000]");
  }
  for (const char* frames : {"1e9", "nan", "18446744073709551616", "-9223372036854775808"}) {
    SCOPED_TRACE(frames);
    ErrorOf(std::string("2.1 a 25 ") + frames + "\n" + frame, "h.fap:1: expected a frame count 0..2147483647");
  }
  // Headerless files take their rate from the option; an absurd option is refused too.
  FapReadOptions o = Named("h.fap");
  o.headerless_fps = 1e300;
  EXPECT_FALSE(ReadFapText(frame, o).ok());
}

TEST(HostileFap, ControlBytesAndVeryLongLinesGiveShortOneLineErrors) {
  // NUL bytes inside a value line, a 4 MB line of one token (past kMaxFapLineBytes), a 1 MB
  // token within it, and an unterminated 4 MB comment (comments have no limit).
  ErrorOf("2.1 a 25 1\n" + Mask({3}) + "\n0 1" + std::string(1, '\0') + "2\n", "h.fap:3: ");
  ErrorOf("2.1 a 25 1\n" + Mask({3}) + "\n0 " + std::string(4u << 20, '9') + "\n",
          "h.fap:3: expected a line of at most 1048576 bytes");
  ErrorOf("2.1 a 25 1\n" + Mask({3}) + "\n0 " + std::string(1u << 19, '9') + "\n", "h.fap:3: expected FAP 3");
  auto comment = ReadFapText("2.1 a 25 1\n" + Mask({3}) + "\n0 1\n#" + std::string(4u << 20, 'c'), Named("h.fap"));
  ASSERT_TRUE(comment.ok()) << comment.status().message();
  EXPECT_EQ(comment->track.frames.size(), 1u);
}

TEST(HostileFap, ManyTinyFramesCostWhatTheyHold) {
  // 30 000 frames with an empty mask: the track holds exactly them (no quadratic work, no
  // claimed-size reservations).
  std::string text = "2.1 many 25 30000\n";
  const std::string empty_mask = Mask({});
  for (int i = 0; i < 30000; ++i) text += empty_mask + "\n" + std::to_string(i) + "\n";
  auto r = ReadFapText(text, Named("h.fap"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->track.frames.size(), 30000u);
  EXPECT_TRUE(r->warnings.empty());
}

TEST(HostileFap, RandomBytesNeverCrashAndAlwaysExplain) {
  // Deterministic garbage: pure random bytes, random printable text, and a valid file with
  // random bytes overwritten. Every result is a track or a one-line file:line error.
  std::mt19937 rng(7);
  const std::string valid = "2.1 ok 25 2\n" + Mask({1, 3, 48}) + "\n0 1 2 3 0 10 20\n" + Mask({3}) + "\n1 5\n";
  int errors = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text;
    if (trial % 3 == 0) {
      text.resize(rng() % 300);
      for (char& c : text) c = static_cast<char>(rng());
    } else if (trial % 3 == 1) {
      static constexpr char kAlphabet[] = "0123456789 .-+e\n\r\t#x";
      text.resize(rng() % 400);
      for (char& c : text) c = kAlphabet[rng() % (sizeof kAlphabet - 1)];
    } else {
      text = valid;
      for (int k = 0; k < 3; ++k) text[rng() % text.size()] = static_cast<char>(rng());
    }
    auto r = ReadFapText(text, Named("g.fap"));
    if (r.ok()) continue;
    ++errors;
    const std::string& msg = r.status().message();
    ASSERT_EQ(msg.rfind("g.fap:", 0), 0u) << msg;
    ASSERT_EQ(msg.find('\n'), std::string::npos) << msg;
    ASSERT_LT(msg.size(), 400u) << msg;
  }
  EXPECT_GT(errors, 1500);
}

}  // namespace
}  // namespace fba
