// Reading CSV files (RFC 4180 quoting): what `fba bench` writes, conformance/manifest.csv.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fba::testing {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;  // column name -> field
};

// Splits one CSV record; quoted fields may hold commas and doubled quotes.
inline std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

// nullopt when a record's field count differs from the header's.
inline std::optional<CsvTable> ParseCsv(const std::string& text) {
  CsvTable table;
  size_t start = 0;
  bool first = true;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    std::vector<std::string> fields = SplitCsvLine(line);
    if (first) {
      table.header = std::move(fields);
      first = false;
      continue;
    }
    if (fields.size() != table.header.size()) return std::nullopt;
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < fields.size(); ++i) row[table.header[i]] = fields[i];
    table.rows.push_back(std::move(row));
  }
  if (first) return std::nullopt;
  return table;
}

}  // namespace fba::testing
