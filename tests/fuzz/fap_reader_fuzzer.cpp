// Fuzz target: the tolerant .fap reader. Any bytes must give a track or a clean error; a
// track that was read must survive write -> read unchanged; and the stream reader, fed the
// same bytes in chunks, must give the same frames, warnings and error.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "fba/fap_file.h"

namespace {

// Chunk sizes 1..16 taken in turn from the input's own bytes, so each input splits its own way.
void CheckStreamedAgrees(std::string_view text, const fba::Result<fba::FapReadResult>& whole) {
  fba::FapStreamReader reader;
  std::vector<fba::FapFrame> frames;
  fba::FapFrame frame;
  size_t pos = 0, turn = 0;
  for (;;) {
    auto event = reader.Next(frame);
    if (!event.ok()) {
      if (whole.ok() || event.status().message() != whole.status().message()) std::abort();
      return;
    }
    if (*event == fba::FapReadEvent::kEndOfFile) break;
    if (*event == fba::FapReadEvent::kFrame) {
      frames.push_back(frame);
    } else if (pos == text.size()) {
      reader.PushEnd();
    } else {
      const size_t n = std::min(text.size() - pos, size_t{1} + static_cast<uint8_t>(text[turn++ % text.size()]) % 16);
      reader.Push(text.substr(pos, n));
      pos += n;
    }
  }
  if (!whole.ok() || frames != whole->track.frames || reader.warnings() != whole->warnings ||
      reader.header().fps != whole->track.fps || reader.header().name != whole->track.name)
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto first = fba::ReadFapText(text, {});
  CheckStreamedAgrees(text, first);
  if (!first.ok()) {
    if (first.status().message().empty()) std::abort();  // every error must say something
    return 0;
  }
  const std::string written = fba::WriteFapText(first->track);
  auto second = fba::ReadFapText(written, {});
  if (!second.ok() || !(second->track.frames == first->track.frames) || second->track.fps != first->track.fps)
    std::abort();
  return 0;
}
