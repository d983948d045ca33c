// The .bap reader and writer on small synthetic files: every dialect of fba-bap.md §7, values kept
// as written with their unit recorded, the writer's unit conversions, the tolerated quirks with
// their warnings, and the round trips of each dialect.
#include "fba/bap_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "bap_text_util.h"

namespace fba {
namespace {

using bap_test::Mask;
using bap_test::Named;

BapReadResult ReadOk(const std::string& text, BapReadOptions options = Named("t.bap")) {
  auto r = ReadBapText(text, options);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? std::move(r).value() : BapReadResult{};
}

std::string WriteOk(const BapTrack& track, const BapWriteOptions& options = {}) {
  auto w = WriteBapText(track, options);
  EXPECT_TRUE(w.ok()) << w.status().message();
  return w.ok() ? w->text : std::string();
}

BapWriteOptions Dialect(BapDialect d) {
  BapWriteOptions o;
  o.dialect = d;
  return o;
}

// A track with rotations, a translation, a finger and (optionally) an extension BAP, frame
// numbers with a gap, a frame with an empty mask and values at awkward magnitudes.
BapTrack SampleTrack(bool with_extension) {
  BapTrack t;
  t.name = "sample";
  t.fps = 15;
  const int32_t values[] = {0, 1, -1, 314159, -314159, 97265, -3, 2};
  for (int i = 0; i < 8; ++i) {
    BapFrame f;
    f.frame_number = i < 4 ? i : i + 10;
    if (i != 5) {
      f.set(32, values[i]);
      f.set(39, -values[(i + 3) % 8]);
      f.set(181, 90 - 20 * i);
      f.set(186, values[(i + 1) % 8]);
      if (i % 2 == 0) f.set(150, 1000 * i + 7);
      if (with_extension) f.set(250, -1860 + i);
    }
    t.frames.push_back(f);
  }
  return t;
}

TEST(BapRead, Vreng31FileIsReadAsWritten) {
  const std::string text = "3.1 yes.bap 10 2\n" + Mask({51}) + "\n0 -63000\n" + Mask({51}) + "\n1 63000\n";
  const BapReadResult r = ReadOk(text);
  ASSERT_EQ(r.track.frames.size(), 2u);
  EXPECT_EQ(r.track.name, "yes.bap");
  EXPECT_EQ(r.track.fps, 10);
  EXPECT_EQ(r.declared_frames, 2);
  EXPECT_EQ(r.track.frames[0].value(51), -63000);
  EXPECT_EQ(r.track.frames[1].value(51), 63000);
  EXPECT_EQ(r.track.frames[1].mask.count(), 1u);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.layout, (BapLayout{"3.1", 186, BapAngleUnit::kRadian1e5, false, false}));
  EXPECT_EQ(DescribeBapLayout(r.layout), "Visage/VREng 3.1, 186 mask entries, angles in 1e-5 rad");
  EXPECT_EQ(r.angle_unit_source, "version 3.1");
}

TEST(BapRead, Version32RotationsAreKeptAsWrittenInHalfTurns) {
  // sit.bap's last frame: knees at 50000 (90 degrees in VREng's 3.2 unit), root at -90/90.
  const std::string body = Mask({4, 10, 181, 182}) + "\n18 -50000 50000 -90 90\n";
  const BapReadResult r = ReadOk("3.2 sit.bap 10 1\n" + body);
  const BapFrame& f = r.track.frames.at(0);
  EXPECT_EQ(f.value(4), -50000);  // as written: the unit is metadata
  EXPECT_EQ(f.value(10), 50000);
  EXPECT_EQ(f.value(181), -90);
  EXPECT_EQ(f.value(182), 90);
  EXPECT_EQ(r.track.angle_unit, BapAngleUnit::kHalfTurn1e5);
  EXPECT_EQ(r.layout.angle_unit, BapAngleUnit::kHalfTurn1e5);
  EXPECT_NEAR(BapRadians(r.track, f, 10), std::numbers::pi / 2, 1e-12);  // 90 degrees
  EXPECT_NEAR(BapDegrees(4, f.value(4), r.track.angle_unit), -90.0, 1e-9);
  EXPECT_TRUE(std::isnan(BapRadians(r.track, f, 181)));  // a translation is no angle
  EXPECT_EQ(r.angle_unit_source, "version 3.2, VREng's convention");
  EXPECT_EQ(DescribeBapLayout(r.layout), "VREng 3.2, 186 mask entries, angles in 100000 = 180 deg");

  BapReadOptions raw = Named("t.bap");
  raw.angle_unit = BapAngleUnit::kRadian1e5;
  const BapReadResult as_is = ReadOk("3.2 sit.bap 10 1\n" + body, raw);
  EXPECT_EQ(as_is.track.frames.at(0), f);  // the same numbers, another unit
  EXPECT_EQ(as_is.track.angle_unit, BapAngleUnit::kRadian1e5);
  EXPECT_EQ(as_is.angle_unit_source, "option");

  const BapReadResult commented = ReadOk("# Angle unit: 1e-5 rad\n3.2 sit.bap 10 1\n" + body);
  EXPECT_EQ(commented.track.frames.at(0).value(10), 50000);
  EXPECT_EQ(commented.track.angle_unit, BapAngleUnit::kRadian1e5);
  EXPECT_EQ(commented.angle_unit_source, "comment on line 1");
  EXPECT_TRUE(commented.layout.unit_comment);
  EXPECT_TRUE(commented.warnings.empty());

  // A 3.1 file can say that it is in half turns too.
  const BapReadResult half = ReadOk("# angle unit: 100000 = 180 deg\n3.1 x 10 1\n" + body);
  EXPECT_EQ(half.track.frames.at(0).value(10), 50000);
  EXPECT_EQ(half.track.angle_unit, BapAngleUnit::kHalfTurn1e5);
}

TEST(BapUnits, RadiansAndConversions) {
  EXPECT_NEAR(BapRadians(32, 314159, BapAngleUnit::kRadian1e5), 3.14159, 1e-12);
  EXPECT_NEAR(BapRadians(32, 100000, BapAngleUnit::kHalfTurn1e5), std::numbers::pi, 1e-12);
  EXPECT_NEAR(BapDegrees(184, -50000, BapAngleUnit::kHalfTurn1e5), -90.0, 1e-9);
  EXPECT_TRUE(std::isnan(BapRadians(250, 5, BapAngleUnit::kRadian1e5)));  // extension BAP
  EXPECT_EQ(ConvertBapValue(10, 50000, BapAngleUnit::kHalfTurn1e5, BapAngleUnit::kRadian1e5), 157080);
  EXPECT_EQ(ConvertBapValue(10, 157080, BapAngleUnit::kRadian1e5, BapAngleUnit::kHalfTurn1e5), 50000);
  EXPECT_EQ(ConvertBapValue(181, -90, BapAngleUnit::kHalfTurn1e5, BapAngleUnit::kRadian1e5), -90);  // translation
  EXPECT_EQ(ConvertBapValue(250, 7, BapAngleUnit::kRadian1e5, BapAngleUnit::kHalfTurn1e5), 7);
  EXPECT_EQ(ConvertBapValue(32, 700000000, BapAngleUnit::kHalfTurn1e5, BapAngleUnit::kRadian1e5), std::nullopt);
  EXPECT_EQ(ConvertBapValue(32, std::numeric_limits<int32_t>::min(), BapAngleUnit::kRadian1e5,
                            BapAngleUnit::kHalfTurn1e5),
            -683565276);
  for (BapAngleUnit u : {BapAngleUnit::kRadian1e5, BapAngleUnit::kHalfTurn1e5}) {
    EXPECT_EQ(BapAngleUnitByName(BapAngleUnitName(u)), u);
    EXPECT_EQ(BapAngleUnitByName(BapAngleUnitOption(u)), u);
  }
  EXPECT_FALSE(BapAngleUnitByName("deg").has_value());
}

TEST(BapRead, GretaFileWithAStaleHeaderAndShiftedFrameNumbers) {
  const std::string text = "2.1 Salutation_1 25 1\n" + Mask({}, 295, true) + "\n4 \n" + Mask({32, 33, 180}, 295, true) +
                           "\n5 -18136 -19452 66000 \n" + Mask({32}, 295, true) + "\n30 7 \n";
  const BapReadResult r = ReadOk(text);
  ASSERT_EQ(r.track.frames.size(), 3u);
  EXPECT_EQ(r.track.frames[0].frame_number, 4);
  EXPECT_TRUE(r.track.frames[0].mask.none());
  EXPECT_EQ(r.track.frames[1].value(180), 66000);
  EXPECT_EQ(r.track.frames[2].frame_number, 30);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "t.bap:1: header declares 1 frames, the file has 3; keeping the 3 present");
  EXPECT_EQ(r.layout, (BapLayout{"2.1", 295, BapAngleUnit::kRadian1e5, true, false}));
  EXPECT_EQ(DescribeBapLayout(r.layout), "Greta 2.1, 295 mask entries, angles in 1e-5 rad, trailing blanks");
}

TEST(BapRead, FullMasksCarryExtensionBapsUnconverted) {
  const std::string text = "3.2 bonjour.bap 15 1\n" + Mask({32, 187, 296}, 296) + "\n0 100000 -5 1860\n";
  const BapReadResult r = ReadOk(text);
  const BapFrame& f = r.track.frames.at(0);
  EXPECT_EQ(f.value(32), 100000);  // 180 degrees in the file's half turns
  EXPECT_EQ(r.track.angle_unit, BapAngleUnit::kHalfTurn1e5);
  EXPECT_EQ(f.value(187), -5);
  EXPECT_EQ(f.value(296), 1860);
  EXPECT_EQ(r.layout.mask_entries, 296);
  EXPECT_EQ(DescribeBapLayout(r.layout), "Visage 3.2, 296 mask entries, angles in 100000 = 180 deg");
}

TEST(BapRead, CommentsBlankLinesLineEndsTabsAndSigns) {
  const std::string lf = "# bap 186 RT_BODY_TILT\n\n3.1 quirks 10 3\n" + Mask({184, 185}) + "\n# between mask and values\n" +
                         "0\t-0\t+5\t\n\n" + Mask({184}) + "   \n1 -7\n#\n" + Mask({}) + "\n2";  // no final newline
  const BapReadResult r = ReadOk(lf);
  ASSERT_EQ(r.track.frames.size(), 3u);
  EXPECT_EQ(r.track.frames[0].value(184), 0);
  EXPECT_EQ(r.track.frames[0].value(185), 5);
  EXPECT_EQ(r.track.frames[1].value(184), -7);
  EXPECT_EQ(r.track.frames[2].frame_number, 2);
  EXPECT_TRUE(r.warnings.empty());

  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const BapReadResult with_crlf = ReadOk("\xEF\xBB\xBF" + crlf);
  EXPECT_EQ(with_crlf.track, r.track);
  EXPECT_TRUE(with_crlf.warnings.empty());
}

TEST(BapRead, UnusualMaskLengthsAndVersionsAreReadWithWarnings) {
  // VREng's history has 184- and 188-entry masks; a file may mix lengths.
  const std::string text = "3.0 old 25 3\n" + Mask({1, 184}, 184) + "\n0 1 2\n" + Mask({1}, 188) + "\n1 3\n" +
                           Mask({1, 190}, 296) + "\n2 4 5\n";
  const BapReadResult r = ReadOk(text);
  ASSERT_EQ(r.track.frames.size(), 3u);
  EXPECT_EQ(r.track.frames[0].value(184), 2);
  EXPECT_EQ(r.track.frames[2].value(190), 5);
  EXPECT_EQ(r.layout.mask_entries, 296);
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_NE(r.warnings[0].find("t.bap:1: unknown .bap version '3.0'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[1].find("t.bap:2: 184-entry mask line (known: 186, 295, 296)"), std::string::npos);
  EXPECT_NE(r.warnings[2].find("t.bap:4: mask lines change from 184 to 188 entries"), std::string::npos);
}

TEST(BapRead, OtherWarnings) {
  const std::string frames = Mask({1}) + "\n5 1\n" + Mask({1}) + "\n5 2\n";
  const BapReadResult r = ReadOk("# angle unit: furlongs\n# angle unit: 1e-5 rad\n# angle unit: halfturn\n3.2 x 25 2\n" + frames);
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_NE(r.warnings[0].find("t.bap:1: unknown angle unit 'furlongs'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[1].find("t.bap:3: a second angle unit comment disagrees with the one on line 2"),
            std::string::npos) << r.warnings[1];
  EXPECT_NE(r.warnings[2].find("t.bap:8: frame number 5 does not follow 5"), std::string::npos) << r.warnings[2];
  EXPECT_EQ(r.layout.angle_unit, BapAngleUnit::kRadian1e5);
  EXPECT_EQ(r.track.frames[1].value(1), 2);
}

TEST(BapRead, EmptyTrack) {
  const BapReadResult r = ReadOk("3.1 nothing 25 0\n");
  EXPECT_TRUE(r.track.frames.empty());
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.track.name, "nothing");
}

TEST(BapWrite, CanonicalIsVersion31WithoutExtensionBaps) {
  const BapTrack t = SampleTrack(false);
  const std::string text = WriteOk(t);
  EXPECT_EQ(text.substr(0, text.find('\n')), "3.1 sample 15 8");
  const size_t second = text.find('\n') + 1;
  EXPECT_EQ(text.substr(second, text.find('\n', second) - second), Mask({32, 39, 150, 181, 186}));
  EXPECT_NE(text.find("\n0 0 -314159 7 90 1\n"), std::string::npos) << text.substr(0, 500);
  EXPECT_EQ(text.find("# "), std::string::npos);
  EXPECT_EQ(text.find(" \n"), std::string::npos);  // no trailing blanks
  EXPECT_EQ(text.back(), '\n');
}

TEST(BapWrite, CanonicalWithExtensionBapsIsVersion32WithAUnitComment) {
  const std::string text = WriteOk(SampleTrack(true));
  EXPECT_EQ(text.substr(0, text.find("\n3.2 sample 15 8\n")), "# angle unit: 1e-5 rad");
  const BapReadResult back = ReadOk(text);
  EXPECT_EQ(back.layout.mask_entries, 296);
  EXPECT_EQ(back.angle_unit_source, "comment on line 1");
}

TEST(BapWrite, CanonicalKeepsAHalfTurnTrackInVersion32) {
  BapTrack t = SampleTrack(false);
  t.angle_unit = BapAngleUnit::kHalfTurn1e5;
  const std::string text = WriteOk(t);
  EXPECT_EQ(text.substr(0, text.find('\n')), "3.2 sample 15 8");  // VREng's own layout, values as they are
  EXPECT_NE(text.find("\n0 0 -314159 7 90 1\n"), std::string::npos) << text.substr(0, 500);
  EXPECT_EQ(ReadOk(text).track, t);
  t = SampleTrack(true);
  t.angle_unit = BapAngleUnit::kHalfTurn1e5;
  const std::string full = WriteOk(t);
  EXPECT_EQ(full.substr(0, full.find("\n3.2 sample 15 8\n")), "# angle unit: 100000 = 180 deg");
  EXPECT_EQ(ReadOk(full).track, t);
}

TEST(BapWrite, EveryDialectRoundTripsATrack) {
  for (BapAngleUnit unit : {BapAngleUnit::kRadian1e5, BapAngleUnit::kHalfTurn1e5}) {
    for (bool extension : {false, true}) {
      BapTrack t = SampleTrack(extension);
      t.angle_unit = unit;
      for (BapDialect d : {BapDialect::kCanonical, BapDialect::kVisage, BapDialect::kGreta, BapDialect::kVreng}) {
        SCOPED_TRACE(std::string(BapDialectName(d)) + (extension ? " with extension" : "") + " from " +
                     std::string(BapAngleUnitName(unit)));
        BapWriteOptions o = Dialect(d);
        o.drop_unwritable = true;  // vreng cannot hold BAP 250
        auto written = WriteBapText(t, o);
        ASSERT_TRUE(written.ok()) << written.status().message();
        const BapReadResult back = ReadOk(written->text);
        EXPECT_EQ(back.layout, LayoutForDialect(d, t));
        EXPECT_EQ(back.track.name, t.name);
        EXPECT_EQ(back.track.fps, t.fps);
        ASSERT_EQ(back.track.frames.size(), t.frames.size());
        BapTrack expected = t;
        if (d == BapDialect::kVreng)
          for (BapFrame& f : expected.frames) f.clear(250);
        if (back.track.angle_unit == unit) {
          EXPECT_EQ(back.track, expected);
          EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
          continue;
        }
        // Converted (vreng from 1e-5 rad, greta from half turns): the same angles, within 2
        // units of 1e-5 rad; half turns -> 1e-5 rad -> half turns is exact.
        for (size_t i = 0; i < t.frames.size(); ++i) {
          EXPECT_EQ(back.track.frames[i].mask, expected.frames[i].mask);
          EXPECT_EQ(back.track.frames[i].frame_number, t.frames[i].frame_number);
          for (int bap = 1; bap <= kNumStandardBaps; ++bap) {
            const auto again = ConvertBapValue(bap, back.track.frames[i].value(bap), back.track.angle_unit, unit);
            ASSERT_TRUE(again.has_value());
            const int tolerance = Bap(bap).kind == BapKind::kRotation && unit == BapAngleUnit::kRadian1e5 ? 2 : 0;
            EXPECT_LE(std::abs(*again - t.frames[i].value(bap)), tolerance) << bap;
          }
        }
      }
    }
  }
}

TEST(BapWrite, EachDialectReproducesAFileOfItsOwnLayout) {
  // file -> track -> file in the file's own layout is byte-identical, even for half turns.
  const std::string vreng = "3.2 hello.bap 15 2\n" + Mask({32, 181, 184}) + "\n0 4167 -90 -1\n" + Mask({}) + "\n1\n";
  const std::string greta = "2.1 Salutation_1 25 2\n" + Mask({}, 295, true) + "\n4 \n" + Mask({33, 295}, 295, true) +
                            "\n5 -19452 3 \n";
  const std::string epfl = "3.2 u_applause.TRK 25 1\n" + Mask({32, 33}, 296, true) + "\n0 -2777 -2777 \n";
  const std::string canonical = "3.1 clap 30 1\n" + Mask({32, 38}) + "\n0 -8726 8726\n";
  for (const std::string& text : {vreng, greta, epfl, canonical}) {
    SCOPED_TRACE(text.substr(0, text.find('\n')));
    const BapReadResult r = ReadOk(text);
    BapWriteOptions o;
    o.layout = r.layout;
    EXPECT_EQ(WriteOk(r.track, o), text);
  }
}

TEST(BapWrite, BapsADialectCannotHoldAreAnErrorOrDropped) {
  const BapTrack t = SampleTrack(true);
  auto vreng = WriteBapText(t, Dialect(BapDialect::kVreng));
  ASSERT_FALSE(vreng.ok());
  EXPECT_EQ(vreng.status().code(), StatusCode::kOutOfRange);
  EXPECT_EQ(vreng.status().message(),
            "frame 0 (number 0): BAP 250 (extensionBap250) is masked, but the vreng dialect holds BAPs 1..186 only");

  BapWriteOptions drop = Dialect(BapDialect::kVreng);
  drop.drop_unwritable = true;
  auto dropped = WriteBapText(t, drop);
  ASSERT_TRUE(dropped.ok());
  ASSERT_EQ(dropped->warnings.size(), 1u);
  EXPECT_EQ(dropped->warnings[0], "7 values of BAPs above 186 left out: the vreng dialect cannot hold them");

  BapTrack greta_track;
  greta_track.frames.resize(1);
  greta_track.frames[0].set(295, 1);
  EXPECT_TRUE(WriteBapText(greta_track, Dialect(BapDialect::kGreta)).ok());
  greta_track.frames[0].set(296, 1);
  auto greta = WriteBapText(greta_track, Dialect(BapDialect::kGreta));
  ASSERT_FALSE(greta.ok());
  EXPECT_NE(greta.status().message().find("BAP 296 (extensionBap296) is masked, but the greta dialect holds BAPs 1..295"),
            std::string::npos);
}

TEST(BapWrite, HeaderNamesBecomeOneShortToken) {
  BapTrack t = SampleTrack(false);
  t.name = "AU Interpolation\t2";
  auto w = WriteBapText(t);
  ASSERT_TRUE(w.ok());
  EXPECT_EQ(w->text.substr(0, w->text.find('\n')), "3.1 AU_Interpolation_2 15 8");
  ASSERT_EQ(w->warnings.size(), 1u);
  EXPECT_NE(w->warnings[0].find("header name written as 'AU_Interpolation_2'"), std::string::npos);

  t.name = std::string(200, 'n');
  const std::string text = WriteOk(t);
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header.size(), 78u);  // VREng's 80-byte header buffer holds the line, a space and a NUL
  EXPECT_EQ(ReadOk(text).track.name, std::string(78 - std::string("3.1  15 8").size(), 'n'));

  t.name.clear();
  EXPECT_EQ(WriteOk(t).substr(0, 12), "3.1 fba 15 8");
}

TEST(BapWrite, FrameRateAndLengthWarnings) {
  BapTrack t = SampleTrack(false);
  t.fps = 30;
  auto greta = WriteBapText(t, Dialect(BapDialect::kGreta));
  ASSERT_TRUE(greta.ok());
  ASSERT_EQ(greta->warnings.size(), 1u);
  EXPECT_EQ(greta->warnings[0], "Greta plays every .bap file at 25 fps; this track is 30 fps");

  t.fps = 12.5;
  auto canonical = WriteBapText(t);
  ASSERT_TRUE(canonical.ok());
  ASSERT_EQ(canonical->warnings.size(), 1u);
  EXPECT_EQ(canonical->warnings[0],
            "the frame rate 12.5 is not an integer: VREng and the reference encoder read 12 fps");
  EXPECT_EQ(ReadOk(canonical->text).track.fps, 12.5);  // written exactly all the same

  t.fps = 25;
  t.frames.back().frame_number = 70000;
  auto vreng = WriteBapText(t, Dialect(BapDialect::kVreng));
  ASSERT_TRUE(vreng.ok());
  ASSERT_EQ(vreng->warnings.size(), 1u);
  EXPECT_NE(vreng->warnings[0].find("16 bits"), std::string::npos);
  EXPECT_TRUE(WriteBapText(t, Dialect(BapDialect::kVisage))->warnings.empty());  // VREng cannot read 296 anyway
}

TEST(BapWrite, ConversionsAtTheInt32Edge) {
  BapTrack t;
  t.frames.resize(1);
  t.frames[0].set(32, std::numeric_limits<int32_t>::min());
  t.frames[0].set(33, std::numeric_limits<int32_t>::max());
  // 1e-5 rad -> half turns divides by pi: always fits.
  const BapReadResult back = ReadOk(WriteOk(t, Dialect(BapDialect::kVreng)));
  EXPECT_EQ(back.track.frames[0].value(32), -683565276);
  EXPECT_EQ(back.track.frames[0].value(33), 683565275);
  // Half turns -> 1e-5 rad multiplies: a value beyond int32 / pi is refused, naming it.
  t.angle_unit = BapAngleUnit::kHalfTurn1e5;
  auto greta = WriteBapText(t, Dialect(BapDialect::kGreta));
  ASSERT_FALSE(greta.ok());
  EXPECT_EQ(greta.status().code(), StatusCode::kOutOfRange);
  EXPECT_EQ(greta.status().message(),
            "frame 0 (number 0): BAP 32 (l_shoulder_flexion) = -2147483648 in 100000 = 180 deg leaves int32 in "
            "1e-5 rad");
  EXPECT_TRUE(WriteBapText(t).ok());  // canonical never converts
}

TEST(BapWrite, LayoutsAreChecked) {
  BapWriteOptions o;
  o.layout = BapLayout{"3 1", 186};
  EXPECT_EQ(WriteBapText(SampleTrack(false), o).status().code(), StatusCode::kInvalidArgument);
  o.layout = BapLayout{"3.1", 68};
  EXPECT_EQ(WriteBapText(SampleTrack(false), o).status().code(), StatusCode::kInvalidArgument);
  o.layout = BapLayout{"2.1", 186, BapAngleUnit::kHalfTurn1e5};
  const std::string text = WriteOk(SampleTrack(false), o);
  // A unit the version does not imply is stated, so that the file reads back right.
  EXPECT_EQ(text.rfind("# angle unit: 100000 = 180 deg\n2.1 sample", 0), 0u);
  EXPECT_EQ(ReadOk(text).layout.angle_unit, BapAngleUnit::kHalfTurn1e5);
}

TEST(BapDialects, NamesAndLayouts) {
  for (BapDialect d : {BapDialect::kCanonical, BapDialect::kVisage, BapDialect::kVreng, BapDialect::kGreta})
    EXPECT_EQ(BapDialectByName(BapDialectName(d)), d);
  EXPECT_FALSE(BapDialectByName("xface").has_value());
  EXPECT_EQ(BapDialectNames(), "canonical, visage, vreng, greta");
  const BapTrack t = SampleTrack(false);
  EXPECT_EQ(LayoutForDialect(BapDialect::kCanonical, t), (BapLayout{"3.1", 186, BapAngleUnit::kRadian1e5, false, false}));
  EXPECT_EQ(LayoutForDialect(BapDialect::kVisage, t), (BapLayout{"3.2", 296, BapAngleUnit::kRadian1e5, false, true}));
  EXPECT_EQ(LayoutForDialect(BapDialect::kVreng, t), (BapLayout{"3.2", 186, BapAngleUnit::kHalfTurn1e5, false, false}));
  EXPECT_EQ(LayoutForDialect(BapDialect::kGreta, t), (BapLayout{"2.1", 295, BapAngleUnit::kRadian1e5, true, false}));
  BapTrack half = t;
  half.angle_unit = BapAngleUnit::kHalfTurn1e5;
  EXPECT_EQ(LayoutForDialect(BapDialect::kCanonical, half),
            (BapLayout{"3.2", 186, BapAngleUnit::kHalfTurn1e5, false, false}));
  EXPECT_EQ(LayoutForDialect(BapDialect::kVisage, half), (BapLayout{"3.2", 296, BapAngleUnit::kHalfTurn1e5, false, true}));
  EXPECT_EQ(LayoutForDialect(BapDialect::kVreng, half), (BapLayout{"3.2", 186, BapAngleUnit::kHalfTurn1e5, false, false}));
  EXPECT_EQ(LayoutForDialect(BapDialect::kGreta, half), (BapLayout{"2.1", 295, BapAngleUnit::kRadian1e5, true, false}));
}

}  // namespace
}  // namespace fba
