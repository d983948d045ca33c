// Fuzz target: the streaming decoder, fed the input in chunks whose sizes come from the first
// byte. Whatever the bytes: no crash, the decoder ends (end code, error or end of input), the
// buffer stays bounded, and streaming gives the same frames as decoding the whole buffer.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "codec/decoder.h"
#include "streaming_check.h"

namespace {

// A decoder must never buffer much more than one plane; planes are small (under a few
// kilobytes even with 68 FAPs at the widest ranges), so a generous bound still catches leaks.
constexpr size_t kMaxBufferedBytes = 1 << 16;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const bool resync = (data[0] & 0x80) != 0;
  const size_t chunk = 1 + (data[0] & 0x3F);
  const std::span<const uint8_t> stream(data + 1, size - 1);

  fba::codec::DecoderOptions options;
  options.source_name = "fuzz.fba";
  options.resync = resync;
  const fba::codec::DecodeResult whole = fba::codec::DecodeStream(stream, options);

  fba::fuzz::StreamingCheck check;
  check.chunk = chunk;
  check.max_buffered = kMaxBufferedBytes;
  fba::fuzz::CheckStreamingMatchesWhole(stream, options, whole, check,
                                        [](const auto& a, const auto& b) { return a.frame == b.frame; });
  return 0;
}
