// .fap text builders shared by the reader tests.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>

#include "fba/fap_file.h"

namespace fba::testing {

// A mask line of `entries` 0/1 entries (68 by default) with the given FAPs set.
inline std::string Mask(std::initializer_list<int> faps, size_t entries = kNumFaps) {
  std::string out;
  out.reserve(entries * 2);
  for (size_t i = 0; i < entries; ++i) {
    bool on = false;
    for (int f : faps) on = on || static_cast<size_t>(f - 1) == i;
    if (i > 0) out += ' ';
    out += on ? '1' : '0';
  }
  return out;
}

inline FapReadOptions Named(const std::string& name) {
  FapReadOptions o;
  o.source_name = name;
  return o;
}

}  // namespace fba::testing
