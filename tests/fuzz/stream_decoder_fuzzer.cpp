// Fuzz target: the streaming decoder, fed the input in chunks whose sizes come from the first
// byte. Whatever the bytes: no crash, the decoder ends (end code, error or end of input), the
// buffer stays bounded, and streaming gives the same frames as decoding the whole buffer.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "codec/decoder.h"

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

  fba::codec::StreamDecoder decoder(options);
  size_t fed = 0, frames = 0;
  fba::codec::DecodedFrame frame;
  for (;;) {
    auto event = decoder.Next(frame);
    if (!event.ok()) {
      if (event.status().message().empty()) std::abort();
      break;
    }
    if (*event == fba::codec::DecodeEvent::kEndOfStream) break;
    if (*event == fba::codec::DecodeEvent::kFrame) {
      if (frames >= whole.frames.size() || !(whole.frames[frames].frame == frame.frame)) std::abort();
      ++frames;
      continue;
    }
    if (fed == stream.size()) {
      decoder.PushEnd();
      ++fed;  // PushEnd once; a further kNeedMoreData after it would be a hang
      continue;
    }
    if (fed > stream.size()) std::abort();
    const size_t n = std::min(chunk, stream.size() - fed);
    decoder.Push(stream.subspan(fed, n));
    fed += n;
    if (decoder.buffered_bytes() > kMaxBufferedBytes) std::abort();
  }
  if (frames != whole.frames.size()) std::abort();
  return 0;
}
