// Numbers as the CLI's tables, CSVs and SVG plots print them: printf's notation, so a committed
// file is byte-identical from run to run; infinities and NaN spelled "inf", "-inf", "nan".
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace fba::cli {

// "inf", "-inf" or "nan" for a value printf would spell its own way ("-nan"); empty when finite.
inline std::string NonFiniteText(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  return {};
}

// `format` is one printf conversion of a double ("%.3f", "%g"). (FormatNumber of
// track_summary.h is another thing: the shortest text that reads back as the same double.)
inline std::string FormatPrintf(const char* format, double value) {
  if (!std::isfinite(value)) return NonFiniteText(value);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

inline std::string FormatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return NonFiniteText(value);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace fba::cli
