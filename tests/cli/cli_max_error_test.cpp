// fba encode --max-error: the decoded track keeps the stated bound, the stream is smaller than
// the plain quantiser's, bad values are one-line errors, and the help names the flag; fba bench
// shows the error-bounded rows beside the plain ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "csv_table.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;

std::string Q(const std::string& s) { return "'" + s + "'"; }

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Smooth motion of the jaw (QP 4), lips (QP 2), lids (QP 1) and the head (QP 170).
FapTrack SmoothTrack() {
  FapTrack t;
  t.fps = 25;
  for (int i = 0; i < 100; ++i) {
    FapFrame f;
    f.frame_number = i;
    for (int fap : {3, 4, 5, 12, 13, 19, 20})
      f.set(fap, static_cast<int32_t>(std::lround(200 * std::sin(0.05 * fap + 0.07 * i))));
    f.set(48, static_cast<int32_t>(std::lround(4000 * std::sin(0.03 * i))));
    t.frames.push_back(f);
  }
  return t;
}

int64_t FileSize(const std::string& path) { return static_cast<int64_t>(std::filesystem::file_size(path)); }

TEST(CliMaxError, DecodedValuesKeepTheBoundAndTheStreamShrinks) {
  testing::TempDir tmp;
  const FapTrack track = SmoothTrack();
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.fap"), WriteFapText(track)).ok());
  const int quant = 2, max_error = 6;
  auto run = RunCli("encode " + Q(tmp.file("in.fap")) + " -o " + Q(tmp.file("plain.fba")) + " --quant 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = RunCli("encode " + Q(tmp.file("in.fap")) + " -o " + Q(tmp.file("bounded.fba")) + " --quant 2 --max-error 6");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_LT(FileSize(tmp.file("bounded.fba")), FileSize(tmp.file("plain.fba")));
  run = RunCli("decode " + Q(tmp.file("bounded.fba")) + " -o " + Q(tmp.file("out.fap")) + " --no-lr-copy");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto back = ReadFapFile(tmp.file("out.fap"));
  ASSERT_TRUE(back.ok()) << back.status().message();
  ASSERT_EQ(back->track.frames.size(), track.frames.size());
  int64_t widest = 0;
  for (size_t i = 0; i < track.frames.size(); ++i)
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!track.frames[i].has(fap)) continue;
      const int64_t error = std::abs(int64_t{back->track.frames[i].value(fap)} - track.frames[i].value(fap));
      const int64_t bound = std::max<int64_t>(max_error, int64_t{Fap(fap).qp} * quant / 2);
      EXPECT_LE(error, bound) << "frame " << i << " FAP " << fap;
      if (Fap(fap).qp * quant / 2 < max_error) widest = std::max(widest, error);
    }
  EXPECT_GT(widest, 4) << "the lips and lids (plain bound 2 and 1) should use some of the freedom";
}

TEST(CliMaxError, BadValuesAreOneLineErrorsAndTheHelpNamesTheFlag) {
  testing::TempDir tmp;
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.fap"), WriteFapText(SmoothTrack())).ok());
  for (const std::string bad : {"-1", "x", "2000000000"}) {
    const auto r = RunCli("encode " + Q(tmp.file("in.fap")) + " -o " + Q(tmp.file("s.fba")) + " --max-error " + bad);
    EXPECT_TRUE(r.exit_code > 0 && r.exit_code < 128) << bad << ": exit " << r.exit_code;
    EXPECT_NE(r.err.find("--max-error"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(tmp.file("s.fba"))) << bad;
  }
  const auto help = RunCli("encode --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--max-error"), std::string::npos) << help.out;
}

TEST(CliMaxError, BenchShowsErrorBoundedRowsBesideThePlainOnes) {
  testing::TempDir tmp;
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.fap"), WriteFapText(SmoothTrack())).ok());
  const std::string csv = tmp.file("b.csv"), svg = tmp.file("b.svg");
  const auto r = RunCli("bench -i " + Q(tmp.file("in.fap")) + " -q 0,2,8 --intra 25 --no-timing --no-render --csv " +
                        Q(csv) + " --plot " + Q(svg));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto table = testing::ParseCsv(Slurp(csv));
  ASSERT_TRUE(table.has_value());
  std::map<std::string, std::map<std::string, std::string>> rows;  // setting -> row
  for (const auto& row : table->rows) rows[row.at("setting")] = row;
  EXPECT_EQ(rows.count("eb q0 i25"), 0u) << "quant 0 has bound 0: nothing to trade";
  for (const std::string q : {"2", "8"}) {
    ASSERT_TRUE(rows.count("eb q" + q + " i25")) << q;
    const auto& bounded = rows["eb q" + q + " i25"];
    const auto& plain = rows["q" + q + " i25"];
    EXPECT_EQ(bounded.at("series"), "error-bounded i25");
    EXPECT_EQ(bounded.at("quant_bound"), plain.at("quant_bound"));
    EXPECT_LE(std::stod(bounded.at("fap_max")), std::stod(bounded.at("quant_bound")));
    EXPECT_LT(std::stoll(bounded.at("bits")), std::stoll(plain.at("bits"))) << q;
    EXPECT_GT(std::stod(bounded.at("fap_rms")), std::stod(plain.at("fap_rms"))) << q;
  }
  const std::string plot = Slurp(svg);
  EXPECT_NE(plot.find("dotted: error-bounded i25"), std::string::npos);
  EXPECT_NE(plot.find("stroke-dasharray='1.5,2.5'"), std::string::npos);
}

}  // namespace
}  // namespace fba
