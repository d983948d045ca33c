// `fba recognize IN.csv` and `fba analyze --send`, from the command line: a landmark CSV is
// analysed and then recognised as its .fap would be, and what Figure 1 sends is the estimate
// outside the recognised segments, a profile the recogniser itself recognises inside them, and
// moves no faster than the estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "csv_table.h"
#include "fba/fap_file.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;
using testing::TempDir;

std::string Q(const std::string& s) { return "'" + s + "'"; }

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// synth (anger between neutral stretches) -> render --points-out -> the points CSV.
struct AngerPoints {
  TempDir tmp;
  std::string fap = tmp.file("anger.fap"), points = tmp.file("points.csv");
  AngerPoints() {
    const std::string timeline = tmp.file("anger.timeline");
    std::ofstream(timeline) << "1.0 anger onset=0.3 apex=1.4 offset=0.3\nend 4\n";
    EXPECT_EQ(RunCli("synth " + Q(timeline) + " --seed 5 -o " + Q(fap)).exit_code, 0);
    const auto r = RunCli("render " + Q(fap) + " -o " + Q(tmp.file("v.y4m")) + " --size 64x64 --points-out " + Q(points));
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
};

std::vector<std::string> Column(const std::string& csv_path, const std::string& column) {
  const auto table = testing::ParseCsv(Slurp(csv_path));
  EXPECT_TRUE(table.has_value()) << csv_path;
  std::vector<std::string> out;
  if (table)
    for (const auto& row : table->rows) out.push_back(row.at(column));
  return out;
}

TEST(CliRecognizeLandmarks, APointsCsvIsAnalysedThenRecognisedLikeItsFapTrack) {
  AngerPoints in;
  const std::string from_fap = in.tmp.file("fap.csv"), from_points = in.tmp.file("points_report.csv");
  ASSERT_EQ(RunCli("recognize " + Q(in.fap) + " --report " + Q(from_fap)).exit_code, 0);
  const auto r = RunCli("recognize " + Q(in.points) + " --neutral 0 --report " + Q(from_points));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("analysed    " + in.points + ": feature-point CSV"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("majority label: anger"), std::string::npos) << r.out;
  const auto a = Column(from_fap, "label"), b = Column(from_points, "label");
  ASSERT_EQ(a.size(), 100u);
  ASSERT_EQ(b.size(), a.size());
  size_t same = 0;
  for (size_t i = 0; i < a.size(); ++i) same += a[i] == b[i];
  EXPECT_GE(same, 98u) << "the fit is exact on noise-free model points, up to rounding";
  // The analysis' options reach it: table2 estimates fewer FAPs, and still sees anger.
  const auto t2 = RunCli("recognize " + Q(in.points) + " --neutral 0 --method table2");
  ASSERT_EQ(t2.exit_code, 0) << t2.err;
  EXPECT_NE(t2.out.find("method table2, 22 FAPs estimated"), std::string::npos) << t2.out;
  EXPECT_NE(t2.out.find("majority label: anger"), std::string::npos) << t2.out;
  // Landmark errors are the reader's one line.
  const std::string bad = in.tmp.file("bad.csv");
  std::ofstream(bad) << "frame,point,x,y\n0,2.1,1,oops\n";
  const auto e = RunCli("recognize " + Q(bad));
  EXPECT_EQ(e.exit_code, 1);
  EXPECT_NE(e.err.find(bad + ":2:"), std::string::npos) << e.err;
}

TEST(CliRecognizeLandmarks, TheOpenFaceCorpusFileIsRecognised) {
  if (!testing::HaveShared()) GTEST_SKIP() << "no ../shared corpus";
  const std::string csv = (testing::CorpusDir() / "landmarks/openface/OpenFace_Test.csv").string();
  TempDir tmp;
  const std::string report = tmp.file("r.csv");
  const auto r = RunCli("recognize " + Q(csv) + " --report " + Q(report));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("OpenFace 2.x CSV"), std::string::npos) << r.out;
  EXPECT_EQ(Column(report, "label").size(), 100u);
}

TEST(CliAnalyzeSend, EstimatedIsTheEstimateAutoSendsARecognisableProfileInsideTheSegmentAndTheEstimateOutside) {
  AngerPoints in;
  const std::string plain = in.tmp.file("plain.fap"), estimated = in.tmp.file("estimated.fap"),
                    sent = in.tmp.file("auto.fap"), profile = in.tmp.file("profile.fap"),
                    report = in.tmp.file("report.csv"), sent_report = in.tmp.file("sent_report.csv");
  ASSERT_EQ(RunCli("analyze " + Q(in.points) + " --neutral 0 -o " + Q(plain)).exit_code, 0);
  ASSERT_EQ(RunCli("analyze " + Q(in.points) + " --neutral 0 --send estimated -o " + Q(estimated)).exit_code, 0);
  EXPECT_EQ(Slurp(estimated), Slurp(plain)) << "--send estimated is the default and writes the estimate";
  const auto r = RunCli("analyze " + Q(in.points) + " --neutral 0 --send auto -o " + Q(sent));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sent        auto: 1 recognised segment(s)"), std::string::npos) << r.out;
  ASSERT_EQ(RunCli("analyze " + Q(in.points) + " --neutral 0 --send profile -o " + Q(profile)).exit_code, 0);
  ASSERT_EQ(RunCli("recognize " + Q(plain) + " --report " + Q(report)).exit_code, 0);
  ASSERT_EQ(RunCli("recognize " + Q(sent) + " --report " + Q(sent_report)).exit_code, 0);

  const auto e = ReadFapFile(plain), s = ReadFapFile(sent), p = ReadFapFile(profile);
  ASSERT_TRUE(e.ok() && s.ok() && p.ok());
  const FapTrack &est = e->track, &snt = s->track, &prf = p->track;
  ASSERT_EQ(snt.frames.size(), est.frames.size());
  ASSERT_EQ(prf.frames.size(), est.frames.size());
  const auto segment = Column(report, "segment_label"), sent_label = Column(sent_report, "label"),
             sent_belief = Column(sent_report, "belief_anger");
  ASSERT_EQ(segment.size(), est.frames.size());
  // Frames well away from the segment (more than the 0.2 s ramp) carry the estimate unchanged in
  // auto mode and nothing of the profile in profile mode; frames well inside it are anger, fully.
  const int anger_faps[] = {4, 31, 32, 33, 34, 35, 36, 37, 38};
  size_t outside = 0, inside = 0;
  for (size_t i = 3; i + 3 < est.frames.size(); ++i) {
    bool all_none = true, all_anger = true;
    for (size_t k = i - 3; k <= i + 3; ++k) {
      all_none = all_none && segment[k] == "none";
      all_anger = all_anger && segment[k] == "anger";
    }
    if (all_none) {
      ++outside;
      for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
        if (!est.frames[i].has(fap)) continue;
        EXPECT_EQ(snt.frames[i].value(fap), est.frames[i].value(fap)) << "frame " << i << " FAP " << fap;
      }
      for (int fap : anger_faps) EXPECT_EQ(prf.frames[i].value(fap), 0) << "frame " << i << " FAP " << fap;
    }
    if (all_anger) {
      ++inside;
      EXPECT_EQ(sent_label[i], "anger") << "frame " << i;
      EXPECT_EQ(sent_belief[i], "1.0000") << "frame " << i << ": the sent profile lies inside its ranges";
      for (int fap : anger_faps) EXPECT_EQ(prf.frames[i].value(fap), snt.frames[i].value(fap)) << i << " " << fap;
    }
  }
  EXPECT_GT(outside, 20u);
  EXPECT_GT(inside, 20u);
  // Smooth in time: the sent profile FAPs change from frame to frame by no more than the estimate's
  // own largest step plus the synthesis' smoothness bound for this profile (synthesis/README.md §4,
  // 0.2 s ramps: well under 60 units a frame for anger's ranges).
  for (int fap : anger_faps) {
    int largest_estimate_step = 0, largest_sent_step = 0;
    for (size_t i = 1; i < est.frames.size(); ++i) {
      largest_estimate_step = std::max(largest_estimate_step, std::abs(est.frames[i].value(fap) - est.frames[i - 1].value(fap)));
      largest_sent_step = std::max(largest_sent_step, std::abs(snt.frames[i].value(fap) - snt.frames[i - 1].value(fap)));
    }
    EXPECT_LE(largest_sent_step, largest_estimate_step + 60) << "FAP " << fap;
  }
}

TEST(CliAnalyzeSend, BadSendOptionsAreOneLineErrorsThatWriteNothing) {
  AngerPoints in;
  const std::string out = in.tmp.file("never.fap");
  const auto bad_threshold = RunCli("analyze " + Q(in.points) + " --send auto --threshold 2 -o " + Q(out));
  EXPECT_EQ(bad_threshold.exit_code, 1);
  EXPECT_NE(bad_threshold.err.find("threshold: expected a belief in [0, 1], found 2"), std::string::npos)
      << bad_threshold.err;
  const auto bad_mode = RunCli("analyze " + Q(in.points) + " --send sometimes -o " + Q(out));
  EXPECT_NE(bad_mode.exit_code, 0);  // CLI11 rejects the choice
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace fba
