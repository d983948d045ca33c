// Whole-file I/O shared by every layer's callers, and the one rule for every output: a regular
// file (or a new one) is written to a temporary file in its folder and renamed over the target,
// so a failure never leaves half a file; anything else — a FIFO, a character or block device, a
// symbolic link — is opened and written in place, so it stays what it was (a symlink stays a
// symlink and its target gets the bytes; /dev/null stays a device).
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

// Where the bytes for an output path go, for writers that open files by name (FFmpeg).
struct OutputTarget {
  std::string path;        // as requested
  std::string write_path;  // a temporary name beside `path` (replace), or `path` itself (in place)
  bool replace = false;    // rename write_path over path when done
  bool regular = false;    // the bytes land in a regular file (seekable; false for FIFOs and devices)
  int keep_mode = -1;      // permission bits of the regular file being replaced, -1 if none
};

// Decides by what `path` is now (lstat): missing or a regular file -> a temporary file to rename
// over it; a symlink, FIFO or device -> the path itself. A folder is an error.
Result<OutputTarget> PlanOutput(const std::string& path);
// Renames the temporary file into place (keeping the mode of the file it replaces); nothing for
// in-place targets.
Status FinishOutput(const OutputTarget& target);
// Removes the temporary file, if any (an in-place target keeps what was written).
void AbandonOutput(const OutputTarget& target);

// An output written as it is produced, under PlanOutput's rule; "-" is standard output.
// Destroyed without Commit(), a temporary file is removed.
class OutputFile {
 public:
  static Result<OutputFile> Open(const std::string& path);
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  Status Write(std::string_view bytes);
  Status Commit();  // close (and rename into place)
  bool in_place() const { return !target_.replace; }
  // The last Write failed because the reader closed the pipe (EPIPE, with SIGPIPE ignored): a
  // player that quit, which a streaming writer treats as the end rather than as an error.
  bool broken_pipe() const { return broken_pipe_; }

 private:
  OutputFile() = default;
  void Close();
  OutputTarget target_;
  int fd_ = -1;
  bool owns_fd_ = false;  // false for standard output
  bool broken_pipe_ = false;
};

// Writes a whole file under the same rule (the name is historical: only regular files are
// replaced atomically), or standard output for "-".
Status WriteFileAtomic(const std::string& path, std::string_view bytes);

}  // namespace fba
