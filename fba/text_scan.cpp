#include "fba/text_scan.h"

#include <algorithm>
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

bool Lines::Next(std::string_view& line, int64_t& number) {
  while (pos_ < text_.size()) {
    const size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
    std::string_view raw = text_.substr(start, pos_ - start);
    if (pos_ < text_.size()) {
      const bool crlf = text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n';
      pos_ += crlf ? 2 : 1;
    }
    ++physical_;
    raw = Trim(raw);
    if (raw.empty() || raw.front() == '#') continue;
    line = raw;
    number = physical_;
    return true;
  }
  return false;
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

}  // namespace fba::text
