// Fuzz target: the synthesis timeline reader. Any bytes give a timeline or a clean error; a
// timeline that parses must format and parse back to the same keyframes, and a short one
// must synthesize without failing.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "synthesis/synthesize.h"
#include "synthesis/timeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto parsed = fba::synthesis::ParseTimeline(text, "fuzz.timeline");
  if (!parsed.ok()) {
    if (parsed.status().message().empty()) std::abort();
    return 0;
  }
  auto again = fba::synthesis::ParseTimeline(fba::synthesis::FormatTimeline(*parsed), "formatted");
  if (!again.ok() || again->keys.size() != parsed->keys.size()) std::abort();
  for (size_t i = 0; i < parsed->keys.size(); ++i)
    if (again->keys[i].time != parsed->keys[i].time || again->keys[i].intensity != parsed->keys[i].intensity)
      std::abort();
  // Synthesis cost grows with duration; keep each execution fast.
  if (fba::synthesis::TimelineDuration(*parsed) <= 4.0) {
    fba::synthesis::SynthOptions options;
    options.blinks = true;
    auto track = fba::synthesis::SynthesizeTimeline(*parsed, options);
    // Resolution may fail (unknown word, missing activation) but must say why.
    if (!track.ok() && track.status().message().empty()) std::abort();
  }
  return 0;
}
