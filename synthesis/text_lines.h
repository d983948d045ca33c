// Line-oriented scanning shared by the three text formats of the synthesis layer (profiles,
// emotion words, timelines): one record a line, '#' starts a comment, fields split on blanks.
// Every parser reports errors as "source:line: ..." and refuses oversized input before
// allocating for it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fba/status.h"

namespace fba::synthesis {

inline constexpr size_t kMaxTextBytes = size_t{4} << 20;  // 4 MiB per file
inline constexpr size_t kMaxLineBytes = 4096;
inline constexpr size_t kMaxFieldsPerLine = 64;

struct TextLine {
  int number = 0;                        // 1-based
  std::vector<std::string_view> fields;  // views into the caller's text
};

// Splits text into non-empty, comment-stripped lines of fields. Accepts LF and CRLF.
Result<std::vector<TextLine>> SplitTextLines(std::string_view text, std::string_view source_name);

// Strict number parsing (the whole field, finite values only, locale-independent).
std::optional<double> ParseDouble(std::string_view field);
std::optional<long long> ParseInteger(std::string_view field);

// "source:line: message"
Status LineError(std::string_view source_name, int line, std::string_view message);

// A field split at its first '=' ("onset=0.5" -> {"onset", "0.5"}); value empty when no '='.
struct KeyValue {
  std::string_view key;
  std::string_view value;
  bool has_value = false;
};
KeyValue SplitKeyValue(std::string_view field);

std::string Lowercase(std::string_view text);

// Levenshtein distance, capped: returns cap + 1 as soon as the distance must exceed cap.
int EditDistance(std::string_view a, std::string_view b, int cap);

// Up to max_count candidates close to word, nearest first, for "did you mean" messages.
std::vector<std::string> CloseMatches(std::string_view word, const std::vector<std::string>& candidates,
                                      size_t max_count = 4);

}  // namespace fba::synthesis
