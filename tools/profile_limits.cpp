#include "tools/profile_limits.h"

#include <cstdio>

#include "fba/fap_table.h"

namespace fba::cli {

namespace an = fba::analysis;

std::optional<std::string> LimitWarning(const std::string& file, const an::AnalysisResult& result,
                                        const an::FapLimits& limits) {
  int64_t total = 0;
  std::string faps;
  for (int fap = 1; fap <= kNumFaps; ++fap) {
    const an::LimitedFap& l = result.limited[static_cast<size_t>(fap - 1)];
    const auto& limit = limits[static_cast<size_t>(fap - 1)];
    if (l.values == 0 || !limit) continue;
    total += l.values;
    std::string reach;
    char text[96];
    if (l.raw_min < limit->low) {
      std::snprintf(text, sizeof text, "down to %.0f", l.raw_min);
      reach = text;
    }
    if (l.raw_max > limit->high) {
      std::snprintf(text, sizeof text, "%sup to %.0f", reach.empty() ? "" : " and ", l.raw_max);
      reach += text;
    }
    std::snprintf(text, sizeof text, "; range [%g, %g]", limit->low, limit->high);
    faps += (faps.empty() ? "" : ", ") + std::string("FAP ") + std::to_string(fap) + " " + std::string(Fap(fap).name) +
            " " + std::to_string(l.values) + " (" + reach + text + ")";
  }
  if (total == 0) return std::nullopt;
  return file + ": " + std::to_string(total) + " estimated value" + (total == 1 ? "" : "s") +
         " beyond the ranges the synthesis profiles allow were limited to them: " + faps +
         "; --no-clamp keeps the raw estimates";
}

}  // namespace fba::cli
