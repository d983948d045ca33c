// The recognizer options that `fba recognize` and `fba analyze --send` share (profile and word
// files, threshold, hysteresis, angles, the F5 reading, wheel blends), and the recognizer built
// from them (synthesis/recognize.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "synthesis/recognize.h"
#include "tools/recognizer_build.h"

namespace fba::cli {

void AddRecognizerOptions(CLI::App* cmd, RecognizerArgs& args);

// MakeRecognizer (tools/recognizer_build.h), throwing CliError with the one-line message.
synthesis::Recognizer BuildRecognizer(const RecognizerArgs& args);

}  // namespace fba::cli
