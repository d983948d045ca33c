// The README's "Using the library" example: encode a track with the codec, decode it back.
#include <cstdio>

#include "codec/decoder.h"
#include "codec/encoder.h"

int main() {
  fba::FapTrack track;  // 25 frames/s
  for (int i = 0; i < 50; ++i) {
    fba::FapFrame frame;
    frame.set(3, 20 * i);  // FAP 3, open_jaw, in FAP units
    track.frames.push_back(frame);
  }
  fba::codec::EncoderOptions options;
  options.fap_quant = 0;  // lossless
  auto stream = fba::codec::EncodeTrack(track, options);
  if (!stream.ok()) return std::fprintf(stderr, "%s\n", stream.status().message().c_str()), 1;
  const fba::codec::DecodeResult decoded = fba::codec::DecodeStream(std::span<const uint8_t>(stream->bytes));
  std::printf("%zu frames in %zu bytes, decoded %zu\n", track.frames.size(), stream->bytes.size(),
              decoded.track.frames.size());
  if (!decoded.error.ok() || decoded.track.frames.size() != track.frames.size()) return 1;
  for (size_t i = 0; i < track.frames.size(); ++i)
    if (decoded.track.frames[i].value(3) != track.frames[i].value(3)) return 1;
  return 0;
}
