#include "tools/commands.h"

namespace fba::cli {

void AddCodecCommands(CLI::App&) {}

void PrintStreamInfo(const std::string& path) { throw CliError(path + ": .fba streams are not supported yet"); }

}  // namespace fba::cli
