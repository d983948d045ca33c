#include "fba/fap_file.h"

#include "fba/file_io.h"

namespace fba {

Result<FapReadResult> ReadFapText(std::string_view, const FapReadOptions& options) {
  return Unsupported(options.source_name + ": .fap reading not implemented yet");
}

Result<FapReadResult> ReadFapFile(const std::string& path, FapReadOptions options) {
  FBA_ASSIGN_OR_RETURN(std::string text, ReadWholeFile(path));
  options.source_name = path;
  return ReadFapText(text, options);
}

std::string WriteFapText(const FapTrack&) { return {}; }

}  // namespace fba
