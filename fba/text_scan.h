// Line and field scanning shared by the text readers of every layer (.fap files in fba_core,
// landmark CSVs in fba_analysis): physical line numbering over LF / CRLF / CR, comment and
// blank-line skipping, whitespace tokens, comma-separated fields, strict number parsing and
// bounded quoting of offending input for one-line error messages. Everything works on views
// into the caller's text; nothing is copied or collected.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace fba::text {

bool IsBlank(char c);  // space, tab, CR, VT, FF
std::string_view Trim(std::string_view s);

// A token as it may appear inside a one-line message: single-quoted, at most 40 characters,
// control and non-ASCII bytes as \xNN.
std::string Quote(std::string_view token);

// Whitespace-separated tokens of one line, produced one at a time.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : rest_(line) {}
  bool Next(std::string_view& token);
  int64_t CountRemaining() const;  // without consuming them

 private:
  std::string_view rest_;
};

// Comma-separated fields of one line, each trimmed of surrounding blanks (so both "a,b" and
// OpenFace's "a, b" read the same). A field wholly enclosed in double quotes loses the quotes
// and may contain commas; doubled quotes inside are kept as written.
class CsvFields {
 public:
  explicit CsvFields(std::string_view line) : rest_(line), done_(false) {}
  bool Next(std::string_view& field);

 private:
  std::string_view rest_;
  bool done_;
};

// The meaningful lines of a text: whole-line comments (first non-blank character '#') and blank
// lines are skipped. Line ends may be LF, CRLF or a lone CR; numbering counts physical lines.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool Next(std::string_view& line, int64_t& number);
  int64_t physical_lines() const { return physical_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int64_t physical_ = 0;
};

// The whole token must be an integer (an optional leading '+' is accepted). out_of_range is set
// for integers beyond int64 (the function then returns true so the caller can say so).
bool ParseInt64(std::string_view token, int64_t& value, bool& out_of_range);
// The whole token must be a finite number in C locale form; NaN and infinities are refused.
bool ParseDouble(std::string_view token, double& value);

}  // namespace fba::text
