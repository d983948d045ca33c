// Fuzz target: the tolerant .fap reader. Any bytes must give a track or a clean error; a
// track that was read must survive write -> read unchanged.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fba/fap_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto first = fba::ReadFapText(text, {});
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
