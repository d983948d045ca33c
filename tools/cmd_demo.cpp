#include "tools/commands.h"

namespace fba::cli {

void AddDemoCommand(CLI::App&) {}

}  // namespace fba::cli
