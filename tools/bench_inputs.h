// The inputs of `fba bench`: by default the track the repo ships (the embedded demo) plus a
// synthesized set (each archetype alone, then the built-in mixed timeline, fixed seed), or the
// .fap files and folders given on the command line.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fba/status.h"
#include "tools/bench_core.h"

namespace fba::bench {

inline constexpr double kArchetypeSeconds = 4.0;
inline constexpr uint64_t kDefaultSeed = 1;

struct LoadedInputs {
  std::vector<BenchInput> inputs;
  std::vector<std::string> warnings;  // the .fap reader's, one line each
};

// Long apex and neutral stretches (12 s): what skipping static frames is for.
inline constexpr const char* kHoldsTimeline =
    "1.0 joy onset=0.4 apex=3 offset=0.4\n"
    "6.0 sadness onset=0.6 apex=3 offset=0.6\n"
    "end 12\n";

// demo.fap (embedded), synth:joy ... synth:surprise (4 s each), synth:mixed (8 s), synth:holds
// (kHoldsTimeline, 12 s); all 25 fps.
Result<LoadedInputs> DefaultInputs();

// The regular files below `folder` whose name ends in `extension` (".fap", ".bap"), sorted.
Result<std::vector<std::filesystem::path>> FilesBelow(const std::string& folder, std::string_view extension);

// Files are read as .fap; a folder contributes every .fap below it (sorted, named by the path
// relative to the folder).
Result<LoadedInputs> LoadInputs(const std::vector<std::string>& paths);

}  // namespace fba::bench
