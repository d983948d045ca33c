// The recognizer `fba recognize`, `fba analyze --send` and the Python module's fba.recognize
// build from the same choices (profile and word files, threshold, hysteresis, angles, the F5
// reading, wheel blends, the neutral hypothesis). No CLI11 here: tools/recognizer_options.h adds
// the flags, the Python module fills the struct from keyword arguments.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fba/status.h"
#include "synthesis/recognize.h"

namespace fba::cli {

struct RecognizerArgs {
  std::vector<std::string> profile_files, word_files;
  std::optional<double> threshold;
  double hysteresis = 0.1;
  std::string angles = "whissell";   // whissell | grid
  std::string lower_lip = "printed";  // printed | physical
  bool no_wheel_blends = false;
  bool no_neutral_hypothesis = false;
};

// Loads the files and creates the recognizer; errors: a file's one-line message, or the
// recognizer's (a threshold outside [0, 1], ...).
Result<synthesis::Recognizer> MakeRecognizer(const RecognizerArgs& args);

}  // namespace fba::cli
