// Numbers as the CLI's tables, CSVs and SVG plots print them: printf's notation, so a committed
// file is byte-identical from run to run; infinities and NaN spelled "inf", "-inf", "nan".
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace fba::cli {

// `format` is one printf conversion of a double ("%.3f", "%g").
inline std::string FormatNumber(const char* format, double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

inline std::string FormatFixed(double value, int decimals) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace fba::cli
