// `fba analyze` and `fba render --points-out` from the command line: the round trip
// synth -> render points -> analyze, the corpus's tracker files through info / encode / render,
// one-line errors that leave nothing behind, --list-faps.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fba/fap_file.h"
#include "fba/track_metrics.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;
using testing::TempDir;

std::string Q(const std::string& s) { return "'" + s + "'"; }

TEST(CliAnalyze, SynthRenderPointsAnalyzeGivesTheSynthesisedTrackBack) {
  TempDir tmp;
  const std::string fap = tmp.file("surprise.fap"), points = tmp.file("points.csv"), back = tmp.file("back.fap");
  ASSERT_EQ(RunCli("synth --emotion surprise --duration 1.2 --blinks --seed 4 -o " + Q(fap)).exit_code, 0);
  const auto render = RunCli("render " + Q(fap) + " -o " + Q(tmp.file("v.y4m")) + " --size 96x96 --points-out " + Q(points));
  ASSERT_EQ(render.exit_code, 0) << render.err;
  for (const char* method : {"fit", "table2"}) {
    const auto r = RunCli("analyze " + Q(points) + " -o " + Q(back) + " --neutral 0 --method " + method);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("neutral     frame 0 (named)"), std::string::npos) << r.out;
    // A range of frames: their mean, each aligned to the first, is the reference.
    const auto range = RunCli("analyze " + Q(points) + " -o " + Q(tmp.file("range.fap")) + " --neutral 0-2 --method " + method);
    ASSERT_EQ(range.exit_code, 0) << range.err;
    EXPECT_NE(range.out.find("neutral     frames 0-2 (named): the mean of 3 frames"), std::string::npos) << range.out;
    const auto a = ReadFapFile(fap), b = ReadFapFile(back);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(b->track.frames.size(), a->track.frames.size());
    EXPECT_DOUBLE_EQ(b->track.fps, 25);
    const TrackError e = CompareTracks(a->track, b->track);
    if (std::string(method) == "fit") {
      // Rounded to integers on both sides: at most one unit apart.
      for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
        if (e.per_fap[static_cast<size_t>(n - 1)].active) {
          EXPECT_LE(e.per_fap[static_cast<size_t>(n - 1)].max_abs, 1) << n;
        }
      }
    } else {
      EXPECT_LE(e.per_fap[35 - 1].max_abs, 5);  // raise_l_o_eyebrow: a distance Table 2 measures as it is
    }
  }
}

TEST(CliAnalyze, PointsOutCarriesModelUnitsAndPixels) {
  TempDir tmp;
  const std::string fap = tmp.file("j.fap"), points = tmp.file("p.csv");
  ASSERT_EQ(RunCli("synth --emotion joy --duration 0.2 -o " + Q(fap)).exit_code, 0);
  ASSERT_EQ(RunCli("render " + Q(fap) + " -o " + Q(tmp.file("v.y4m")) + " --size 64x48 --points-out " + Q(points)).exit_code, 0);
  std::ifstream in(points);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header, "frame,time,point,x,y,z,px,py");
  EXPECT_EQ(first.rfind("0,0,2.1,", 0), 0u) << first;
  const auto two_d = RunCli("analyze " + Q(points) + " --2d -o " + Q(tmp.file("b.fap")) + " --neutral 0");
  EXPECT_EQ(two_d.exit_code, 0) << two_d.err;
  EXPECT_NE(two_d.out.find("2-D image pixels"), std::string::npos) << two_d.out;
}

TEST(CliAnalyze, EveryCorpusLandmarkFileGivesATrackInfoEncodeAndRenderAccept) {
  FBA_REQUIRE_SHARED();
  TempDir tmp;
  int files = 0;
  for (const char* name : {"openface/OpenFace_Test.csv", "py-feat/001.csv", "py-feat/002.csv"}) {
    const std::string in = (testing::CorpusDir() / "landmarks" / name).string();
    for (const char* method : {"fit", "table2"}) {
      const std::string fap = tmp.file("t.fap"), fba = tmp.file("t.fba");
      const auto a = RunCli("analyze " + Q(in) + " -o " + Q(fap) + " --method " + method);
      ASSERT_EQ(a.exit_code, 0) << name << ": " << a.err;
      EXPECT_EQ(RunCli("info " + Q(fap)).exit_code, 0) << name;
      const auto e = RunCli("encode " + Q(fap) + " -o " + Q(fba));
      EXPECT_EQ(e.exit_code, 0) << name << ": " << e.err;
      // The stream decodes and plays (one track per file is enough to show it).
      if (std::string(method) == "fit") {
        const auto r = RunCli("render " + Q(fba) + " -o " + Q(tmp.file("frames/")) + " --size 32x32 --frames 2");
        EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
      }
      ++files;
    }
  }
  EXPECT_EQ(files, 6);
}

TEST(CliAnalyze, BadInputIsOneLineAndWritesNothing) {
  TempDir tmp;
  const std::string bad = tmp.file("bad.csv"), out = tmp.file("out.fap");
  {
    std::ofstream f(bad);
    f << "frame,point,x,y\n0,3.5,1,2\n0,3.6,x,2\n";
  }
  const auto r = RunCli("analyze " + Q(bad) + " -o " + Q(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fba: " + bad + ":3: column 'x': expected a finite number, found 'x'\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  const auto missing = RunCli("analyze " + Q(tmp.file("none.csv")) + " -o " + Q(out));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(RunCli("analyze " + Q(bad)).exit_code, 1);  // no -o
  const auto neutral = RunCli("analyze " + Q(bad) + " -o " + Q(out) + " --neutral abc");
  EXPECT_EQ(neutral.exit_code, 1);
  EXPECT_NE(neutral.err.find("expected a frame number, FIRST-LAST or 'template'"), std::string::npos);
  for (const char* range : {"5-2", "1-x", "3-", "-"}) {
    const auto bad_range = RunCli("analyze " + Q(bad) + " -o " + Q(out) + " --neutral " + range);
    EXPECT_EQ(bad_range.exit_code, 1) << range;
    EXPECT_TRUE(!bad_range.err.empty() && bad_range.err.find('\n') == bad_range.err.size() - 1) << bad_range.err;
    EXPECT_NE(bad_range.err.find(std::string("--neutral '") + range + "'"), std::string::npos) << bad_range.err;
  }
  EXPECT_EQ(RunCli("analyze " + Q(bad) + " -o " + Q(out) + " --method magic").exit_code, 2);  // CLI11 usage error
}

TEST(CliAnalyze, ListFapsNamesWhatEachMethodEstimates) {
  const auto r = RunCli("analyze --list-faps");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* text : {"table2 68pt 3-D", "fit 68pt 2-D", "fit model 3-D", "stretch_l_cornerlip_o", "thrust_jaw", "total"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
}

}  // namespace
}  // namespace fba
