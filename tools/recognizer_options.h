// The recognizer options that `fba recognize` and `fba analyze --send` share (profile and word
// files, threshold, hysteresis, angles, the F5 reading, wheel blends), and the recognizer built
// from them (synthesis/recognize.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "synthesis/recognize.h"

namespace fba::cli {

struct RecognizerArgs {
  std::vector<std::string> profile_files, word_files;
  std::optional<double> threshold;
  double hysteresis = 0.1;
  std::string angles = "whissell";
  std::string lower_lip = "printed";
  bool no_wheel_blends = false;
  bool no_neutral_hypothesis = false;
};

void AddRecognizerOptions(CLI::App* cmd, RecognizerArgs& args);

// Loads the files and creates the recognizer; throws CliError with the one-line message.
synthesis::Recognizer BuildRecognizer(const RecognizerArgs& args);

}  // namespace fba::cli
