// Unit tests of the .fap reader and writer on small inline files, one per quirk of real
// producers and one per kind of broken input.
#include "fba/fap_file.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace fba {
namespace {

// A mask line with the given FAP numbers set; `entries` = 69 imitates Greta.
std::string Mask(std::initializer_list<int> faps, int entries = kNumFaps, const std::string& sep = " ") {
  std::string bits(static_cast<size_t>(entries), '0');
  for (int f : faps) bits[static_cast<size_t>(f - 1)] = '1';
  std::string out;
  for (int i = 0; i < entries; ++i) {
    if (i > 0) out += sep;
    out += bits[static_cast<size_t>(i)];
  }
  return out;
}

FapReadOptions Named(const std::string& name) {
  FapReadOptions options;
  options.source_name = name;
  return options;
}

FapReadResult ReadOk(const std::string& text, const FapReadOptions& options = Named("t.fap")) {
  auto result = ReadFapText(text, options);
  EXPECT_TRUE(result.ok()) << result.status().message();
  if (!result.ok()) return {};
  return std::move(result).value();
}

std::string ReadError(const std::string& text, const std::string& name = "bad.fap") {
  auto result = ReadFapText(text, Named(name));
  EXPECT_FALSE(result.ok()) << "accepted:\n" << text.substr(0, 200);
  if (result.ok()) return {};
  EXPECT_EQ(result.status().code(), StatusCode::kParseError);
  EXPECT_EQ(result.status().message().find('\n'), std::string::npos) << "multi-line error";
  return result.status().message();
}

bool HasWarning(const FapReadResult& r, const std::string& needle) {
  for (const std::string& w : r.warnings) {
    if (w.find(needle) != std::string::npos) return true;
  }
  return false;
}

TEST(FapRead, PlainFileWithTwoFrames) {
  const auto r = ReadOk("2.1 anim 25 2\n" + Mask({3, 19}) + "\n0 100 -20\n" + Mask({3, 19}) + "\n1 110 1024\n");
  EXPECT_EQ(r.track.version, "2.1");
  EXPECT_EQ(r.track.name, "anim");
  EXPECT_EQ(r.track.fps, 25.0);
  EXPECT_EQ(r.declared_frames, 2);
  EXPECT_FALSE(r.headerless);
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_EQ(r.track.frames.size(), 2u);
  EXPECT_EQ(r.track.frames[0].frame_number, 0);
  EXPECT_EQ(r.track.frames[0].value(3), 100);
  EXPECT_EQ(r.track.frames[0].value(19), -20);
  EXPECT_EQ(r.track.frames[1].value(19), 1024);
  EXPECT_TRUE(r.track.frames[1].has(3));
  EXPECT_FALSE(r.track.frames[1].has(4));
  EXPECT_EQ(r.track.frames[1].value(4), 0);
}

TEST(FapRead, HeaderNameWithSpacesAndWindowsPath) {
  const std::string frame = Mask({3}) + "\n0 5\n";
  EXPECT_EQ(ReadOk("2.1 AU Interpolation_2.fap 25 1\n" + frame).track.name, "AU Interpolation_2.fap");
  EXPECT_EQ(ReadOk("2.1 C:\\Users\\me\\My Files\\take 2 25 1\n" + frame).track.name, "C:\\Users\\me\\My Files\\take 2");
  EXPECT_EQ(ReadOk("2.1 take 2 30 1\n" + frame).track.fps, 30.0);
  EXPECT_EQ(ReadOk("2.1 25 1\n" + frame).track.name, "");  // no name at all
}

TEST(FapRead, Version20IsAcceptedAndOtherVersionsWarn) {
  const std::string frame = Mask({3}) + "\n0 5\n";
  const auto v20 = ReadOk("2.0 jag 5 1\n" + frame);
  EXPECT_EQ(v20.track.version, "2.0");
  EXPECT_TRUE(v20.warnings.empty());
  const auto v3 = ReadOk("3.5 x 25 1\n" + frame);
  EXPECT_EQ(v3.track.version, "3.5");
  EXPECT_TRUE(HasWarning(v3, "t.fap:1: unknown .fap version '3.5'"));
}

TEST(FapRead, CommentsAnywhereAndBareHash) {
  const auto r = ReadOk("# Empty FAP\n2.1 empty 25 1\n#\n  # indented comment\n" + Mask({3}) + "\n#between\n7 42\n#");
  ASSERT_EQ(r.track.frames.size(), 1u);
  EXPECT_EQ(r.track.frames[0].frame_number, 7);
  EXPECT_EQ(r.track.frames[0].value(3), 42);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(FapRead, LineEndsTabsTrailingBlanksNoFinalNewlineAndBom) {
  const std::string lf = "2.1 a 25 2\n" + Mask({3, 4}) + " \n0 1 2 \n" + Mask({3, 4}) + "\n1 3 4\n";
  const FapTrack expected = ReadOk(lf).track;
  std::string crlf, cr;
  for (char c : lf) {
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    cr += c == '\n' ? '\r' : c;
  }
  EXPECT_EQ(ReadOk(crlf).track, expected);
  EXPECT_EQ(ReadOk(cr).track, expected);
  EXPECT_EQ(ReadOk(lf.substr(0, lf.size() - 1)).track, expected);  // no final newline
  EXPECT_EQ(ReadOk("\xEF\xBB\xBF" + lf).track, expected);
  const std::string tabs = "2.1\ta\t25\t2\n" + Mask({3, 4}, kNumFaps, "\t") + "\t\n0\t1\t2\t\n\n\n" +
                           Mask({3, 4}) + "\n1 \t3\t 4\t\t";
  EXPECT_EQ(ReadOk(tabs).track, expected);
}

TEST(FapRead, GretaSixtyNineEntryMaskDropsTheLastEntry) {
  const auto r = ReadOk("2.1 g 25 1\n" + Mask({19, 20, 21, 22}, 69) + "\n0 626 626 133 133\n");
  ASSERT_EQ(r.track.frames.size(), 1u);
  const FapFrame& f = r.track.frames[0];
  EXPECT_EQ(f.mask.count(), 4u);
  EXPECT_EQ(f.value(19), 626);
  EXPECT_EQ(f.value(22), 133);
  EXPECT_TRUE(HasWarning(r, "t.fap:2: 69-entry mask"));
  EXPECT_EQ(r.warnings.size(), 1u);
}

TEST(FapRead, GretaSixtyNinthEntrySetDropsItsValue) {
  const auto r = ReadOk("2.1 g 25 1\n" + Mask({3, 69}, 69) + "\n0 11 99\n");
  EXPECT_EQ(r.track.frames[0].mask.count(), 1u);
  EXPECT_EQ(r.track.frames[0].value(3), 11);
  EXPECT_TRUE(HasWarning(r, "mask entry 69 is 1"));
}

TEST(FapRead, MaskChangesMidFile) {
  const auto r = ReadOk("2.1 m 25 3\n" + Mask({3, 4, 5}) + "\n0 1 2 3\n" + Mask({5}) + "\n1 9\n" + Mask({}) + "\n2\n");
  ASSERT_EQ(r.track.frames.size(), 3u);
  EXPECT_EQ(r.track.frames[0].mask.count(), 3u);
  EXPECT_EQ(r.track.frames[1].value(5), 9);
  EXPECT_FALSE(r.track.frames[1].has(3));
  EXPECT_EQ(r.track.frames[2].mask.count(), 0u);
}

TEST(FapRead, FrameNumbersAreKeptAsGivenAndTimingUsesTheIndex) {
  const auto r = ReadOk("2.1 ms 25 3\n" + Mask({3}) + "\n1720 1\n" + Mask({3}) + "\n1760 2\n" + Mask({3}) + "\n1800 3\n");
  ASSERT_EQ(r.track.frames.size(), 3u);
  EXPECT_EQ(r.track.frames[0].frame_number, 1720);
  EXPECT_EQ(r.track.frames[2].frame_number, 1800);
  EXPECT_DOUBLE_EQ(r.track.time_of(2), 0.08);
  EXPECT_DOUBLE_EQ(r.track.duration(), 0.12);
}

TEST(FapRead, FloatValuesAreRoundedWithOneWarning) {
  const auto r = ReadOk("2.1 f 25 1\n" + Mask({3, 4, 5, 6}) + "\n0 1.4 -2.6 +3 1e2\n");
  const FapFrame& f = r.track.frames[0];
  EXPECT_EQ(f.value(3), 1);
  EXPECT_EQ(f.value(4), -3);
  EXPECT_EQ(f.value(5), 3);
  EXPECT_EQ(f.value(6), 100);
  EXPECT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(HasWarning(r, "t.fap:3: non-integer value '1.4'"));
}

TEST(FapRead, ValuesFarOutsideDefaultRangesAreKept) {
  const auto r = ReadOk("2.1 big 25 1\n" + Mask({48, 49}) + "\n0 56000 -2147483648\n");
  EXPECT_EQ(r.track.frames[0].value(48), 56000);
  EXPECT_EQ(r.track.frames[0].value(49), -2147483647 - 1);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(FapRead, HighLevelFapsWithAllFields) {
  const auto r = ReadOk("2.1 hl 25 1\n" + Mask({1, 2, 3}) + "\n0 1 10 32 1 3 40 1 20 1 0 77\n");
  const FapFrame& f = r.track.frames[0];
  EXPECT_EQ(f.viseme, (VisemeParams{1, 10, 32, 1}));
  EXPECT_EQ(f.expression, (ExpressionParams{3, 40, 1, 20, 1, 0}));
  EXPECT_EQ(f.value(3), 77);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(FapRead, GretaOneValueFormForFap1And2) {
  const auto viseme = ReadOk("2.1 g 25 1\n" + Mask({1}, 69) + "\n0 0\n");
  EXPECT_EQ(viseme.track.frames[0].viseme, (VisemeParams{0, 0, 63, 0}));
  EXPECT_TRUE(HasWarning(viseme, "t.fap:3: FAP 1/2 given as a single value"));

  const auto expression = ReadOk("2.1 g 25 1\n" + Mask({2, 3}) + "\n0 4 55\n");
  EXPECT_EQ(expression.track.frames[0].expression, (ExpressionParams{4, 63, 0, 0, 0, 0}));
  EXPECT_EQ(expression.track.frames[0].value(3), 55);

  const auto both = ReadOk("2.1 g 25 1\n" + Mask({1, 2, 3}) + "\n0 7 1 -5\n");
  EXPECT_EQ(both.track.frames[0].viseme.select1, 7);
  EXPECT_EQ(both.track.frames[0].expression.select1, 1);
  EXPECT_EQ(both.track.frames[0].value(3), -5);

  const auto full_viseme_short_expression = ReadOk("2.1 g 25 1\n" + Mask({1, 2}) + "\n0 1 2 3 0 6\n");
  EXPECT_EQ(full_viseme_short_expression.track.frames[0].viseme, (VisemeParams{1, 2, 3, 0}));
  EXPECT_EQ(full_viseme_short_expression.track.frames[0].expression.select1, 6);
}

TEST(FapRead, HeaderlessMaskFirstUsesTheOptionRate) {
  FapReadOptions options = Named("msg.fap");
  options.headerless_fps = 12.5;
  const auto r = ReadOk(Mask({3}) + "\n0 1\n" + Mask({3}) + "\n1 2", options);
  EXPECT_TRUE(r.headerless);
  EXPECT_EQ(r.declared_frames, 0);
  EXPECT_EQ(r.track.fps, 12.5);
  EXPECT_EQ(r.track.frames.size(), 2u);
  EXPECT_TRUE(HasWarning(r, "msg.fap:1: no header line"));
}

TEST(FapRead, HeaderlessWithMessageLabelLine) {
  const auto r = ReadOk("960\r\n" + Mask({3}) + "\r\n1720 5\r\n" + Mask({3}) + "\r\n1760 6");
  EXPECT_TRUE(r.headerless);
  EXPECT_EQ(r.track.name, "960");
  ASSERT_EQ(r.track.frames.size(), 2u);
  EXPECT_EQ(r.track.frames[1].frame_number, 1760);
  EXPECT_TRUE(HasWarning(r, "t.fap:1: lone integer 960 taken as the message label"));
}

TEST(FapRead, DeclaredFrameCountDifferentFromFramesPresent) {
  const auto more = ReadOk("2.1 n 25 5\n" + Mask({3}) + "\n0 1\n");
  EXPECT_EQ(more.track.frames.size(), 1u);
  EXPECT_EQ(more.declared_frames, 5);
  EXPECT_TRUE(HasWarning(more, "t.fap:1: header declares 5 frames, the file has 1"));
  const auto fewer = ReadOk("2.1 n 25 0\n" + Mask({3}) + "\n0 1\n");
  EXPECT_EQ(fewer.track.frames.size(), 1u);
}

TEST(FapRead, HugeDeclaredFrameCountDoesNotReserveIt) {
  const auto r = ReadOk("2.1 n 25 1000000000\n" + Mask({3}) + "\n0 1\n");
  EXPECT_EQ(r.track.frames.size(), 1u);
  EXPECT_LT(r.track.frames.capacity(), 16u);
}

TEST(FapRead, EmptyFapHasOneFrameWithoutFaps) {
  const auto r = ReadOk("# Empty FAP\r\n2.1 empty 25 1\r\n#\r\n" + Mask({}) + " \r\n0 \r\n");
  ASSERT_EQ(r.track.frames.size(), 1u);
  EXPECT_EQ(r.track.frames[0].mask.count(), 0u);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(FapRead, ZeroFramesDeclaredAndNonePresentIsAnEmptyTrack) {
  const auto r = ReadOk("2.1 nothing 25 0\n");
  EXPECT_TRUE(r.track.frames.empty());
  EXPECT_TRUE(r.warnings.empty());
}

TEST(FapRead, HeaderlessRateMustBePositive) {
  FapReadOptions options;
  options.headerless_fps = 0;
  auto r = ReadFapText(Mask({3}) + "\n0 1\n", options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
}

// ---- broken inputs: one line, file:line, what was expected and what was found ----

TEST(FapReadErrors, MissingValues) {
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({3, 4, 5}) + "\n0 1 2\n"),
            "bad.fap:3: expected 3 values after frame number 0 for the mask on line 2, found 2");
}

TEST(FapReadErrors, TooManyValues) {
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({3}) + "\n0 1 2\n"),
            "bad.fap:3: expected 1 values after frame number 0 for the mask on line 2, found 2");
}

TEST(FapReadErrors, BadValueToken) {
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({3, 4}) + "\n0 1 x7\n"),
            "bad.fap:3: expected an integer for FAP 4 (lower_t_midlip), found 'x7'");
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({3}) + "\n0 nan\n"),
            "bad.fap:3: expected an integer for FAP 3 (open_jaw), found 'nan'");
}

TEST(FapReadErrors, BadFrameNumber) {
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({3}) + "\n1.5 2\n"),
            "bad.fap:3: expected an integer frame number at the start of the value line, found '1.5'");
}

TEST(FapReadErrors, MaskLineTooShortOrTooLong) {
  EXPECT_EQ(ReadError("2.1 a 25 1\n0 0 1 1 1\n0 1 2 3\n"),
            "bad.fap:2: expected a mask line of 68 entries (0 or 1), found 5 entries");
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({3}, 70) + "\n0 1\n"),
            "bad.fap:2: expected a mask line of 68 entries (0 or 1), found 70 entries");
}

TEST(FapReadErrors, HundredThousandEntryMaskLineIsAnError) {
  const std::string error = ReadError("2.1 a 25 1\n" + Mask({3}, 100000) + "\n0 1\n");
  EXPECT_EQ(error, "bad.fap:2: expected a mask line of 68 entries (0 or 1), found 100000 entries");
}

TEST(FapReadErrors, LineBeyondTheLimitIsAnError) {
  // A million entries take 2 MB: past kMaxFapLineBytes, refused before it is parsed.
  const std::string error = ReadError("2.1 a 25 1\n" + Mask({3}, 1000000) + "\n0 1\n");
  EXPECT_EQ(error, "bad.fap:2: expected a line of at most 1048576 bytes, found a longer one");
}

TEST(FapReadErrors, MaskEntryOtherThanZeroOrOne) {
  std::string mask = Mask({3});
  mask[2 * 4] = '2';  // entry 5
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + mask + "\n0 1\n"), "bad.fap:2: expected mask entry 5 to be 0 or 1, found '2'");
}

TEST(FapReadErrors, NoFramesWhereTheHeaderNeedsThem) {
  EXPECT_EQ(ReadError("# c\n2.1 a 25 3\n"),
            "bad.fap:2: header declares 3 frames; expected mask and value lines, found end of file");
  EXPECT_EQ(ReadError("960\n"), "bad.fap:1: expected mask and value lines, found end of file");
}

TEST(FapReadErrors, MaskWithoutValueLine) {
  EXPECT_EQ(ReadError("2.1 a 25 2\n" + Mask({3}) + "\n0 1\n" + Mask({3}) + "\n# end\n"),
            "bad.fap:4: expected a value line after this mask line, found end of file");
}

TEST(FapReadErrors, ValueBeyondInt32) {
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({3}) + "\n0 2147483648\n"),
            "bad.fap:3: expected FAP 3 (open_jaw) within int32, found '2147483648'");
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({3}) + "\n0 -9e12\n"),
            "bad.fap:3: expected FAP 3 (open_jaw) within int32, found '-9e12'");
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({3}) + "\n0 99999999999999999999999\n"),
            "bad.fap:3: expected FAP 3 (open_jaw) within int32, found '99999999999999999999999'");
}

TEST(FapReadErrors, AbsurdHeaderClaims) {
  const std::string frame = Mask({3}) + "\n0 1\n";
  EXPECT_EQ(ReadError("2.1 a -25 1\n" + frame), "bad.fap:1: expected a frame rate in (0, 1000] as the header's fps, found '-25'");
  EXPECT_EQ(ReadError("2.1 a 1e9 1\n" + frame), "bad.fap:1: expected a frame rate in (0, 1000] as the header's fps, found '1e9'");
  EXPECT_EQ(ReadError("2.1 a 25 -1\n" + frame),
            "bad.fap:1: expected a frame count 0..2147483647 as the header's nframes, found '-1'");
  EXPECT_EQ(ReadError("2.1 a 25 99999999999\n" + frame),
            "bad.fap:1: expected a frame count 0..2147483647 as the header's nframes, found '99999999999'");
  EXPECT_EQ(ReadError("v2 a 25 1\n" + frame),
            "bad.fap:1: expected a version number such as 2.1 as the first header field, found 'v2'");
  EXPECT_EQ(ReadError("2.1 25\n" + frame), "bad.fap:1: expected a header 'version name fps nframes', found '2.1 25'");
}

TEST(FapReadErrors, EmptyOrCommentOnlyInput) {
  EXPECT_EQ(ReadError(""), "bad.fap:1: expected a header 'version name fps nframes' or a mask line, found end of file");
  EXPECT_EQ(ReadError("# a\n#\n\n"),
            "bad.fap:3: expected a header 'version name fps nframes' or a mask line, found end of file");
}

TEST(FapReadErrors, HighLevelFieldOutOfRange) {
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({1}) + "\n0 15 0 0 0\n"),
            "bad.fap:3: expected viseme_select1 (FAP 1) in 0..14, found '15'");
  EXPECT_EQ(ReadError("2.1 a 25 1\n" + Mask({2}) + "\n0 1 64 0 0 0 0\n"),
            "bad.fap:3: expected expression_intensity1 (FAP 2) in 0..63, found '64'");
}

TEST(FapReadErrors, BinaryGarbageIsQuotedSafely) {
  const std::string error = ReadError(std::string("\x00\x00\x01\xBA\x21 garbage 1", 15));
  EXPECT_EQ(error.find("bad.fap:1: expected a version number"), 0u) << error;
  EXPECT_NE(error.find("\\x00\\x00\\x01\\xba"), std::string::npos) << error;
}

TEST(FapReadErrors, LongTokensAreShortenedInMessages) {
  const std::string error = ReadError("2.1 a 25 1\n" + Mask({3}) + "\n0 " + std::string(5000, 'z') + "\n");
  EXPECT_LT(error.size(), 150u) << error;
  EXPECT_NE(error.find("..."), std::string::npos);
}

TEST(FapReadErrors, MissingFileNamesThePath) {
  auto r = ReadFapFile("/nonexistent/dir/x.fap");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kIoError);
  EXPECT_NE(r.status().message().find("/nonexistent/dir/x.fap"), std::string::npos);
}

// ---- writer ----

FapTrack SampleTrack() {
  FapTrack track;
  track.name = "my take  2";
  track.fps = 29.97;
  FapFrame a;
  a.frame_number = 3;
  a.set(3, -120);
  a.set(49, 56000);
  a.mask.set(0);
  a.viseme = {1, 4, 20, 1};
  FapFrame b;
  b.frame_number = 1000;
  b.mask.set(1);
  b.expression = {1, 63, 2, 10, 0, 1};
  b.set(68, 7);
  track.frames = {a, b, FapFrame{}};
  return track;
}

// The players' conventions (Xface FapFile.cpp, Greta FAPData.cpp, VREng bap.cpp; every writer in
// the corpus): the name one token, no blank after the header's count, one blank at the end of
// every mask and value line.
TEST(FapWrite, CanonicalLayout) {
  const std::string text = WriteFapText(SampleTrack());
  EXPECT_EQ(text.substr(0, text.find('\n')), "2.1 my_take__2 29.97 3");
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\n" + Mask({1, 3, 49}) + " \n3 1 4 20 1 -120 56000 \n"), std::string::npos);
  EXPECT_NE(text.find("\n" + Mask({2, 68}) + " \n1000 1 63 2 10 0 1 7 \n"), std::string::npos);
  EXPECT_NE(text.find("\n" + Mask({}) + " \n0 \n"), std::string::npos);
}

TEST(FapWrite, EveryMaskAndValueLineEndsWithOneBlankTheHeaderWithNone) {
  const std::string text = WriteFapText(SampleTrack());
  size_t start = 0;
  int line = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    ASSERT_NE(end, std::string::npos);
    const std::string_view l(text.data() + start, end - start);
    ASSERT_FALSE(l.empty());
    if (line == 0) {
      EXPECT_NE(l.back(), ' ') << l;
    } else {
      EXPECT_EQ(l.back(), ' ') << "line " << line + 1;
      EXPECT_NE(l[l.size() - 2], ' ') << "line " << line + 1;
    }
    start = end + 1;
    ++line;
  }
  EXPECT_EQ(line, 1 + 2 * 3);
}

TEST(FapWrite, WriteThenReadIsIdentity) {
  FapTrack track = SampleTrack();
  track.name = "my_take";
  const auto r = ReadOk(WriteFapText(track));
  EXPECT_EQ(r.track, track);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(FapWrite, HeaderNameIsOneShortToken) {
  EXPECT_EQ(FapHeaderName("AU Interpolation_2"), "AU_Interpolation_2");
  EXPECT_EQ(FapHeaderName("a\tb\nc\rd\x7f"), "a_b_c_d_");
  EXPECT_EQ(FapHeaderName(""), "fba");
  EXPECT_EQ(FapHeaderName(R"(C:\Users\balci\Work\FACE\exml2fap\files\TempFile)"), R"(C:\Users\balci\Work\FACE\exml2fa)");  // 32 bytes
  EXPECT_EQ(FapHeaderName(std::string(500, 'x')).size(), kMaxFapHeaderName);
  // A cut never splits a UTF-8 character: 31 ASCII bytes, then a 2-byte character.
  EXPECT_EQ(FapHeaderName(std::string(31, 'a') + "\xC3\xA9tail"), std::string(31, 'a'));
  // The longest header still fits VREng's 80-byte line buffer.
  FapTrack track;
  track.name = std::string(200, 'n');
  track.fps = 0.30000000000000004;
  track.frames.resize(1);
  const std::string text = WriteFapText(track);
  EXPECT_LT(text.find('\n'), 78u);
}

TEST(FapWrite, WholeRatesAreWrittenAsIntegers) {
  for (const double fps : {25.0, 30.0, 1.0, 240.0}) {
    FapTrack track;
    track.fps = fps;
    track.frames.resize(1);
    const std::string header = WriteFapText(track).substr(0, WriteFapText(track).find('\n'));
    EXPECT_EQ(header, "2.1 fba " + std::to_string(static_cast<int>(fps)) + " 1");
    EXPECT_TRUE(FapPlayerWarnings(track, "t.fap", "--fps").empty());
  }
}

bool AnyContains(const std::vector<std::string>& lines, const std::string& needle) {
  for (const std::string& l : lines)
    if (l.find(needle) != std::string::npos) return true;
  return false;
}

TEST(FapWrite, PlayerWarningsNameThePlayersAndTheOption) {
  FapTrack track;
  track.frames.resize(3);
  for (size_t i = 0; i < 3; ++i) track.frames[i].frame_number = static_cast<int64_t>(i);
  for (const double fps : {12.5, 30000.0 / 1001.0, 0.5}) {
    track.fps = fps;
    const auto w = FapPlayerWarnings(track, "out.fap", "--fps RATE");
    ASSERT_EQ(w.size(), 1u) << fps;
    EXPECT_EQ(w[0].find("out.fap: frame rate "), 0u) << w[0];
    EXPECT_TRUE(AnyContains(w, "Greta")) << w[0];
    EXPECT_TRUE(AnyContains(w, "Xface truncates it to " + std::to_string(static_cast<int>(fps)))) << w[0];
    EXPECT_TRUE(AnyContains(w, "--fps RATE")) << w[0];
  }
  track.fps = 25;
  EXPECT_TRUE(FapPlayerWarnings(track, "out.fap", "--fps").empty());
  track.frames[2].frame_number = 7;  // a gap
  EXPECT_TRUE(AnyContains(FapPlayerWarnings(track, "out.fap", "--fps"), "frame 2 is numbered 7"));
  track.frames[0].frame_number = 1;  // 1-based
  EXPECT_TRUE(AnyContains(FapPlayerWarnings(track, "out.fap", "--fps"), "frame 0 is numbered 1"));
}

TEST(FapWrite, LongTrackWarnings) {
  FapTrack track;
  track.frames.resize(8001);
  for (size_t i = 0; i < track.frames.size(); ++i) track.frames[i].frame_number = static_cast<int64_t>(i);
  EXPECT_TRUE(FapPlayerWarnings(track, "t.fap", "--fps").empty());  // Greta's arrays only hold FAP 1/2
  track.frames[7999].mask.set(0);
  EXPECT_TRUE(FapPlayerWarnings(track, "t.fap", "--fps").empty());  // frame 7999 still fits
  track.frames[8000].mask.set(1);
  EXPECT_TRUE(AnyContains(FapPlayerWarnings(track, "t.fap", "--fps"), "frame 8000 carries FAP 1/2: Greta"));
  track.frames.resize(65536);
  for (size_t i = 0; i < track.frames.size(); ++i) track.frames[i].frame_number = static_cast<int64_t>(i);
  EXPECT_TRUE(AnyContains(FapPlayerWarnings(track, "t.fap", "--fps"), "65536 frames: VREng"));
  track.frames.resize(65535);
  EXPECT_FALSE(AnyContains(FapPlayerWarnings(track, "t.fap", "--fps"), "VREng"));
}

TEST(FapWrite, ReadWriteReadIsIdentityAndVersionBecomes21) {
  const auto first = ReadOk("2.0 old 7.5 1\n" + Mask({5}) + "\n9 -3\n");
  const std::string text = WriteFapText(first.track);
  const auto second = ReadOk(text);
  FapTrack expected = first.track;
  expected.version = "2.1";
  EXPECT_EQ(second.track, expected);
  EXPECT_EQ(WriteFapText(second.track), text);
}

TEST(FapWrite, FrameRatesReadBackExactly) {
  for (double fps : {25.0, 29.97, 30000.0 / 1001.0, 1.0 / 3.0, 0.1, 999.999999}) {
    FapTrack track;
    track.fps = fps;
    track.frames.resize(1);
    EXPECT_EQ(ReadOk(WriteFapText(track)).track.fps, fps);
  }
}

TEST(FapWrite, EmptyNameAndLineBreaksInNames) {
  FapTrack track;
  track.name = "";
  track.frames.resize(1);
  EXPECT_EQ(ReadOk(WriteFapText(track)).track.name, "fba");
  track.name = " two\nlines\r ";
  EXPECT_EQ(ReadOk(WriteFapText(track)).track.name, "_two_lines__");
}

}  // namespace
}  // namespace fba
