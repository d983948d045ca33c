// Line and token machinery shared by the tolerant text readers of every layer (.fap and .bap in
// fba_core, landmark CSVs in fba_analysis): lines with any line end, whole-line '#' comments,
// blank-separated tokens, comma-separated fields, strict number parsing, the
// common header `version name fps nframes`, and one-line "file:line: ..." diagnostics.
// Internal to the readers; nothing here allocates per token, so memory follows the text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fba/status.h"

namespace fba::text {

inline constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
// Beyond this a header's rate is not a frame rate but garbage; MPEG-4's frame_rate field tops
// out at 255 anyway.
inline constexpr double kMaxFps = 1000.0;
inline constexpr int64_t kMaxDeclaredFrames = 2147483647;  // int32 max

bool IsBlank(char c);  // space, tab, CR, VT, FF
std::string_view Trim(std::string_view s);

// A token as it may appear inside a one-line message: quoted, bounded length, no control bytes.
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

struct TextLine {
  std::string_view text;        // trimmed, never empty
  int64_t number = 0;           // physical line number, 1-based
  bool comment = false;         // first non-blank character is '#'
  bool trailing_blank = false;  // the line (before its line end) ends with a space or tab
};

// Splits text into physical lines as it arrives; the one line-splitting rule of the readers.
// Line ends may be LF, CRLF or a lone CR; numbering counts physical lines; blank lines are
// always skipped. With `final` false more text may follow: a line is taken only once its end
// has arrived, and a CR at the very end waits for the next byte (CRLF is one line end). Work
// stays linear however finely the text is split: the part of a line already scanned is not
// scanned again.
class LineSplitter {
 public:
  enum class Got { kLine, kNeedMore, kEnd, kTooLong };

  // Lines that may hold data and are longer than `max_line_bytes` give kTooLong (too_long_line()
  // says which). A comment is never too long: skipped comments are dropped as they arrive, so a
  // stream reader keeps at most one line of data. Whether a line is a comment is decided within
  // its first max_line_bytes + 1 bytes, so the answer never depends on how the text was split.
  explicit LineSplitter(size_t max_line_bytes = SIZE_MAX) : max_line_bytes_(max_line_bytes) {}

  // `text` is the input not consumed yet; `consumed` says how much of it this call used.
  // `skip_comments`: comment lines are not returned.
  Got Next(std::string_view text, bool final, bool skip_comments, size_t& consumed, TextLine& line);
  int64_t physical_lines() const { return physical_; }
  int64_t too_long_line() const { return too_long_line_; }

 private:
  bool StartsComment(std::string_view raw);

  size_t max_line_bytes_;
  int64_t physical_ = 0;
  int64_t too_long_line_ = 0;
  bool dropping_comment_ = false;  // the current line is a skipped comment whose end has not arrived
  size_t scanned_ = 0;             // bytes of the current line known to hold no line end
  size_t lead_blanks_ = 0;         // blanks known to start the current line
};

// The lines of a whole text (a LineSplitter that has all of it).
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  // The next non-blank line, comments included.
  bool NextWithComments(TextLine& line) { return Take(line, false); }
  // The next meaningful line: comments are skipped too.
  bool Next(std::string_view& line, int64_t& number);
  // Whether the line last returned by Next() ended with a blank.
  bool last_had_trailing_blank() const { return last_trailing_blank_; }
  int64_t physical_lines() const { return splitter_.physical_lines(); }

 private:
  bool Take(TextLine& line, bool skip_comments);

  std::string_view text_;
  size_t pos_ = 0;
  LineSplitter splitter_;
  bool last_trailing_blank_ = false;
};

// Strict integer parsing (optional sign, "-0" allowed). Returns false when the token is not an
// integer at all; out_of_range is set when it is one but does not fit int64.
bool ParseInt64(std::string_view token, int64_t& value, bool& out_of_range);
// A finite real number in from_chars syntax (optional leading '+').
bool ParseDouble(std::string_view token, double& value);

inline bool IsMaskEntry(std::string_view token) { return token == "0" || token == "1"; }
// More than four tokens, all 0 or 1: a mask line rather than a header.
bool LooksLikeMaskLine(std::string_view line);

// Errors and warnings of one source, each a single line "name:line: what".
class Diagnostics {
 public:
  Diagnostics(std::string source_name, std::vector<std::string>& warnings)
      : source_name_(std::move(source_name)), warnings_(warnings) {}
  std::string Where(int64_t line) const { return source_name_ + ":" + std::to_string(line) + ": "; }
  Status Error(int64_t line, const std::string& what) const { return ParseError(Where(line) + what); }
  void Warn(int64_t line, const std::string& what) { warnings_.push_back(Where(line) + what); }
  // Warns the first time only; `warned` is the caller's flag for this kind of warning.
  void WarnOnce(bool& warned, int64_t line, const std::string& what);
  const std::string& source_name() const { return source_name_; }

 private:
  std::string source_name_;
  std::vector<std::string>& warnings_;
};

// The header `version name fps nframes`: version = first token, fps and nframes = last two
// tokens, name = everything between (names contain spaces and Windows paths; may be empty).
// fps must be in (0, kMaxFps], nframes in 0..kMaxDeclaredFrames. The version is checked by the
// caller: each format knows its own.
struct TextHeader {
  std::string_view version;
  std::string_view name;
  double fps = 0;
  int64_t declared_frames = 0;
};
Status ParseTextHeader(std::string_view line, int64_t number, const Diagnostics& diagnostics, TextHeader& header);

// The error text for a value line whose count does not match its mask line.
std::string ValueCountMismatch(int64_t expected, int64_t frame_number, int64_t mask_line, int64_t found);

// The warning text for a header whose frame count differs from the frames present.
std::string DeclaredFramesMismatch(int64_t declared, int64_t present);

// Appends the decimal text of `value`.
void AppendInt(std::string& out, int64_t value);
// Shortest text that parses back to the same double (25 -> "25", 29.97 -> "29.97").
std::string ShortestDouble(double value);

}  // namespace fba::text
