// The committed benchmark results (tools/data/analysis_*.csv, .svg) against fresh runs:
//  * analysis_bench_check.csv: the closed loop on the check cases, recomputed here;
//  * analysis_bench.csv (the full run) and its SVG: consistent with each other, and the claims
//    the README makes of them hold in them;
//  * analysis_corpus.csv: the corpus's real tracker output, recomputed when ../shared exists.
// Regenerate with the commands in kRegenerate.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>

#include "csv_table.h"
#include "test_support.h"
#include "tools/analysis_bench/closed_loop.h"

namespace fba::bench {
namespace {

using fba::testing::CsvTable;

constexpr const char* kRegenerate =
    "regenerate with: build/bin/fba-analysis-bench --csv tools/data/analysis_bench.csv --plot "
    "tools/data/analysis_bench.svg --check-csv tools/data/analysis_bench_check.csv --corpus ../shared/corpus/landmarks "
    "--corpus-csv tools/data/analysis_corpus.csv";

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::filesystem::path Data(const char* name) { return fba::testing::SourceDir() / "tools/data" / name; }

const render::FaceModel& Model() {
  static const render::FaceModel model = render::DefaultFace();
  return model;
}

bool IsNumber(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// Equal tables, numbers within a small tolerance (the last bits of libm and of Eigen's
// vectorisation differ between compilers; the 3-decimal text rounds them).
void ExpectSameTable(const CsvTable& committed, const CsvTable& fresh, const std::string& what) {
  ASSERT_EQ(committed.header, fresh.header) << what << "; " << kRegenerate;
  ASSERT_EQ(committed.rows.size(), fresh.rows.size()) << what << "; " << kRegenerate;
  int differences = 0;
  for (size_t i = 0; i < committed.rows.size() && differences < 20; ++i)
    for (const std::string& column : committed.header) {
      const std::string& a = committed.rows[i].at(column);
      const std::string& b = fresh.rows[i].at(column);
      double x = 0, y = 0;
      const bool same = IsNumber(a, x) && IsNumber(b, y) ? std::fabs(x - y) <= 0.01 + 1e-3 * std::fabs(x) : a == b;
      if (!same) {
        ADD_FAILURE() << what << " row " << i + 2 << " column " << column << ": committed " << a << ", now " << b
                      << "; " << kRegenerate;
        ++differences;
      }
    }
}

TEST(AnalysisBenchData, CheckCasesMatchAFreshRun) {
  const auto committed = fba::testing::ParseCsv(Slurp(Data("analysis_bench_check.csv")));
  ASSERT_TRUE(committed.has_value()) << kRegenerate;
  const auto results = RunClosedLoop(CheckCases(), CheckConditions(), Model());
  ASSERT_TRUE(results.ok()) << results.status().message();
  const auto fresh = fba::testing::ParseCsv(AccuracyCsv(*results));
  ASSERT_TRUE(fresh.has_value());
  ExpectSameTable(*committed, *fresh, "analysis_bench_check.csv");
}

TEST(AnalysisBenchData, TheSvgIsDrawnFromTheCommittedCsv) {
  const std::string csv = Slurp(Data("analysis_bench.csv"));
  ASSERT_FALSE(csv.empty()) << kRegenerate;
  EXPECT_EQ(AccuracySvg(csv), Slurp(Data("analysis_bench.svg"))) << kRegenerate;
}

// The Table 2 FAPs whose Cramer-Rao bound at 1 px exceeds std / 4: all but these (README).
const std::set<int> kBoundBelowTarget3d = {3, 31, 32};  // and model-2d
const std::set<int> kBoundBelowTarget68pt2d = {32};

struct Key {
  std::string method, points, dims, noise, rotation;
  int fap;
  auto operator<=>(const Key&) const = default;
};

std::map<Key, std::map<std::string, std::string>> ByKey(const CsvTable& t) {
  std::map<Key, std::map<std::string, std::string>> out;
  for (const auto& row : t.rows)
    out[{row.at("method"), row.at("points"), row.at("dims"), row.at("noise_px"), row.at("rotation_deg"),
         std::stoi(row.at("fap"))}] = row;
  return out;
}

// What the README reports of the full run, checked in the committed file.
TEST(AnalysisBenchData, TheFullRunShowsWhatTheReadmeSays) {
  const auto table = fba::testing::ParseCsv(Slurp(Data("analysis_bench.csv")));
  ASSERT_TRUE(table.has_value()) << kRegenerate;
  const auto rows = ByKey(*table);
  int fit_exact = 0, fit_better = 0;
  std::set<std::pair<std::string, int>> worse, bound_above_target;
  for (const auto& [key, row] : rows) {
    const std::string& target = row.at("target");
    if (!target.empty()) {
      EXPECT_EQ(row.at("meets"), std::stod(row.at("rms")) <= std::stod(target) ? "1" : "0");
    }
    if (key.method == "fit" && key.dims == "3" && key.noise == "0.000" && key.rotation == "0.000") {
      EXPECT_EQ(row.at("meets"), "1") << "fit not exact on " << row.at("name") << " (" << key.points << ")";
      ++fit_exact;
    }
    // 1 px, 20 degrees, 3-D and 2-D: the fit against Table 2 on the Table 2 FAPs, and the
    // Cramer-Rao bound against the target.
    if (key.method == "fit" && key.noise == "1.000" && key.rotation == "20.000" && IsTable2Fap(key.fap)) {
      Key t2 = key;
      t2.method = "table2";
      const std::string input = key.points + "-" + key.dims + "d";
      if (!rows.contains(t2)) continue;  // Table 2 does not estimate head-dependent FAPs in 2-D
      const double fit = std::stod(row.at("rms")), other = std::stod(rows.at(t2).at("rms"));
      if (fit <= other) ++fit_better;
      else worse.insert({input, key.fap});
      if (row.at("crb") == "inf" || std::stod(row.at("crb")) > std::stod(target)) bound_above_target.insert({input, key.fap});
    }
  }
  EXPECT_EQ(fit_exact, 64 + 42);  // every FAP the fit estimates, model points and 68 points
  // No worse than Table 2 on any Table 2 FAP, in 3-D and in 2-D, with all points and with 68.
  for (const auto& [input, fap] : worse) ADD_FAILURE() << "fit worse than table2 on FAP " << fap << " (" << input << ")";
  EXPECT_EQ(fit_better, 4 * 19);
  // Where no unbiased estimate from these points can meet std / 4 (README "What it measures").
  std::set<std::pair<std::string, int>> expected;
  for (const std::string input : {"model-3d", "68pt-3d", "model-2d", "68pt-2d"})
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
      if (IsTable2Fap(fap) && !(input == "68pt-2d" ? kBoundBelowTarget68pt2d : kBoundBelowTarget3d).contains(fap))
        expected.insert({input, fap});
  EXPECT_EQ(bound_above_target, expected);
}

TEST(AnalysisBenchData, CorpusMatchesAFreshRun) {
  FBA_REQUIRE_SHARED();
  const auto committed = fba::testing::ParseCsv(Slurp(Data("analysis_corpus.csv")));
  ASSERT_TRUE(committed.has_value()) << kRegenerate;
  const auto rows = AnalyzeCorpus((fba::testing::CorpusDir() / "landmarks").string(), Model());
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  const auto fresh = fba::testing::ParseCsv(CorpusCsv(*rows));
  ASSERT_TRUE(fresh.has_value());
  ExpectSameTable(*committed, *fresh, "analysis_corpus.csv");
  // Every output inside the synthesis profiles' ranges, with the values the limit changed
  // counted; OpenFace's 3-D and 2-D landmarks need no limit (README "Analysis").
  int64_t limited = 0;
  for (const CorpusRow& r : *rows) {
    EXPECT_TRUE(r.within()) << r.file << " " << r.input << " " << r.method << " FAP " << r.fap;
    EXPECT_EQ(r.limited > 0, !r.raw_within()) << r.file << " " << r.input << " " << r.method << " FAP " << r.fap;
    limited += r.limited;
    if (r.file.rfind("openface/", 0) == 0) {
      EXPECT_TRUE(r.raw_within()) << r.file << " " << r.input << " " << r.method << " FAP " << r.fap;
    }
  }
  EXPECT_GT(limited, 0);  // the py-feat clips go beyond (README)
}

}  // namespace
}  // namespace fba::bench
