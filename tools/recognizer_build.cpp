#include "tools/recognizer_build.h"

#include "fba/file_io.h"
#include "synthesis/profile.h"
#include "synthesis/text_lines.h"

namespace fba::cli {

namespace syn = fba::synthesis;

Result<syn::Recognizer> MakeRecognizer(const RecognizerArgs& args) {
  syn::ProfileSet profiles(args.lower_lip == "physical" ? syn::LowerLipReading::kPhysical
                                                       : syn::LowerLipReading::kAsPrinted);
  syn::WordTable words;
  for (const std::string& path : args.profile_files) {
    FBA_ASSIGN_OR_RETURN(const std::string text, ReadWholeFile(path, syn::kMaxTextBytes + 1));
    FBA_RETURN_IF_ERROR(profiles.LoadText(text, path));
  }
  for (const std::string& path : args.word_files) {
    FBA_ASSIGN_OR_RETURN(const std::string text, ReadWholeFile(path, syn::kMaxTextBytes + 1));
    FBA_RETURN_IF_ERROR(words.LoadText(text, path));
  }
  syn::RecognizerOptions options;
  if (args.threshold) options.threshold = *args.threshold;
  options.hysteresis_seconds = args.hysteresis;
  options.wheel_blends = !args.no_wheel_blends;
  options.neutral_hypothesis = !args.no_neutral_hypothesis;
  options.angles = args.angles == "grid" ? syn::AngleSet::kGrid : syn::AngleSet::kWhissell;
  return syn::Recognizer::Create(profiles, words, options);
}

}  // namespace fba::cli
