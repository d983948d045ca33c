// `fba synth` and `fba profiles` end to end: the written .fap reads back through the shared
// reader, `fba info` accepts it, and bad input fails with one line and no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fba/fap_file.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;
using testing::SourceDir;
using testing::TempDir;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool IsOneLine(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

TEST(CliSynth, EveryArchetypeAndThePapersWordsReadBack) {
  TempDir tmp;
  for (const char* emotion :
       {"joy", "sadness", "anger", "fear", "disgust", "surprise", "worry", "terror", "delighted", "bashful"}) {
    const std::string out = tmp.file(std::string(emotion) + ".fap");
    const auto run = RunCli(std::string("synth --emotion ") + emotion + " -o '" + out + "'");
    ASSERT_EQ(run.exit_code, 0) << emotion << ": " << run.err;
    EXPECT_NE(run.out.find(emotion), std::string::npos) << run.out;
    const auto read = ReadFapFile(out);
    ASSERT_TRUE(read.ok()) << emotion << ": " << read.status().message();
    EXPECT_TRUE(read->warnings.empty());
    EXPECT_EQ(read->track.frames.size(), 100u);  // 4 s at 25 fps
    EXPECT_DOUBLE_EQ(read->track.fps, 25.0);
    const FapFrame& apex = read->track.frames[50];
    EXPECT_GT(apex.mask.count(), 3u) << emotion;
    bool moves = false;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) moves |= apex.has(fap) && apex.value(fap) != 0;
    EXPECT_TRUE(moves) << emotion;
    const auto info = RunCli("info '" + out + "'");
    EXPECT_EQ(info.exit_code, 0) << info.err;
  }
}

TEST(CliSynth, OptionsReachTheTrack) {
  TempDir tmp;
  const std::string out = tmp.file("t.fap");
  const auto run = RunCli("synth --emotion terror --duration 2 --fps 50 --blinks --fap2 also -o '" + out + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto read = ReadFapFile(out);
  ASSERT_TRUE(read.ok()) << read.status().message();
  EXPECT_EQ(read->track.frames.size(), 100u);
  EXPECT_DOUBLE_EQ(read->track.fps, 50.0);
  EXPECT_TRUE(read->track.frames[50].has(2));
  EXPECT_EQ(read->track.frames[50].expression.select1, 4);      // fear
  EXPECT_EQ(read->track.frames[50].expression.intensity1, 63);  // 6.3 / 4.9 > 1, clamped
  const auto only = RunCli("synth --angle 250 --activation 4.5 --fap2 only --angles grid -o '" + out + "'");
  ASSERT_EQ(only.exit_code, 0) << only.err;
  const auto fap2 = ReadFapFile(out);
  ASSERT_TRUE(fap2.ok());
  EXPECT_EQ(fap2->track.frames[50].mask.count(), 1u);
  EXPECT_EQ(fap2->track.frames[50].expression.select1, 3);  // mostly anger
  EXPECT_EQ(fap2->track.frames[50].expression.select2, 1);  // some joy
}

TEST(CliSynth, TimelinesReproduceWithTheSeedAndDifferWithout) {
  TempDir tmp;
  const std::string timeline = (SourceDir() / "synthesis/examples/mixed.timeline").string();
  const std::string a = tmp.file("a.fap"), b = tmp.file("b.fap"), c = tmp.file("c.fap"), d = tmp.file("d.fap");
  ASSERT_EQ(RunCli("synth '" + timeline + "' --seed 7 -o '" + a + "'").exit_code, 0);
  ASSERT_EQ(RunCli("synth '" + timeline + "' --seed 7 -o '" + b + "'").exit_code, 0);
  ASSERT_EQ(RunCli("synth '" + timeline + "' --seed 8 -o '" + c + "'").exit_code, 0);
  ASSERT_EQ(RunCli("synth --mixed --seed 7 -o '" + d + "'").exit_code, 0);
  EXPECT_EQ(Slurp(a), Slurp(b));
  EXPECT_NE(Slurp(a), Slurp(c));
  EXPECT_EQ(Slurp(a), Slurp(d));  // the example file is the built-in timeline
  const auto read = ReadFapFile(a);
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read->track.frames.size(), 200u);
}

TEST(CliSynth, BadInputFailsWithOneLineAndNoOutput) {
  TempDir tmp;
  const std::string out = tmp.file("never.fap");
  const std::string bad = tmp.file("bad.timeline");
  std::ofstream(bad) << "0 joy\n1.0 anger onset=fast\n";
  struct Case {
    std::string args;
    std::string expected;
  };
  const Case cases[] = {
      {"synth --emotion disdain", "no published activation"},
      {"synth --emotion wory", "did you mean worry"},
      {"synth '" + bad + "'", bad + ":2: onset 'fast' is not a number"},
      {"synth '" + tmp.file("missing.timeline") + "'", "missing.timeline"},
      {"synth --emotion joy --profiles '" + bad + "'", bad + ":1: FAP range before any 'profile"},
  };
  for (const Case& c : cases) {
    const auto run = RunCli(c.args + " -o '" + out + "'");
    EXPECT_EQ(run.exit_code, 1) << c.args;
    EXPECT_NE(run.err.find(c.expected), std::string::npos) << run.err;
    EXPECT_TRUE(IsOneLine(run.err)) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
  const auto disdain = RunCli("synth --emotion disdain --activation 4 -o '" + out + "'");
  EXPECT_EQ(disdain.exit_code, 0) << disdain.err;
}

TEST(CliProfiles, PrintsRangesOfArchetypesAndWords) {
  const auto anger = RunCli("profiles anger");
  ASSERT_EQ(anger.exit_code, 0) << anger.err;
  EXPECT_NE(anger.out.find("activation 4.20"), std::string::npos) << anger.out;
  // squeeze_l_eyebrow: Table 3 gives 57 +- 28 for anger.
  EXPECT_NE(anger.out.find("squeeze_l_eyebrow"), std::string::npos);
  EXPECT_NE(anger.out.find("29.0"), std::string::npos);
  EXPECT_NE(anger.out.find("85.0"), std::string::npos);
  const auto worry = RunCli("profiles worry");
  ASSERT_EQ(worry.exit_code, 0);
  EXPECT_NE(worry.out.find("0.796"), std::string::npos) << worry.out;
  const auto all = RunCli("profiles");
  ASSERT_EQ(all.exit_code, 0);
  for (const char* name : {"joy:", "sadness:", "anger:", "fear:", "disgust:", "surprise:"})
    EXPECT_NE(all.out.find(name), std::string::npos) << name;
  const auto list = RunCli("profiles --list");
  ASSERT_EQ(list.exit_code, 0);
  EXPECT_NE(list.out.find("terrified"), std::string::npos);
  EXPECT_NE(list.out.find("Whissell 1989"), std::string::npos);
  TempDir tmp;
  const std::string user = tmp.file("mine.profiles");
  std::ofstream(user) << "profile anger_soft anger activation=3\n37 10 30\n38 10 30\n";
  const auto soft = RunCli("profiles anger_soft --profiles '" + user + "'");
  ASSERT_EQ(soft.exit_code, 0) << soft.err;
  EXPECT_NE(soft.out.find("squeeze_r_eyebrow"), std::string::npos);
  // An archetype's name lists its primary profile first, then the others.
  const auto both = RunCli("profiles anger --profiles '" + user + "'");
  ASSERT_EQ(both.exit_code, 0) << both.err;
  EXPECT_LT(both.out.find("profile 'anger'"), both.out.find("anger_soft"));
  EXPECT_EQ(RunCli("profiles nosuchword").exit_code, 1);
}

}  // namespace
}  // namespace fba
