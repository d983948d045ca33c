// The ASCII .fap format (fba-bitstream.md §8.1): a tolerant reader for every quirk seen in
// real files and a writer of canonical version 2.1.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fba/fap_track.h"
#include "fba/status.h"

namespace fba {

struct FapReadOptions {
  // Name used in error messages ("file:line: ...").
  std::string source_name = "<input>";
  // Frame rate for a file without a header line (SEMAINE messages). Such files are read with
  // a warning at this rate.
  double headerless_fps = 25.0;
};

struct FapReadResult {
  FapTrack track;
  std::vector<std::string> warnings;  // each a one-line message naming file:line
  bool headerless = false;
  int64_t declared_frames = 0;        // nframes of the header (0 when headerless)
};

Result<FapReadResult> ReadFapText(std::string_view text, const FapReadOptions& options = {});
Result<FapReadResult> ReadFapFile(const std::string& path, FapReadOptions options = {});

// Canonical 2.1: header, then a 68-entry mask line and a value line per frame, LF line ends.
std::string WriteFapText(const FapTrack& track);

}  // namespace fba
