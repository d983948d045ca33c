#include "synthesis/text_lines.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace fba::synthesis {

Status LineError(std::string_view source_name, int line, std::string_view message) {
  return ParseError(std::string(source_name) + ":" + std::to_string(line) + ": " + std::string(message));
}

Result<std::vector<TextLine>> SplitTextLines(std::string_view text, std::string_view source_name) {
  if (text.size() > kMaxTextBytes)
    return ParseError(std::string(source_name) + ": file is " + std::to_string(text.size()) +
                      " bytes, more than the " + std::to_string(kMaxTextBytes) + " accepted");
  std::vector<TextLine> lines;
  int number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    ++number;
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.size() > kMaxLineBytes)
      return LineError(source_name, number,
                       "line is longer than " + std::to_string(kMaxLineBytes) + " characters");
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    for (const char ch : line) {
      const auto c = static_cast<unsigned char>(ch);
      if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f)
        return LineError(source_name, number, "control character in the text (is this a text file?)");
    }
    TextLine parsed;
    parsed.number = number;
    size_t i = 0;
    while (i < line.size()) {
      const char c = line[i];
      if (c == ' ' || c == '\t' || c == '\r') {
        ++i;
        continue;
      }
      size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
      if (parsed.fields.size() == kMaxFieldsPerLine)
        return LineError(source_name, number,
                         "more than " + std::to_string(kMaxFieldsPerLine) + " fields on one line");
      parsed.fields.push_back(line.substr(i, j - i));
      i = j;
    }
    if (!parsed.fields.empty()) lines.push_back(std::move(parsed));
  }
  return lines;
}

std::optional<double> ParseDouble(std::string_view field) {
  if (field.empty()) return std::nullopt;
  if (field.front() == '+') field.remove_prefix(1);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || ptr != field.data() + field.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> ParseInteger(std::string_view field) {
  if (field.empty()) return std::nullopt;
  if (field.front() == '+') field.remove_prefix(1);
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec != std::errc() || ptr != field.data() + field.size()) return std::nullopt;
  return value;
}

KeyValue SplitKeyValue(std::string_view field) {
  const size_t eq = field.find('=');
  if (eq == std::string_view::npos) return {field, {}, false};
  return {field.substr(0, eq), field.substr(eq + 1), true};
}

std::string Lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

int EditDistance(std::string_view a, std::string_view b, int cap) {
  const int la = static_cast<int>(a.size()), lb = static_cast<int>(b.size());
  if (std::abs(la - lb) > cap) return cap + 1;
  std::vector<int> previous(static_cast<size_t>(lb) + 1), current(static_cast<size_t>(lb) + 1);
  for (int j = 0; j <= lb; ++j) previous[static_cast<size_t>(j)] = j;
  for (int i = 1; i <= la; ++i) {
    current[0] = i;
    int row_min = current[0];
    for (int j = 1; j <= lb; ++j) {
      const int substitution = previous[static_cast<size_t>(j - 1)] +
                               (a[static_cast<size_t>(i - 1)] == b[static_cast<size_t>(j - 1)] ? 0 : 1);
      current[static_cast<size_t>(j)] =
          std::min({previous[static_cast<size_t>(j)] + 1, current[static_cast<size_t>(j - 1)] + 1, substitution});
      row_min = std::min(row_min, current[static_cast<size_t>(j)]);
    }
    if (row_min > cap) return cap + 1;
    std::swap(previous, current);
  }
  return std::min(previous[static_cast<size_t>(lb)], cap + 1);
}

std::vector<std::string> CloseMatches(std::string_view word, const std::vector<std::string>& candidates,
                                      size_t max_count) {
  // Allow roughly one edit per three letters, at least two: "wory" -> "worry", "angr" -> "anger".
  const int cap = std::max(2, static_cast<int>(word.size()) / 3);
  std::vector<std::pair<int, std::string>> scored;
  for (const std::string& candidate : candidates) {
    const int distance = EditDistance(word, candidate, cap);
    if (distance <= cap) scored.emplace_back(distance, candidate);
    // A prefix match ("terr" for "terrified") is as helpful as a near miss.
    else if (word.size() >= 3 && candidate.starts_with(word))
      scored.emplace_back(cap, candidate);
  }
  std::sort(scored.begin(), scored.end());
  scored.erase(std::unique(scored.begin(), scored.end()), scored.end());
  std::vector<std::string> out;
  for (const auto& [distance, candidate] : scored) {
    if (out.size() == max_count) break;
    if (std::find(out.begin(), out.end(), candidate) == out.end()) out.push_back(candidate);
  }
  return out;
}

}  // namespace fba::synthesis
