#include "tools/commands.h"

namespace fba::cli {

void AddSynthCommands(CLI::App&) {}

}  // namespace fba::cli
