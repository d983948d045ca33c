#include "fba/text_lines.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace fba::text {

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsBlank(s.back())) s.remove_suffix(1);
  return s;
}

std::string Quote(std::string_view token) {
  constexpr size_t kMaxShown = 40;
  std::string out = "'";
  for (size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (token.size() > kMaxShown) out += "...";
  return out + "'";
}

bool Tokens::Next(std::string_view& token) {
  while (!rest_.empty() && IsBlank(rest_.front())) rest_.remove_prefix(1);
  if (rest_.empty()) return false;
  size_t n = 0;
  while (n < rest_.size() && !IsBlank(rest_[n])) ++n;
  token = rest_.substr(0, n);
  rest_.remove_prefix(n);
  return true;
}

int64_t Tokens::CountRemaining() const {
  Tokens copy = *this;
  std::string_view ignored;
  int64_t n = 0;
  while (copy.Next(ignored)) ++n;
  return n;
}

LineSplitter::Got LineSplitter::Next(std::string_view text, bool final, bool skip_comments, size_t& consumed,
                                     TextLine& line) {
  size_t pos = 0;
  for (;;) {
    consumed = pos;
    if (pos == text.size()) {
      if (!final) return Got::kNeedMore;
      if (dropping_comment_) ++physical_;  // a comment dropped as it came ends with the text
      dropping_comment_ = false;
      return Got::kEnd;
    }
    size_t end = pos + scanned_;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    const bool complete = final || (end < text.size() && !(text[end] == '\r' && end + 1 == text.size()));
    const std::string_view raw = text.substr(pos, end - pos);
    if (!complete) {
      // The rest of this line is still to come: kept until its end arrives, unless it is a
      // comment to skip.
      if (dropping_comment_ || (skip_comments && StartsComment(raw))) {
        dropping_comment_ = true;
        scanned_ = lead_blanks_ = 0;
        consumed = end;  // a lone CR at the end stays: it may be half of a CRLF
        return Got::kNeedMore;
      }
      if (raw.size() > max_line_bytes_) {
        too_long_line_ = physical_ + 1;
        return Got::kTooLong;
      }
      scanned_ = raw.size();
      return Got::kNeedMore;
    }
    pos = end;
    if (pos < text.size()) pos += text[pos] == '\r' && pos + 1 < text.size() && text[pos + 1] == '\n' ? 2 : 1;
    ++physical_;
    const bool dropped = dropping_comment_;
    const bool comment = dropped || StartsComment(raw);
    dropping_comment_ = false;
    scanned_ = lead_blanks_ = 0;
    if (comment && (skip_comments || dropped)) continue;
    if (!comment && raw.size() > max_line_bytes_) {
      too_long_line_ = physical_;
      return Got::kTooLong;
    }
    const std::string_view trimmed = Trim(raw);
    if (trimmed.empty()) continue;
    consumed = pos;
    line.text = trimmed;
    line.number = physical_;
    line.comment = comment;
    line.trailing_blank = raw.back() == ' ' || raw.back() == '\t';
    return Got::kLine;
  }
}

bool LineSplitter::StartsComment(std::string_view raw) {
  const size_t limit = max_line_bytes_ == SIZE_MAX ? raw.size() : std::min(raw.size(), max_line_bytes_ + 1);
  size_t i = lead_blanks_;
  while (i < limit && IsBlank(raw[i])) ++i;
  lead_blanks_ = i;
  return i < limit && raw[i] == '#';
}

bool Lines::Take(TextLine& line, bool skip_comments) {
  size_t used = 0;
  const LineSplitter::Got got = splitter_.Next(text_.substr(pos_), true, skip_comments, used, line);
  pos_ += used;
  return got == LineSplitter::Got::kLine;
}

bool Lines::Next(std::string_view& line, int64_t& number) {
  TextLine next;
  if (!Take(next, true)) return false;
  line = next.text;
  number = next.number;
  last_trailing_blank_ = next.trailing_blank;
  return true;
}

bool ParseInt64(std::string_view token, int64_t& value, bool& out_of_range) {
  out_of_range = false;
  if (token.size() > 1 && token.front() == '+' && token[1] != '-') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (end != token.data() + token.size()) return false;
  if (ec == std::errc::result_out_of_range) out_of_range = true;
  return ec == std::errc() || out_of_range;
}

bool ParseDouble(std::string_view token, double& value) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(value);
}

bool LooksLikeMaskLine(std::string_view line) {
  Tokens tokens(line);
  std::string_view token;
  int64_t n = 0;
  while (tokens.Next(token)) {
    if (!IsMaskEntry(token)) return false;
    ++n;
  }
  return n > 4;
}

void Diagnostics::WarnOnce(bool& warned, int64_t line, const std::string& what) {
  if (warned) return;
  warned = true;
  Warn(line, what);
}

Status ParseTextHeader(std::string_view line, int64_t number, const Diagnostics& diagnostics, TextHeader& header) {
  const std::string header_form = "expected a header 'version name fps nframes', found ";
  Tokens tokens(line);
  std::string_view version;
  if (!tokens.Next(version) || tokens.CountRemaining() < 2) {
    return diagnostics.Error(number, header_form + Quote(line));
  }
  size_t end = line.size();
  auto last_token = [&]() {
    const size_t stop = end;
    while (end > 0 && !IsBlank(line[end - 1])) --end;
    std::string_view token = line.substr(end, stop - end);
    while (end > 0 && IsBlank(line[end - 1])) --end;
    return token;
  };
  const std::string_view frames_token = last_token();
  const std::string_view fps_token = last_token();
  const size_t name_begin = static_cast<size_t>(version.data() + version.size() - line.data());
  header.name = end > name_begin ? Trim(line.substr(name_begin, end - name_begin)) : "";
  header.version = version;

  double version_number = 0;
  if (!ParseDouble(version, version_number)) {
    return diagnostics.Error(number, "expected a version number such as 2.1 as the first header field, found " +
                                         Quote(version));
  }
  if (!ParseDouble(fps_token, header.fps) || !(header.fps > 0 && header.fps <= kMaxFps)) {
    return diagnostics.Error(number, "expected a frame rate in (0, 1000] as the header's fps, found " +
                                         Quote(fps_token));
  }
  bool out_of_range = false;
  if (!ParseInt64(frames_token, header.declared_frames, out_of_range) || out_of_range ||
      header.declared_frames < 0 || header.declared_frames > kMaxDeclaredFrames) {
    return diagnostics.Error(number, "expected a frame count 0.." + std::to_string(kMaxDeclaredFrames) +
                                         " as the header's nframes, found " + Quote(frames_token));
  }
  return Status::Ok();
}

std::string ValueCountMismatch(int64_t expected, int64_t frame_number, int64_t mask_line, int64_t found) {
  return "expected " + std::to_string(expected) + " values after frame number " + std::to_string(frame_number) +
         " for the mask on line " + std::to_string(mask_line) + ", found " + std::to_string(found);
}

std::string DeclaredFramesMismatch(int64_t declared, int64_t present) {
  return "header declares " + std::to_string(declared) + " frames, the file has " + std::to_string(present) +
         "; keeping the " + std::to_string(present) + " present";
}

void AppendInt(std::string& out, int64_t value) {
  std::array<char, 24> buf{};
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), value).ptr;
  out.append(buf.data(), end);
}

std::string ShortestDouble(double value) {
  std::array<char, 32> buf{};
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), value).ptr;
  return std::string(buf.data(), end);
}

bool CsvFields::Next(std::string_view& field) {
  if (done_) return false;
  size_t start = 0;
  while (start < rest_.size() && IsBlank(rest_[start])) ++start;
  size_t end = start;
  if (start < rest_.size() && rest_[start] == '"') {
    // A quoted field runs to the closing quote that is not doubled.
    end = start + 1;
    while (end < rest_.size()) {
      if (rest_[end] == '"') {
        if (end + 1 < rest_.size() && rest_[end + 1] == '"') {
          end += 2;
          continue;
        }
        break;
      }
      ++end;
    }
    const size_t close = end;
    size_t comma = close < rest_.size() ? close + 1 : close;
    while (comma < rest_.size() && rest_[comma] != ',') ++comma;
    // Text between the closing quote and the comma stays part of the field (and is then not
    // a quoted field at all); only a clean "..." loses its quotes.
    const std::string_view after = Trim(rest_.substr(std::min(close + 1, rest_.size()),
                                                     comma - std::min(close + 1, rest_.size())));
    if (close < rest_.size() && after.empty()) {
      field = rest_.substr(start + 1, close - start - 1);
    } else {
      field = Trim(rest_.substr(start, comma - start));
    }
    end = comma;
  } else {
    while (end < rest_.size() && rest_[end] != ',') ++end;
    field = Trim(rest_.substr(start, end - start));
  }
  if (end >= rest_.size()) {
    done_ = true;
  } else {
    rest_.remove_prefix(end + 1);
  }
  return true;
}

}  // namespace fba::text
