// The ASCII .fap format (fba-bitstream.md §8.1): a tolerant reader for every quirk seen in
// real files and a writer of canonical version 2.1.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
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

// The reader keeps at most one line of data whole (comments pass through): a line that may
// hold data and is longer than this is an error.
inline constexpr size_t kMaxFapLineBytes = size_t{1} << 20;

Result<FapReadResult> ReadFapText(std::string_view text, const FapReadOptions& options = {});
Result<FapReadResult> ReadFapFile(const std::string& path, FapReadOptions options = {});

enum class FapReadEvent { kFrame, kNeedMoreData, kEndOfFile };

// Reads .fap text as it arrives (a pipe, a socket): Push any chunks of bytes, then pull frames
// with Next(). The parser is ReadFapText's own, so the frames, warnings and errors are exactly
// ReadFapText's for the same bytes however they are split. A frame comes out as soon as its
// value line has ended; memory holds only the text pushed and not yet pulled.
class FapStreamReader {
 public:
  explicit FapStreamReader(FapReadOptions options = {});
  ~FapStreamReader();
  FapStreamReader(FapStreamReader&&) noexcept;
  FapStreamReader& operator=(FapStreamReader&&) noexcept;

  void Push(std::string_view bytes);  // ignored after PushEnd()
  void PushEnd();

  // kFrame fills `frame`; kNeedMoreData asks for Push (or PushEnd); kEndOfFile once the text
  // has ended well (the end-of-file checks passed). An error is final: returned again on every
  // later call.
  Result<FapReadEvent> Next(FapFrame& frame);

  // Whether the first line has been read. From then on header() holds the version, name and
  // frame rate (never frames), and headerless() / declared_frames() are known.
  bool header_read() const;
  const FapTrack& header() const;
  bool headerless() const;
  int64_t declared_frames() const;
  const std::vector<std::string>& warnings() const;  // so far; each names file:line

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Canonical 2.1 in the layout the players people use read (Xface, Greta's disk and network
// readers, VREng; the conventions of every writer in the corpus): the header line
// `2.1 NAME FPS COUNT` with no trailing blank, then per frame a 68-entry mask line and a value
// line (frame number, then the masked values), each ending with one blank, LF line ends. NAME is
// FapHeaderName(track.name); FPS is the shortest text that reads back as the same rate (an
// integer rate is written as an integer); COUNT is the number of frames written. Frame numbers
// are written as the track holds them.
std::string WriteFapText(const FapTrack& track);

// Longest header name written: with the longest rate and count the header line stays well
// inside VREng's 80-byte line buffer.
inline constexpr size_t kMaxFapHeaderName = 32;

// The name as the header carries it: one token (Xface and Greta read the name with `>>` /
// `%s`, so a blank would shift every later field), i.e. blanks and control characters become
// '_'; at most kMaxFapHeaderName bytes (cut at a UTF-8 character boundary); "fba" when empty.
std::string FapHeaderName(std::string_view name);

// What the players people use would misplay in `track` as written by WriteFapText, one line
// each, prefixed with `file_name`: a frame rate that is not a whole number (Greta reads the rate
// as an integer and loads no frames, Xface truncates it to a short; `rate_option` names the
// option that writes another rate), frame numbers other than 0..COUNT-1 in order (Xface indexes
// its frames by number, VREng waits for the numbers it counts), FAP 1/2 fields beyond frame
// 8000 (Greta's disk reader keeps them in 8000-frame arrays), more than 65535 frames (VREng
// counts frames in 16 bits).
std::vector<std::string> FapPlayerWarnings(const FapTrack& track, std::string_view file_name,
                                           std::string_view rate_option);

}  // namespace fba
