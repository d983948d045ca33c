// Builders of .bap text for the BAP reader and writer tests.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "fba/bap_file.h"

namespace fba::bap_test {

// A mask line of `entries` tokens with 1 at the given BAP numbers; `trailing` ends every entry
// with a space (Greta's style) instead of separating them.
inline std::string Mask(std::initializer_list<int> baps, int entries = 186, bool trailing = false) {
  std::string out;
  out.reserve(static_cast<size_t>(entries) * 2);
  for (int i = 1; i <= entries; ++i) {
    bool on = false;
    for (int b : baps) on = on || b == i;
    if (i > 1 && !trailing) out += ' ';
    out += on ? '1' : '0';
    if (trailing) out += ' ';
  }
  return out;
}

inline BapReadOptions Named(const std::string& name) {
  BapReadOptions o;
  o.source_name = name;
  return o;
}

// The error of a text the reader must refuse: one line, starting with `expected_prefix`.
inline std::string ErrorOf(const std::string& text, const std::string& expected_prefix) {
  auto r = ReadBapText(text, Named("h.bap"));
  EXPECT_FALSE(r.ok()) << "accepted: " << text.substr(0, 120);
  if (r.ok()) return {};
  const std::string& msg = r.status().message();
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_EQ(msg.rfind(expected_prefix, 0), 0u) << msg;
  EXPECT_LT(msg.size(), 300u) << msg;  // long tokens are shortened, never echoed whole
  return msg;
}

}  // namespace fba::bap_test
