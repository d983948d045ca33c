// `fba recognize` end to end: a synthesised track is recognised as what it shows, the per-frame CSV
// has one row per frame with the documented columns, and bad input fails with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "csv_table.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;
using testing::TempDir;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool IsOneLine(const std::string& text) { return !text.empty() && text.find('\n') == text.size() - 1; }

TEST(CliRecognize, SynthesisedTerrorIsFearWithItsActivationAndTheReportHasEveryFrame) {
  TempDir tmp;
  const std::string fap = tmp.file("terror.fap"), csv = tmp.file("report.csv");
  ASSERT_EQ(RunCli("synth --emotion terror -o '" + fap + "'").exit_code, 0);
  const auto run = RunCli("recognize '" + fap + "' --report '" + csv + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("threshold 0.5"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("majority label: fear"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("terrified (6.3)"), std::string::npos) << run.out;
  const auto table = testing::ParseCsv(Slurp(csv));
  ASSERT_TRUE(table.has_value());
  const std::vector<std::string> header = {
      "frame",           "time",         "label",          "segment_label", "top",           "belief_joy",
      "belief_sadness",  "belief_anger", "belief_fear",    "belief_disgust", "belief_surprise", "profile",
      "activation",      "word",         "word_activation", "faps_measured", "profile_faps", "neutral"};
  EXPECT_EQ(table->header, header);
  ASSERT_EQ(table->rows.size(), 100u);  // 4 s at 25 fps
  const auto& apex = table->rows[50];
  EXPECT_EQ(apex.at("label"), "fear");
  EXPECT_EQ(apex.at("profile"), "fear");
  EXPECT_EQ(apex.at("belief_fear"), "1.0000");
  EXPECT_EQ(apex.at("faps_measured"), apex.at("profile_faps"));
  EXPECT_NEAR(std::stod(apex.at("activation")), 6.3, 1.0);
  EXPECT_EQ(apex.at("time"), "2.000");
  EXPECT_EQ(table->rows[0].at("label"), "none");  // the neutral first frame
}

TEST(CliRecognize, ThresholdProfilesAndAnglesChangeTheResult) {
  TempDir tmp;
  const std::string fap = tmp.file("anger.fap");
  ASSERT_EQ(RunCli("synth --emotion anger -o '" + fap + "'").exit_code, 0);
  // A threshold of 1 keeps only the frames inside every range: the apex still is anger.
  const auto strict = RunCli("recognize '" + fap + "' --threshold 1");
  ASSERT_EQ(strict.exit_code, 0) << strict.err;
  EXPECT_NE(strict.out.find("threshold 1 "), std::string::npos);
  EXPECT_NE(strict.out.find("majority label: anger"), std::string::npos) << strict.out;
  // A user profile that replaces anger with far-off ranges: the track is no longer anger.
  const std::string profiles = tmp.file("mine.profiles");
  std::ofstream(profiles) << "profile anger anger replace\n  raise_l_i_eyebrow 300 400\n  raise_r_i_eyebrow 300 400\n";
  const auto replaced = RunCli("recognize '" + fap + "' --profiles '" + profiles + "'");
  ASSERT_EQ(replaced.exit_code, 0) << replaced.err;
  EXPECT_EQ(replaced.out.find("majority label: anger"), std::string::npos) << replaced.out;
}

TEST(CliRecognize, SendWritesWhatFigureOneSends) {
  TempDir tmp;
  const std::string fap = tmp.file("mixed.fap"), sent = tmp.file("sent.fap"), same = tmp.file("same.fap");
  ASSERT_EQ(RunCli("synth --mixed -o '" + fap + "'").exit_code, 0);
  const auto run = RunCli("recognize '" + fap + "' --send auto -o '" + sent + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("what Figure 1 sends: auto"), std::string::npos) << run.out;
  const auto info = RunCli("info '" + sent + "'");
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("200 (numbered 0..199)"), std::string::npos) << info.out;
  // estimated: the input, unchanged.
  ASSERT_EQ(RunCli("recognize '" + fap + "' --send estimated -o '" + same + "'").exit_code, 0);
  EXPECT_EQ(Slurp(same), Slurp(fap));
  EXPECT_EQ(RunCli("recognize '" + fap + "' --send auto").exit_code, 1);  // -o is needed
}

// A neutral face whose lids and inner brows carry measurement noise of 40 FAP units: by belief
// alone many frames are a slight sadness or fear; the neutral hypothesis (on by default) calls the
// frames the noise explains none, and says so.
TEST(CliRecognize, TheNeutralHypothesisCallsNoiseNone) {
  TempDir tmp;
  const std::string fap = tmp.file("noisy_neutral.fap"), on = tmp.file("on.csv"), off = tmp.file("off.csv");
  {
    std::ofstream out(fap);
    constexpr int kFrames = 200;
    out << "2.1 noisy_neutral 25 " << kFrames << "\n";
    uint64_t state = 12345;
    auto uniform = [&] {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return (static_cast<double>(state >> 11) + 0.5) / 9007199254740992.0;
    };
    auto normal = [&] { return std::sqrt(-2 * std::log(uniform())) * std::cos(6.283185307179586 * uniform()); };
    const std::vector<int> noisy = {19, 20, 21, 22, 31, 32};
    for (int i = 0; i < kFrames; ++i) {
      for (int fap_number = 1; fap_number <= 68; ++fap_number)
        out << (std::find(noisy.begin(), noisy.end(), fap_number) != noisy.end() ? "1 " : "0 ");
      out << "\n" << i;
      for (int fap_number : noisy) out << " " << std::lround(40 * normal());
      out << "\n";
    }
  }
  const auto with = RunCli("recognize '" + fap + "' --report '" + on + "'");
  ASSERT_EQ(with.exit_code, 0) << with.err;
  EXPECT_NE(with.out.find("neutral hypothesis: noise estimated from the track on 6 FAPs"), std::string::npos) << with.out;
  const auto without = RunCli("recognize '" + fap + "' --no-neutral-hypothesis --report '" + off + "'");
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_NE(without.out.find("neutral hypothesis: off"), std::string::npos) << without.out;
  const auto table_on = testing::ParseCsv(Slurp(on)), table_off = testing::ParseCsv(Slurp(off));
  ASSERT_TRUE(table_on && table_off);
  ASSERT_EQ(table_on->rows.size(), table_off->rows.size());
  size_t none_on = 0, none_off = 0;
  for (size_t i = 0; i < table_on->rows.size(); ++i) {
    none_on += table_on->rows[i].at("label") == "none";
    none_off += table_off->rows[i].at("label") == "none";
    EXPECT_TRUE(table_off->rows[i].at("neutral").empty());
  }
  EXPECT_LT(none_off, table_off->rows.size());  // noise alone looks like an expression on some frames
  EXPECT_GT(none_on, none_off);
  // Mostly none: the summary also names the majority among the recognised frames.
  EXPECT_NE(without.out.find("majority label: none ("), std::string::npos) << without.out;
  EXPECT_NE(without.out.find(" recognised: "), std::string::npos) << without.out;
}

TEST(CliRecognize, BadInputFailsWithOneLine) {
  TempDir tmp;
  const std::string fap = tmp.file("joy.fap");
  ASSERT_EQ(RunCli("synth --emotion joy -o '" + fap + "'").exit_code, 0);
  const std::string bad = tmp.file("bad.profiles"), landmarks = tmp.file("face.csv"), broken = tmp.file("x.fap");
  std::ofstream(bad) << "profile soft anger\n  squeeze_l_eyebrow ten 40\n";
  std::ofstream(landmarks) << "frame, timestamp, x_0\n1, 0, 10\n";
  std::ofstream(broken) << "2.1 name 25 1\n0 0 1\n";
  struct Case {
    std::string args;
    std::string expected;
  };
  const Case cases[] = {
      {"recognize '" + fap + "' --threshold 1.5", "threshold: expected a belief in [0, 1], found 1.5"},
      {"recognize '" + fap + "' --threshold -0.2", "threshold: expected a belief in [0, 1], found -0.2"},
      {"recognize '" + fap + "' --profiles '" + bad + "'", bad + ":2: LOW and HIGH must be numbers"},
      {"recognize '" + landmarks + "'", landmarks + ":"},  // analysed first: the reader's error
      {"recognize '" + broken + "'", broken + ":2:"},
      {"recognize '" + tmp.file("missing.fap") + "'", "missing.fap"},
  };
  for (const Case& c : cases) {
    const std::string report = tmp.file("never.csv");
    const auto run = RunCli(c.args + " --report '" + report + "'");
    EXPECT_EQ(run.exit_code, 1) << c.args;
    EXPECT_NE(run.err.find(c.expected), std::string::npos) << run.err;
    EXPECT_TRUE(IsOneLine(run.err)) << run.err;
    EXPECT_FALSE(std::filesystem::exists(report)) << c.args;
  }
}

}  // namespace
}  // namespace fba
