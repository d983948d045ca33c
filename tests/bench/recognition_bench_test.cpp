// The committed recognition benchmark (tools/data/recognition_bench.csv) against a fresh run of
// `fba bench --recognition`: no accuracy may drop and no activation error grow, the library's
// default threshold must be the one the documented rule picks from the calibration table, and the
// closed-loop figures the issue asks for must hold.
#include <gtest/gtest.h>

#include <fstream>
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
    "--csv tools/data/recognition_bench.csv --plot tools/data/recognition_bench.svg";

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

const Values& Fresh() {
  static const Values values = [] {
    testing::TempDir tmp;
    const std::string path = tmp.file("recognition.csv");
    std::string args = "bench --recognition --no-timing --csv '" + path + "'";
    if (testing::HaveShared()) args += " --corpus '" + (testing::CorpusDir() / "fap").string() + "'";
    const auto r = testing::RunCli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto parsed = testing::ParseCsv(Slurp(path));
    EXPECT_TRUE(parsed.has_value()) << "unreadable recognition CSV";
    return parsed ? ToValues(*parsed) : Values{};
  }();
  return values;
}

double Summary(const std::string& noise, const std::string& metric) {
  const auto it = Fresh().find({"summary", "test", noise, metric, "value"});
  EXPECT_NE(it, Fresh().end()) << metric << " at " << noise << " px";
  return it == Fresh().end() ? -1 : std::stod(it->second);
}

// One test, so the benchmark runs once per ctest run (each test is its own process).
TEST(RecognitionBench, FreshRunAgainstTheCommittedTableTheThresholdRuleAndTheIssuesFigures) {
  SCOPED_TRACE("the committed table");
  const auto committed_csv = testing::ParseCsv(Slurp((testing::SourceDir() / "tools/data/recognition_bench.csv").string()));
  ASSERT_TRUE(committed_csv.has_value()) << "tools/data/recognition_bench.csv is missing or malformed; " << kRegenerate;
  const Values committed = ToValues(*committed_csv);
  ASSERT_FALSE(Fresh().empty());
  std::ostringstream worse, changed;
  size_t compared = 0;
  for (const auto& [key, old_value] : committed) {
    const auto& [table, set, noise, row, column] = key;
    if ((table == "corpus" || table == "corpus_frames") && !testing::HaveShared()) continue;
    const auto it = Fresh().find(key);
    const std::string label = table + " " + set + " " + noise + " " + row + " " + column;
    if (it == Fresh().end()) {
      worse << "  " << label << ": missing from the fresh run\n";
      continue;
    }
    ++compared;
    if (it->second == old_value) continue;
    changed << "  " << label << ": " << old_value << " -> " << it->second << "\n";
    if (table == "summary") {
      const double before = std::stod(old_value), now = std::stod(it->second);
      const bool lower_is_better = row.find("error") != std::string::npos;
      const bool counts = row.find("frames") != std::string::npos;
      if (counts || (lower_is_better ? now > before + 1e-9 : now < before - 1e-9))
        worse << "  " << label << ": " << old_value << " -> " << it->second << "\n";
    }
    if (table == "corpus" && column == "right" && it->second < old_value)
      worse << "  " << label << ": was right, is not any more\n";
  }
  EXPECT_GT(compared, 100u);
  EXPECT_TRUE(worse.str().empty()) << "recognition got worse:\n" << worse.str() << kRegenerate;
  if (!changed.str().empty()) std::cout << "recognition figures changed (none worse):\n" << changed.str() << kRegenerate << "\n";

  SCOPED_TRACE("the threshold rule");
  const auto chosen = Fresh().find({"threshold_choice", "calibration", "1.0", "max J, middle of ties", "chosen"});
  ASSERT_NE(chosen, Fresh().end());
  EXPECT_DOUBLE_EQ(std::stod(chosen->second), synthesis::kDefaultRecognitionThreshold)
      << "the calibration table now picks another threshold: set kDefaultRecognitionThreshold "
         "(synthesis/recognize.h) and the README's table to it";

  SCOPED_TRACE("the issue's closed-loop figures");
  EXPECT_GE(Summary("0.0", "archetype_apex_top1"), 0.98);
  EXPECT_GE(Summary("0.0", "archetype_apex_labelled_right"), 0.98);
  EXPECT_GE(Summary("0.0", "archetype_scaled_apex_top1"), 0.98);
  EXPECT_GE(Summary("1.0", "archetype_apex_top1"), 0.90);
  EXPECT_GE(Summary("0.0", "neutral_none"), 0.95);
  EXPECT_GE(Summary("0.0", "word_category_apex_right"), 0.85);
  EXPECT_LE(Summary("0.0", "word_activation_error_median"), 0.5);
  EXPECT_LE(Summary("0.0", "archetype_scaled_activation_error_median"), 0.5);
}

}  // namespace
}  // namespace fba
