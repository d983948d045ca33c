// The ranges the synthesis profiles allow (synthesis/profile.h ProfileFapRange) as limits on the
// analysis' output (fba/analysis/analyze.h AnalysisOptions::fap_limits): what `fba analyze`,
// `fba recognize IN.csv` and `fba demo --analysis` apply unless --no-clamp, and what the analysis
// benchmark applies to the corpus's real tracks. The analysis library does not link the synthesis,
// so the two meet here. No CLI11: the Python module compiles profile_limits.cpp too.
#pragma once

#include <optional>
#include <string>

#include "fba/analysis/analyze.h"
#include "synthesis/profile.h"

namespace fba::cli {

inline analysis::FapLimits ProfileFapLimits() {
  analysis::FapLimits limits{};
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
    if (const auto range = synthesis::ProfileFapRange(fap))
      limits[static_cast<size_t>(fap - 1)] = analysis::FapLimit{range->low, range->high};
  return limits;
}

// One line naming the file, how many values of which FAPs the limits changed, how far the raw
// estimates went and the range they were limited to, and that --no-clamp keeps them; nullopt
// when nothing was limited.
std::optional<std::string> LimitWarning(const std::string& file, const analysis::AnalysisResult& result,
                                        const analysis::FapLimits& limits);

}  // namespace fba::cli
