// `fba bench` on tiny inputs: the CSV columns, facts any honest rate-distortion table obeys,
// the SVG plot, the n/a rows, and one-line errors for bad arguments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "csv_table.h"
#include "fba/bap_file.h"
#include "fba/file_io.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;

std::string Quoted(const std::string& s) { return "'" + s + "'"; }
size_t LineCount(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }
size_t Occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Two 2-second synthesized tracks in a temporary folder.
class CliBench : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* emotion : {"joy", "sadness"}) {
      const std::string path = tmp_.file(std::string(emotion) + ".fap");
      const auto r = RunCli(std::string("synth --emotion ") + emotion + " -d 2 -o " + Quoted(path));
      ASSERT_EQ(r.exit_code, 0) << r.err;
      inputs_ += " " + Quoted(path);
    }
  }
  testing::TempDir tmp_;
  std::string inputs_;
};

const std::vector<std::string> kFullColumns = {
    "input",   "setting", "series",   "quant",       "intra_period", "frames",   "fps",
    "bits",    "bytes",   "bits_per_frame", "kbit_s", "vs_zlib9",    "fap_max",  "fap_rms",
    "fap_psnr_db", "quant_bound", "psnr_db", "ssim", "encode_fps",   "decode_fps", "note"};

TEST_F(CliBench, CsvHasTheColumnsAndPlausibleFacts) {
  const std::string csv = tmp_.file("bench.csv"), svg = tmp_.file("bench.svg");
  const auto r = RunCli("bench -i" + inputs_ + " -q 0,1,4,16 --intra 25 --no-timing --size 64x64 --csv " +
                        Quoted(csv) + " --plot " + Quoted(svg));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("zlib9 text"), std::string::npos) << r.out;
  auto table = testing::ParseCsv(Slurp(csv));
  ASSERT_TRUE(table.has_value());
  EXPECT_EQ(table->header, kFullColumns);
  // 2 inputs x (4 codec + 3 error-bounded (quant > 0) + 4 without skip_static + 4 naive + raw16 +
  // text + zlib9 text).
  ASSERT_EQ(table->rows.size(), 2u * 18u);

  std::map<std::string, std::vector<std::pair<int, double>>> bits_by_curve;  // input|series -> (quant, bits)
  for (const auto& row : table->rows) {
    const std::string where = row.at("input") + " " + row.at("setting");
    ASSERT_TRUE(row.at("note").empty()) << where << ": " << row.at("note");
    EXPECT_EQ(row.at("frames"), "50") << where;
    EXPECT_TRUE(row.at("encode_fps").empty() && row.at("decode_fps").empty()) << where << ": --no-timing";
    const double bits = std::stod(row.at("bits")), bpf = std::stod(row.at("bits_per_frame"));
    EXPECT_NEAR(bpf, bits / 50.0, 1e-3) << where;
    EXPECT_NEAR(std::stod(row.at("kbit_s")), bpf * 25 / 1000, 1e-3) << where;
    if (row.at("quant").empty()) {  // lossless baselines
      EXPECT_EQ(row.at("fap_max"), "0") << where;
      EXPECT_EQ(row.at("psnr_db"), "inf") << where;
      if (row.at("setting") == "zlib9 text") {
        EXPECT_EQ(row.at("vs_zlib9"), "1.000");
      }
      continue;
    }
    const int quant = std::stoi(row.at("quant"));
    bits_by_curve[row.at("input") + "|" + row.at("series")].push_back({quant, bits});
    if (quant == 0) {
      EXPECT_EQ(row.at("fap_max"), "0") << where;
      EXPECT_EQ(row.at("fap_psnr_db"), "inf") << where;
      EXPECT_EQ(row.at("psnr_db"), "inf") << where;
      EXPECT_EQ(row.at("ssim"), "1.00000") << where;
    } else {
      EXPECT_LE(std::stod(row.at("fap_max")), std::stod(row.at("quant_bound"))) << where;
      EXPECT_GT(std::stod(row.at("fap_rms")), 0) << where;
      EXPECT_LT(std::stod(row.at("psnr_db")), INFINITY) << where;
    }
  }
  // Checked on these inputs: at a fixed intra period a coarser quantiser never costs bits
  // (tools/BENCH.md notes where the step from quant 0 to 1 does not hold on the demo track).
  ASSERT_EQ(bits_by_curve.size(), 8u);  // 2 inputs x {codec, error-bounded, no skip, naive} i25
  for (auto& [curve, points] : bits_by_curve) {
    std::sort(points.begin(), points.end());
    for (size_t i = 1; i < points.size(); ++i)
      EXPECT_LE(points[i].second, points[i - 1].second)
          << curve << ": quant " << points[i].first << " vs " << points[i - 1].first;
  }

  const std::string plot = Slurp(svg);
  EXPECT_EQ(plot.rfind("<?xml", 0), 0u);
  EXPECT_EQ(Occurrences(plot, "<svg"), 1u);
  EXPECT_EQ(plot.substr(plot.size() - 7), "</svg>\n");
  EXPECT_EQ(Occurrences(plot, "<text"), Occurrences(plot, "</text>"));
  EXPECT_NE(plot.find("bitrate, kbit/s"), std::string::npos);
  EXPECT_NE(plot.find("PSNR of the render, dB"), std::string::npos);
  EXPECT_NE(plot.find("RMS error, FAP units"), std::string::npos);
  EXPECT_NE(plot.find("baseline: zlib9 text"), std::string::npos);
  // One curve per input and codec series (plain, error-bounded) in each of the two panels (the
  // baselines are markers).
  EXPECT_EQ(Occurrences(plot, "<polyline"), 2u * 2u * 2u);
  EXPECT_NE(plot.find(">joy.fap</text>"), std::string::npos);
  EXPECT_NE(plot.find(">sadness.fap</text>"), std::string::npos);
}

TEST_F(CliBench, SizeCsvIsDeterministicAndHoldsOnlySizes) {
  const std::string a = tmp_.file("a.csv"), b = tmp_.file("b.csv");
  ASSERT_EQ(RunCli("bench -i" + inputs_ + " -q 2,8 --sizes-csv " + Quoted(a) + " --size 32x32").exit_code, 0);
  ASSERT_EQ(RunCli("bench -i" + inputs_ + " -q 2,8 --no-render --no-timing --sizes-csv " + Quoted(b)).exit_code, 0);
  const std::string text = Slurp(a);
  EXPECT_EQ(text, Slurp(b));
  auto table = testing::ParseCsv(text);
  ASSERT_TRUE(table.has_value());
  EXPECT_EQ(table->header, (std::vector<std::string>{"input", "setting", "frames", "bits", "bits_per_frame"}));
  // 2 inputs x (2 quants x 2 intra periods + 2 error-bounded + 2 without skip_static + 2 naive +
  // 3 baselines).
  EXPECT_EQ(table->rows.size(), 2u * 13u);
}

TEST_F(CliBench, NoRenderDrawsOnlyTheFapPanel) {
  const std::string csv = tmp_.file("c.csv"), svg = tmp_.file("c.svg");
  const auto r = RunCli("bench -i" + inputs_ + " -q 1,8 --intra 1000 --no-render --no-timing --csv " + Quoted(csv) +
                        " --plot " + Quoted(svg));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto table = testing::ParseCsv(Slurp(csv));
  ASSERT_TRUE(table.has_value());
  for (const auto& row : table->rows) EXPECT_TRUE(row.at("psnr_db").empty() && row.at("ssim").empty());
  const std::string plot = Slurp(svg);
  EXPECT_EQ(plot.find("PSNR of the render"), std::string::npos);
  EXPECT_EQ(Occurrences(plot, "<polyline"), 2u * 2u);  // 2 inputs x {codec i1000, error-bounded i1000}
}

TEST_F(CliBench, CsvToStandardOutputReplacesTheTable) {
  const auto r = RunCli("bench -i" + inputs_ + " -q 4 --intra 25 --no-render --no-timing --csv -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto table = testing::ParseCsv(r.out);
  ASSERT_TRUE(table.has_value()) << r.out;
  EXPECT_EQ(table->header, kFullColumns);
  EXPECT_EQ(table->rows.size(), 2u * 7u);  // q4 i25, eb q4 i25, noskip q4 i25, naive q4, 3 baselines
}

TEST(CliBenchInputs, ValuesTooLargeGiveNaRowsNotACrash) {
  testing::TempDir tmp;
  const std::string path = tmp.file("big.fap");
  std::string mask(68 * 2 - 1, ' ');
  for (size_t i = 0; i < 68; ++i) mask[2 * i] = (i == 2 || i == 18) ? '1' : '0';
  std::ofstream(path) << "2.1 big 25 3\n" << mask << "\n0 0 10\n" << mask << "\n1 70000 10\n" << mask << "\n2 9 10\n";
  const std::string csv = tmp.file("big.csv");
  const auto r =
      RunCli("bench -i " + Quoted(path) + " -q 0,31 --intra 25 --size 32x32 --no-timing --csv " + Quoted(csv));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto table = testing::ParseCsv(Slurp(csv));
  ASSERT_TRUE(table.has_value());
  int na = 0;
  for (const auto& row : table->rows) {
    if (row.at("note").empty()) {
      EXPECT_EQ(row.at("quant"), "") << row.at("setting") << ": only the text baselines hold 70000";
      continue;
    }
    ++na;
    EXPECT_EQ(row.at("note").rfind("n/a: ", 0), 0u) << row.at("note");
    EXPECT_TRUE(row.at("bits").empty());
    if (!row.at("quant").empty()) {
      EXPECT_NE(row.at("note").find("big.fap: frame 1: FAP 3"), std::string::npos) << row.at("note");
    }
  }
  EXPECT_EQ(na, 2 + 1 + 2 + 2 + 1);  // q0/q31 codec, eb q31, q0/q31 without skip, q0/q31 naive, raw16
  EXPECT_NE(r.out.find("n/a: "), std::string::npos) << r.out;
}

TEST(CliBenchInputs, FolderInputReadsEveryFapBelowIt) {
  testing::TempDir tmp;
  std::filesystem::create_directories(tmp.path() / "sub");
  ASSERT_EQ(RunCli("synth --emotion anger -d 1 -o " + Quoted(tmp.file("sub/a.fap"))).exit_code, 0);
  ASSERT_EQ(RunCli("synth --emotion fear -d 1 -o " + Quoted(tmp.file("b.fap"))).exit_code, 0);
  const auto r = RunCli("bench -i " + Quoted(tmp.path().string()) +
                        " -q 4 --intra 25 --no-render --no-timing --sizes-csv -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto table = testing::ParseCsv(r.out);
  ASSERT_TRUE(table.has_value()) << r.out;
  ASSERT_EQ(table->rows.size(), 2u * 7u);
  EXPECT_EQ(table->rows.front().at("input"), "b.fap");
  EXPECT_EQ(table->rows.back().at("input"), "sub/a.fap");
}

TEST(CliBenchInputs, BadArgumentsGiveOneLineErrors) {
  testing::TempDir tmp;
  const std::string missing = tmp.file("missing.fap");
  for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
           {"bench -q 40", "--quant 40"},
           {"bench --intra 0", "--intra 0"},
           {"bench --size 0x10", "--size '0x10'"},
           {"bench -i " + Quoted(missing), missing},
           {"bench -i " + Quoted(tmp.path().string()), "no .fap files"}}) {
    const auto r = RunCli(args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_EQ(LineCount(r.err), 1u) << args << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace fba

namespace fba {
namespace {

// The body rows: a .bap input through every bap_quant, the baselines, and facts any honest
// table obeys (each coded row within its quantiser bound; sizes fall as bap_quant rises; the
// codec beats zlib -9 of the text).
TEST(CliBenchBody, RowsForABapInputObeyTheBoundsAndBeatZlib) {
  testing::TempDir tmp;
  BapTrack t;
  t.fps = 25;
  for (int i = 0; i < 60; ++i) {
    BapFrame f;
    for (int bap = 1; bap <= kNumStandardBaps; ++bap) f.set(bap, ((i * bap * 97) % 4000 - 2000) * (bap <= 180 ? 10 : 1));
    t.frames.push_back(f);
  }
  ASSERT_TRUE(WriteFileAtomic(tmp.file("walk.bap"), WriteBapText(t)->text).ok());
  const auto r = RunCli("bench --body-only --no-timing --body-input " + Quoted(tmp.file("walk.bap")) +
                        " --body-csv " + Quoted(tmp.file("body.csv")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("bq4 i25"), std::string::npos) << r.out;
  auto table = testing::ParseCsv(Slurp(tmp.file("body.csv")));
  ASSERT_TRUE(table);
  ASSERT_EQ(table->rows.size(), 14u);  // 6 bap_quants x 2 intra periods + bap text + zlib9 text
  double last_bits = 1e18;
  for (const auto& row : table->rows) {
    SCOPED_TRACE(row.at("setting"));
    EXPECT_EQ(row.at("input"), "walk.bap");
    EXPECT_EQ(row.at("frames"), "60");
    if (row.at("bap_quant").empty()) continue;
    EXPECT_EQ(row.at("note"), "");
    EXPECT_LE(std::stod(row.at("max_error")), std::stod(row.at("quant_bound")));
    EXPECT_GT(std::stod(row.at("vs_zlib9")), 1.0);
    EXPECT_GT(std::stod(row.at("max_degrees")), 0.0);
    if (row.at("intra_period") == "25") {
      EXPECT_LT(std::stod(row.at("bits")), last_bits);
      last_bits = std::stod(row.at("bits"));
    }
  }
  EXPECT_TRUE(table->rows.front().at("decode_fps").empty());  // --no-timing
  // The default input is a full 186-BAP body.
  const auto d = RunCli("bench --body-only --no-timing --body-csv -");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  auto dt = testing::ParseCsv(d.out);
  ASSERT_TRUE(dt);
  EXPECT_EQ(dt->rows.front().at("input"), "synth:body186");
}

}  // namespace
}  // namespace fba
