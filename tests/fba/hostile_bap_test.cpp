// Hostile .bap text: inputs built to make the reader allocate what they claim, overflow an
// integer or trip on bytes no producer writes. Each must give a one-line error naming
// file:line, or a result whose size follows the text actually present.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include "fba/bap_file.h"
#include "bap_text_util.h"

namespace fba {
namespace {

using bap_test::ErrorOf;
using bap_test::Mask;
using bap_test::Named;

TEST(HostileBap, BillionFrameHeaderAllocatesOnlyWhatIsPresent) {
  for (const char* claim : {"1000000000", "2147483647"}) {
    SCOPED_TRACE(claim);
    std::string text = std::string("3.1 claims 25 ") + claim + "\n";
    for (int i = 0; i < 3; ++i) text += Mask({3, 48}) + "\n" + std::to_string(i) + " 10 -20\n";
    auto r = ReadBapText(text, Named("h.bap"));
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->track.frames.size(), 3u);
    EXPECT_LT(r->track.frames.capacity(), 64u);  // not the claimed count
    EXPECT_EQ(r->declared_frames, std::stoll(claim));
    ASSERT_FALSE(r->warnings.empty());
    EXPECT_NE(r->warnings[0].find("h.bap:1: header declares"), std::string::npos) << r->warnings[0];
  }
  ErrorOf("3.1 claims 25 1000000000\n", "h.bap:1: header declares 1000000000 frames; expected mask and value lines");
}

TEST(HostileBap, MaskLinesOfTheWrongLength) {
  const std::string header = "3.1 a 25 1\n";
  ErrorOf(header + Mask({3}, 1000000) + "\n0 1\n",
          "h.bap:2: expected a mask line of 186, 295 or 296 entries (0 or 1), found 1000000 entries");
  ErrorOf(header + Mask({3}, 297) + "\n0 1\n", "h.bap:2: expected a mask line of 186, 295 or 296 entries (0 or 1), found 297");
  ErrorOf(header + Mask({3}, 168) + "\n0 1\n", "h.bap:2: expected a mask line of 186, 295 or 296 entries (0 or 1), found 168");
  const std::string fap = ErrorOf("2.1 face 25 1\n" + Mask({3}, 68) + "\n0 1\n", "h.bap:2: expected a mask line");
  EXPECT_NE(fap.find("found 68 entries (a .fap mask line?)"), std::string::npos) << fap;
  // A million-character token where a mask entry should be, and a value where a mask should be.
  ErrorOf(header + std::string(1000000, '1') + "\n0 1\n", "h.bap:2: expected mask entry 1 to be 0 or 1, found '1111");
  ErrorOf(header + "0 -63000\n", "h.bap:2: expected mask entry 2 to be 0 or 1, found '-63000'");
  // A file that starts with a mask line has no header.
  ErrorOf(Mask({3}) + "\n0 1\n", "h.bap:1: expected a header 'version name fps nframes', found a mask line");
}

TEST(HostileBap, ValueLinesThatDoNotMatchTheirMask) {
  const std::string prefix = "3.1 a 25 1\n" + Mask({3, 4}) + "\n";
  std::string values = "0";
  for (int i = 0; i < 1000000; ++i) values += " 7";
  ErrorOf(prefix + values + "\n", "h.bap:3: expected 2 values after frame number 0 for the mask on line 2, found 1000000");
  ErrorOf(prefix + "0 1\n", "h.bap:3: expected 2 values after frame number 0 for the mask on line 2, found 1");
  ErrorOf(prefix, "h.bap:2: expected a value line after this mask line, found end of file");
  ErrorOf(prefix + "# only a comment\n", "h.bap:2: expected a value line after this mask line");
  ErrorOf(prefix + "x 1 2\n", "h.bap:3: expected an integer frame number at the start of the value line, found 'x'");
  ErrorOf(prefix + "99999999999999999999999 1 2\n", "h.bap:3: expected an integer frame number");
  // Non-integer values: no real file has them [team choice, fba-bap.md §7.6].
  ErrorOf(prefix + "0 12.5 1\n", "h.bap:3: expected an integer for BAP 3 (sacroiliac_roll), found '12.5' (.bap values are integers)");
  ErrorOf(prefix + "0 1 abc\n", "h.bap:3: expected an integer for BAP 4 (l_hip_flexion), found 'abc'");
}

TEST(HostileBap, Int32EdgesAreKeptAndBeyondAreRefused) {
  const std::string mask = Mask({3, 4, 181});
  auto ok = ReadBapText("3.1 a 25 1\n" + mask + "\n0 2147483647 -2147483648 5\n", Named("h.bap"));
  ASSERT_TRUE(ok.ok()) << ok.status().message();
  EXPECT_EQ(ok->track.frames[0].value(3), 2147483647);
  EXPECT_EQ(ok->track.frames[0].value(4), -2147483647 - 1);
  for (const char* value : {"2147483648", "-2147483649", "9223372036854775808", "-99999999999999999999999"}) {
    SCOPED_TRACE(value);
    const std::string msg = ErrorOf("3.1 a 25 1\n" + mask + "\n0 " + value + " 1 1\n",
                                    "h.bap:3: expected BAP 3 (sacroiliac_roll) within int32, found");
    EXPECT_NE(msg.find(value), std::string::npos) << msg;
  }
  // In 100000 = 180 deg too: values are kept as written, so int32 is the edge for every unit.
  auto edge = ReadBapText("3.2 a 25 1\n" + mask + "\n0 2147483647 -2147483648 2147483647\n", Named("h.bap"));
  ASSERT_TRUE(edge.ok()) << edge.status().message();
  EXPECT_EQ(edge->track.angle_unit, BapAngleUnit::kHalfTurn1e5);
  EXPECT_EQ(edge->track.frames[0].value(3), 2147483647);
  EXPECT_EQ(edge->track.frames[0].value(4), -2147483647 - 1);
  ErrorOf("3.2 a 25 1\n" + mask + "\n0 2147483648 1 1\n", "h.bap:3: expected BAP 3 (sacroiliac_roll) within int32");
}

TEST(HostileBap, AbsurdHeaders) {
  const std::string frame = Mask({3}) + "\n0 1\n";
  for (const char* fps : {"nan", "inf", "-inf", "1e400", "0", "-0", "1e-400", "1001"}) {
    SCOPED_TRACE(fps);
    ErrorOf(std::string("3.1 a ") + fps + " 1\n" + frame, "h.bap:1: expected a frame rate in (0, 1000]");
  }
  for (const char* frames : {"1e9", "nan", "18446744073709551616", "-1"}) {
    SCOPED_TRACE(frames);
    ErrorOf(std::string("3.1 a 25 ") + frames + "\n" + frame, "h.bap:1: expected a frame count 0..2147483647");
  }
  ErrorOf("v3.1 a 25 1\n" + frame, "h.bap:1: expected a version number such as 2.1 as the first header field");
  ErrorOf("3.1 25\n" + frame, "h.bap:1: expected a header 'version name fps nframes', found '3.1 25'");
  ErrorOf("", "h.bap:1: expected a header 'version name fps nframes', found end of file");
  ErrorOf("# comment\n\n# another\n", "h.bap:3: expected a header 'version name fps nframes', found end of file");
}

TEST(HostileBap, ControlBytesAndVeryLongLinesGiveShortOneLineErrors) {
  ErrorOf("3.1 a 25 1\n" + Mask({3}) + "\n0 1" + std::string(1, '\0') + "2\n", "h.bap:3: ");
  ErrorOf("3.1 a 25 1\n" + Mask({3}) + "\n0 " + std::string(4u << 20, '9') + "\n", "h.bap:3: expected BAP 3");
  auto comment = ReadBapText("3.1 a 25 1\n" + Mask({3}) + "\n0 1\n#" + std::string(4u << 20, 'c'), Named("h.bap"));
  ASSERT_TRUE(comment.ok()) << comment.status().message();
  EXPECT_EQ(comment->track.frames.size(), 1u);
}

TEST(HostileBap, ManyTinyFramesCostWhatTheyHold) {
  std::string text = "3.1 many 25 20000\n";
  const std::string empty_mask = Mask({});
  for (int i = 0; i < 20000; ++i) text += empty_mask + "\n" + std::to_string(i) + "\n";
  auto r = ReadBapText(text, Named("h.bap"));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->track.frames.size(), 20000u);
  EXPECT_TRUE(r->warnings.empty());
  // Each frame costs at most a few times its text (a mask line is at least 169 entries).
  EXPECT_LT(r->track.frames.capacity() * sizeof(BapFrame), 4 * text.size());
}

TEST(HostileBap, RandomBytesNeverCrashAndAlwaysExplain) {
  std::mt19937 rng(11);
  const std::string valid = "# angle unit: halfturn\n3.2 ok 25 2\n" + Mask({1, 181, 296}, 296) + "\n0 1 2 3\n" +
                            Mask({184}, 296) + "\n1 5\n";
  int errors = 0;
  for (int trial = 0; trial < 2000; ++trial) {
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
    auto r = ReadBapText(text, Named("r.bap"));
    if (r.ok()) continue;
    ++errors;
    const std::string& msg = r.status().message();
    EXPECT_EQ(msg.rfind("r.bap:", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_GT(errors, 1000);  // garbage is refused, not silently read
}

}  // namespace
}  // namespace fba
