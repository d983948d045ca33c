#include "tools/commands.h"

namespace fba::cli {

void AddInfoCommand(CLI::App&) {}

}  // namespace fba::cli
