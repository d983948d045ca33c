#include "tools/commands.h"

namespace fba::cli {

void AddBenchCommand(CLI::App&) {}

}  // namespace fba::cli
