#include "tools/recognizer_options.h"

#include "tools/commands.h"
#include "tools/track_summary.h"

namespace fba::cli {

namespace syn = fba::synthesis;

void AddRecognizerOptions(CLI::App* cmd, RecognizerArgs& args) {
  cmd->add_option("--profiles", args.profile_files, "profile file(s) adding or replacing profiles (synthesis/README.md)");
  cmd->add_option("--words", args.word_files, "word file(s) adding or overriding emotion words");
  cmd->add_option("--threshold", args.threshold,
                  "belief below which a frame is 'none', 0..1 (default " +
                      FormatNumber(syn::kDefaultRecognitionThreshold) + ", chosen in synthesis/README.md)");
  cmd->add_option("--hysteresis", args.hysteresis,
                  "seconds a new label must hold before it starts a segment (default 0.1, at least 2 frames)");
  cmd->add_option("--angles", args.angles, "which words belong to a category: whissell (default) or grid angles")
      ->check(CLI::IsMember({"whissell", "grid"}));
  cmd->add_option("--lower-lip", args.lower_lip,
                  "Table 3's raise_b_midlip sign: printed (default) or physical (synthesis/README.md)")
      ->check(CLI::IsMember({"printed", "physical"}));
  cmd->add_flag("--no-wheel-blends", args.no_wheel_blends,
                "match the profiles only, not the blends of neighbouring archetypes");
  cmd->add_flag("--no-neutral-hypothesis", args.no_neutral_hypothesis,
                "label by belief and threshold only; by default a frame the neutral face explains as well as the best "
                "profile, given the noise estimated from the track, is 'none' (synthesis/README.md)");
}

syn::Recognizer BuildRecognizer(const RecognizerArgs& args) { return ValueOrThrow(MakeRecognizer(args)); }

}  // namespace fba::cli
