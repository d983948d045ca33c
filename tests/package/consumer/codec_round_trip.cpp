// The README's "Using the library" example, as a program: encode a track with the codec,
// decode it back, and check every value came back within the quantiser's bound.
#include <cstdio>
#include <cstdlib>

#include "codec/decoder.h"
#include "codec/encoder.h"

int main() {
  // --- the README example ---
  fba::FapTrack track;                                   // 25 frames/s
  for (int i = 0; i < 50; ++i) {
    fba::FapFrame frame;
    frame.set(3, 20 * i);                                // FAP 3, open_jaw, in FAP units
    track.frames.push_back(frame);
  }
  auto stream = fba::codec::EncodeTrack(track, {});      // Result<EncodedStream>; stream->bytes
  auto decoded = fba::codec::DecodeStream(std::span<const uint8_t>(stream->bytes));  // .track, .error
  // --- end of the example ---
  if (!stream.ok() || !decoded.error.ok()) return 1;
  std::printf("%zu frames in %zu bytes, decoded %zu\n", track.frames.size(), stream->bytes.size(),
              decoded.track.frames.size());
  if (decoded.track.frames.size() != track.frames.size()) return 1;
  const int bound = fba::Fap(3).qp * fba::codec::EncoderOptions{}.fap_quant / 2;  // floor(QP_i * fap_quant / 2)
  for (size_t i = 0; i < track.frames.size(); ++i)
    if (std::abs(decoded.track.frames[i].value(3) - track.frames[i].value(3)) > bound) return 1;
  return 0;
}
