// Output limits (AnalysisOptions::fap_limits) and the CLI's default of limiting the estimates to
// the ranges the synthesis profiles allow (synthesis/profile.h ProfileFapRange):
//  * a value beyond its limit is set to it, on both methods, counted with the raw extremes, and
//    the rounded track stays inside a limit that is not an integer; FAPs without a limit keep
//    their estimates;
//  * fba analyze / fba recognize IN.csv limit by default with one warning line naming the file
//    and the FAPs, and --no-clamp keeps the raw estimates;
//  * every corpus landmark file's output lies inside the ranges (with info / encode / render in
//    cli_analysis_test.cpp).
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "analysis_test_util.h"
#include "fba/analysis/analyze.h"
#include "fba/analysis/landmark_csv.h"
#include "fba/fap_file.h"
#include "synthesis/profile.h"
#include "test_support.h"

namespace fba::analysis {
namespace {

const render::FaceModel& Model() {
  static const render::FaceModel model = render::DefaultFace();
  return model;
}

// The inner brows raised by `high` on frames 1-3 and by 50 on frames 4-5; frame 0 neutral.
FapFrame Brows(double value) {
  FapFrame f;
  f.set(31, static_cast<int32_t>(value));
  f.set(32, static_cast<int32_t>(value));
  return f;
}

PointTrack BrowTrack(double high) {
  PointTrack track;
  track.dimensions = 3;
  track.source = "brows.csv";
  for (int i = 0; i <= 5; ++i) {
    PointFrame f;
    f.frame_number = i;
    f.points = testing::PosedFeaturePoints(Model(), i == 0 ? FapFrame{} : Brows(i <= 3 ? high : 50));
    track.frames.push_back(f);
  }
  return track;
}

TEST(FapLimits, AValueBeyondItsLimitIsSetToItAndCountedOnBothMethods) {
  for (Method method : {Method::kFit, Method::kTable2}) {
    SCOPED_TRACE(std::string(MethodName(method)));
    AnalysisOptions options;
    options.method = method;
    options.neutral_frame = 0;
    options.model = &Model();
    const auto raw = AnalyzeTrack(BrowTrack(200), options);
    ASSERT_TRUE(raw.ok()) << raw.status().message();
    EXPECT_GT(raw->values[1][31 - 1], 150);  // the points say so
    EXPECT_EQ(raw->limited[31 - 1].values, 0);

    options.fap_limits[31 - 1] = FapLimit{-100.5, 100.5};
    const auto r = AnalyzeTrack(BrowTrack(200), options);
    ASSERT_TRUE(r.ok()) << r.status().message();
    const LimitedFap& l = r->limited[31 - 1];
    EXPECT_EQ(l.values, 3);  // frames 1-3; frames 4-5 (50) are inside
    EXPECT_DOUBLE_EQ(l.raw_max, std::max({raw->values[1][30], raw->values[2][30], raw->values[3][30]}));
    for (int i = 1; i <= 3; ++i) {
      EXPECT_DOUBLE_EQ(r->values[static_cast<size_t>(i)][31 - 1], 100.5);
      EXPECT_EQ(r->track.frames[static_cast<size_t>(i)].value(31), 100);  // rounded inside the limit
      EXPECT_EQ(r->track.frames[static_cast<size_t>(i)].value(32), raw->track.frames[static_cast<size_t>(i)].value(32));
    }
    for (int i = 4; i <= 5; ++i)
      EXPECT_EQ(r->track.frames[static_cast<size_t>(i)].value(31), raw->track.frames[static_cast<size_t>(i)].value(31));
    for (int fap = 1; fap <= kNumFaps; ++fap)
      if (fap != 31) {
        EXPECT_EQ(r->limited[static_cast<size_t>(fap - 1)].values, 0) << fap;
      }
  }
}

TEST(FapLimits, ALimitMustBeAnInterval) {
  AnalysisOptions options;
  options.neutral_frame = 0;
  options.fap_limits[4 - 1] = FapLimit{10, -10};
  const auto r = AnalyzeTrack(BrowTrack(200), options);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("FAP 4"), std::string::npos) << r.status().message();
}

// A .fap with the outer brows far beyond the synthesis profiles' +-105 / +-114 ENS, rendered to
// points: fba analyze limits them by default and says so once; --no-clamp keeps them.
TEST(FapLimitsCli, AnalyzeLimitsByDefaultWarnsOnceAndNoClampKeepsTheRawValues) {
  testing::TempDir tmp;
  FapTrack track;
  track.fps = 25;
  for (int i = 0; i < 6; ++i) {
    FapFrame f;
    f.frame_number = i;
    if (i > 0) {
      f.set(35, 300);
      f.set(36, 300);
    }
    track.frames.push_back(f);
  }
  const std::string fap = tmp.file("brows.fap"), points = tmp.file("brows_points.csv");
  {
    std::ofstream out(fap);
    out << WriteFapText(track);
  }
  const auto render = testing::RunCli("render '" + fap + "' -o '" + tmp.file("v.y4m") + "' --size 64x64 --points-out '" +
                                      points + "'");
  ASSERT_EQ(render.exit_code, 0) << render.err;

  const std::string limited = tmp.file("limited.fap"), raw = tmp.file("raw.fap");
  const auto a = testing::RunCli("analyze '" + points + "' --neutral 0 -o '" + limited + "'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto range35 = synthesis::ProfileFapRange(35), range36 = synthesis::ProfileFapRange(36);
  ASSERT_TRUE(range35 && range36);
  const auto out = ReadFapFile(limited);
  ASSERT_TRUE(out.ok()) << out.status().message();
  for (size_t i = 1; i < out->track.frames.size(); ++i) {
    EXPECT_EQ(out->track.frames[i].value(35), static_cast<int32_t>(range35->high));
    EXPECT_EQ(out->track.frames[i].value(36), static_cast<int32_t>(range36->high));
  }
  // One warning line: the file, the FAPs with their counts and ranges, and the way out.
  size_t lines = 0;
  for (size_t p = a.err.find("synthesis profiles allow"); p != std::string::npos;
       p = a.err.find("synthesis profiles allow", p + 1))
    ++lines;
  EXPECT_EQ(lines, 1u) << a.err;
  for (const std::string& text : std::vector<std::string>{points + ": 10 estimated values", "FAP 35 raise_l_o_eyebrow 5 (up to ",
                                 "range [-105, 105])", "FAP 36 raise_r_o_eyebrow 5", "--no-clamp keeps the raw estimates"})
    EXPECT_NE(a.err.find(text), std::string::npos) << text << "\n" << a.err;

  const auto b = testing::RunCli("analyze '" + points + "' --neutral 0 --no-clamp -o '" + raw + "'");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(b.err.find("synthesis profiles allow"), std::string::npos) << b.err;
  const auto kept = ReadFapFile(raw);
  ASSERT_TRUE(kept.ok());
  for (size_t i = 1; i < kept->track.frames.size(); ++i) {
    EXPECT_NEAR(kept->track.frames[i].value(35), 300, 1);
    EXPECT_NEAR(kept->track.frames[i].value(36), 300, 1);
  }

  // fba recognize IN.csv analyses with the same options and says the same.
  const auto rec = testing::RunCli("recognize '" + points + "' --neutral 0");
  EXPECT_EQ(rec.exit_code, 0) << rec.err;
  EXPECT_NE(rec.err.find(points + ": 10 estimated values"), std::string::npos) << rec.err;
  const auto rec_raw = testing::RunCli("recognize '" + points + "' --neutral 0 --no-clamp");
  EXPECT_EQ(rec_raw.exit_code, 0) << rec_raw.err;
  EXPECT_EQ(rec_raw.err.find("synthesis profiles allow"), std::string::npos) << rec_raw.err;
}

// Every landmark file of the corpus, as fba analyze writes it by default (both methods, and
// OpenFace's 2-D landmarks too): every estimated FAP inside the synthesis profiles' ranges.
TEST(FapLimitsCli, EveryCorpusLandmarkFileIsWrittenInsideTheRanges) {
  FBA_REQUIRE_SHARED();
  testing::TempDir tmp;
  int tracks = 0;
  for (const char* name : {"openface/OpenFace_Test.csv", "py-feat/001.csv", "py-feat/002.csv"}) {
    const std::string in = (testing::CorpusDir() / "landmarks" / name).string();
    for (const char* flags : {"--method fit", "--method table2", "--method fit --2d", "--method table2 --2d"}) {
      if (std::string(name).rfind("py-feat", 0) == 0 && std::string(flags).find("--2d") != std::string::npos) continue;
      const std::string fap = tmp.file("t.fap");
      const auto a = testing::RunCli("analyze '" + in + "' -o '" + fap + "' " + flags);
      ASSERT_EQ(a.exit_code, 0) << name << " " << flags << ": " << a.err;
      const auto track = ReadFapFile(fap);
      ASSERT_TRUE(track.ok()) << track.status().message();
      for (const FapFrame& f : track->track.frames)
        for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
          const auto range = synthesis::ProfileFapRange(n);
          if (!range || !f.mask.test(static_cast<size_t>(n - 1))) continue;
          EXPECT_GE(f.value(n), range->low) << name << " " << flags << " frame " << f.frame_number << " FAP " << n;
          EXPECT_LE(f.value(n), range->high) << name << " " << flags << " frame " << f.frame_number << " FAP " << n;
        }
      ++tracks;
    }
  }
  EXPECT_EQ(tracks, 8);
}

}  // namespace
}  // namespace fba::analysis
