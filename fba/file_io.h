// Whole-file I/O shared by every layer's callers. Output is written to a temporary file in
// the destination folder and renamed over the target, so a failure never leaves half a file.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fba/status.h"

namespace fba {

inline constexpr uint64_t kDefaultMaxFileBytes = uint64_t{1} << 30;  // refuse inputs over 1 GiB

// Reads a whole file, or standard input for "-".
Result<std::string> ReadWholeFile(const std::string& path, uint64_t max_bytes = kDefaultMaxFileBytes);

// Writes atomically (temp file + rename), or to standard output for "-".
Status WriteFileAtomic(const std::string& path, std::string_view bytes);

}  // namespace fba
