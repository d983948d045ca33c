// Process CPU time for the benchmark programs: the machine is shared, so wall time alone
// overstates the cost.
#pragma once

#include <ctime>

namespace fba::cli {

inline double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace fba::cli
