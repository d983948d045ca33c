// The ranges the synthesis profiles allow (synthesis/profile.h ProfileFapRange) as limits on the
// analysis' output (fba/analysis/analyze.h AnalysisOptions::fap_limits): what `fba analyze`,
// `fba recognize IN.csv` and `fba demo --analysis` apply unless --no-clamp, and what the analysis
// benchmark applies to the corpus's real tracks. The analysis library does not link the synthesis,
// so the two meet here.
#pragma once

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

}  // namespace fba::cli
