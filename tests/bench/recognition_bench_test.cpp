// The committed recognition benchmark (tools/data/recognition_bench.csv) against fresh runs of
// `fba bench --recognition`: the closed loop with the noise in FAP units in full, and through
// feature points on the check set (tools/data/recognition_bench_check.csv; the full points loop
// takes about 20 s). No accuracy may drop and no activation error grow, the library's default
// threshold must be the one the documented rule picks from the fap-units calibration table, and
// the closed-loop figures the issue asks for must hold where the README says they do.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include "csv_table.h"
#include "synthesis/recognize.h"
#include "test_support.h"

namespace fba {
namespace {

constexpr const char* kRegenerate =
    "regenerate with: fba bench --recognition --no-timing --corpus ../shared/corpus/fap "
    "--csv tools/data/recognition_bench.csv --plot tools/data/recognition_bench.svg; "
    "fba bench --recognition --check --csv tools/data/recognition_bench_check.csv";

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using Key = std::tuple<std::string, std::string, std::string, std::string, std::string>;  // table..column
using Values = std::map<Key, std::string>;

Values ToValues(const testing::CsvTable& csv) {
  Values values;
  for (const auto& row : csv.rows)
    values[{row.at("table"), row.at("set"), row.at("noise_px"), row.at("row"), row.at("column")}] = row.at("value");
  return values;
}

Values RunBench(const std::string& flags) {
  testing::TempDir tmp;
  const std::string path = tmp.file("recognition.csv");
  const auto r = testing::RunCli("bench --recognition --no-timing " + flags + " --csv '" + path + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto parsed = testing::ParseCsv(Slurp(path));
  EXPECT_TRUE(parsed.has_value()) << "unreadable recognition CSV";
  return parsed ? ToValues(*parsed) : Values{};
}

const Values& Fresh() {
  static const Values values = [] {
    std::string flags = "--loop fap-units";
    if (testing::HaveShared()) flags += " --corpus '" + (testing::CorpusDir() / "fap").string() + "'";
    return RunBench(flags);
  }();
  return values;
}

Values Committed(const char* name) {
  const auto csv = testing::ParseCsv(Slurp((testing::SourceDir() / "tools/data" / name).string()));
  EXPECT_TRUE(csv.has_value()) << "tools/data/" << name << " is missing or malformed; " << kRegenerate;
  return csv ? ToValues(*csv) : Values{};
}

double Summary(const Values& values, const std::string& set, const std::string& noise, const std::string& metric) {
  const auto it = values.find({"summary", set, noise, metric, "value"});
  EXPECT_NE(it, values.end()) << set << " " << metric << " at " << noise << " px";
  return it == values.end() ? -1 : std::stod(it->second);
}

double Summary(const std::string& noise, const std::string& metric) { return Summary(Fresh(), "fap-units", noise, metric); }

// Every committed row of the sets chosen is in the fresh run; summaries may only get better,
// frame counts may not change, a corpus file right before stays right. Returns the rows compared.
size_t CompareWithCommitted(const Values& committed, const Values& fresh, bool (*wanted)(const Key&)) {
  std::ostringstream worse, changed;
  size_t compared = 0;
  for (const auto& [key, old_value] : committed) {
    const auto& [table, set, noise, row, column] = key;
    if (!wanted(key)) continue;
    if ((table == "corpus" || table == "corpus_frames") && !testing::HaveShared()) continue;
    const auto it = fresh.find(key);
    const std::string label = table + " " + set + " " + noise + " " + row + " " + column;
    if (it == fresh.end()) {
      worse << "  " << label << ": missing from the fresh run\n";
      continue;
    }
    ++compared;
    if (it->second == old_value) continue;
    changed << "  " << label << ": " << old_value << " -> " << it->second << "\n";
    if (table == "summary" && row.find("threshold") == std::string::npos) {
      const double before = std::stod(old_value), now = std::stod(it->second);
      const bool lower_is_better = row.find("error") != std::string::npos;
      const bool counts = row.find("frames") != std::string::npos;
      if (counts || (lower_is_better ? now > before + 1e-9 : now < before - 1e-9))
        worse << "  " << label << ": " << old_value << " -> " << it->second << "\n";
    }
    if (table == "corpus" && column == "right" && it->second < old_value)
      worse << "  " << label << ": was right, is not any more\n";
  }
  EXPECT_TRUE(worse.str().empty()) << "recognition got worse:\n" << worse.str() << kRegenerate;
  if (!changed.str().empty()) std::cout << "recognition figures changed (none worse):\n" << changed.str() << kRegenerate << "\n";
  return compared;
}

// The issue's targets without noise, on one path's figures (metric -> value at sigma 0).
void ExpectNoiseFreeTargets(const std::function<double(const std::string&)>& at_zero) {
  EXPECT_GE(at_zero("archetype_apex_top1"), 0.98);
  EXPECT_GE(at_zero("archetype_apex_labelled_right"), 0.98);
  EXPECT_GE(at_zero("archetype_scaled_apex_top1"), 0.98);
  EXPECT_GE(at_zero("neutral_none"), 0.95);
  EXPECT_GE(at_zero("word_category_apex_right"), 0.85);
  EXPECT_LE(at_zero("word_activation_error_median"), 0.5);
  EXPECT_LE(at_zero("archetype_scaled_activation_error_median"), 0.5);
}

// One test, so the benchmark runs once per ctest run (each test is its own process).
TEST(RecognitionBench, FreshRunAgainstTheCommittedTableTheThresholdRuleAndTheIssuesFigures) {
  SCOPED_TRACE("the committed table, fap-units loop and corpus");
  const Values committed = Committed("recognition_bench.csv");
  ASSERT_FALSE(committed.empty());
  ASSERT_FALSE(Fresh().empty());
  const size_t compared = CompareWithCommitted(committed, Fresh(), [](const Key& key) {
    const std::string& set = std::get<1>(key);
    return !set.starts_with("points");
  });
  EXPECT_GT(compared, 100u);

  SCOPED_TRACE("the points loop's check set");
  const Values committed_check = Committed("recognition_bench_check.csv");
  const Values fresh_check = RunBench("--check");
  EXPECT_GT(CompareWithCommitted(committed_check, fresh_check, [](const Key&) { return true; }), 50u);
  // The check set's figures are drawn from the same run as the full table's points rows.
  EXPECT_GE(Summary(fresh_check, "points", "0.0", "archetype_apex_top1"), 0.98);
  EXPECT_GE(Summary(fresh_check, "points", "0.0", "neutral_none"), 0.95);

  SCOPED_TRACE("the threshold rule");
  const auto chosen = Fresh().find({"threshold_choice", "fap-units-calibration", "1.0", "max J, middle of ties", "chosen"});
  ASSERT_NE(chosen, Fresh().end());
  EXPECT_DOUBLE_EQ(std::stod(chosen->second), synthesis::kDefaultRecognitionThreshold)
      << "the calibration table now picks another threshold: set kDefaultRecognitionThreshold "
         "(synthesis/recognize.h) and the README's table to it";

  SCOPED_TRACE("the issue's closed-loop figures, noise in FAP units (fresh run)");
  ExpectNoiseFreeTargets([](const std::string& metric) { return Summary("0.0", metric); });
  EXPECT_GE(Summary("1.0", "archetype_apex_top1"), 0.90);
  EXPECT_GE(Summary("1.0", "archetype_apex_labelled_right"), 0.90);
  EXPECT_GE(Summary("1.0", "neutral_none"), 0.95);  // with the neutral hypothesis (94.0 % without)

  SCOPED_TRACE("the issue's figures through feature points, in the committed full run (README: what is met)");
  ExpectNoiseFreeTargets([&](const std::string& metric) { return Summary(committed, "points", "0.0", metric); });
  EXPECT_GE(Summary(committed, "points", "1.0", "archetype_apex_top1"), 0.90);
  EXPECT_GE(Summary(committed, "points", "1.0", "archetype_apex_labelled_right"), 0.90);
  // At 1 px through feature points, neutral frames called none (issue: 95 %; met in the FAP-unit
  // loop above) are short of it: README "Recognition" says by how much. The comparison above keeps
  // it from getting worse.
}

}  // namespace
}  // namespace fba
