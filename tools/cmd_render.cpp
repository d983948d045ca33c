#include "tools/commands.h"

namespace fba::cli {

void AddRenderCommands(CLI::App&) {}

}  // namespace fba::cli
