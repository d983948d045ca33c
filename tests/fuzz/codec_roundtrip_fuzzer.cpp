// Fuzz target: a random track and random encoder options from the input bytes, encoded and
// decoded. The encoder either refuses with a message or produces a stream that decodes to the
// same masks, every low-level value within the quantiser bound floor(QP * Q / 2) (or the
// error-bounded mode's max(E, that bound)), and the same bytes when encoded a second time; the
// static frames it skips come back as frames, and skipping them never costs bits.
#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "byte_source.h"

using ByteSource = fba::fuzz::ByteSource<2>;  // the corpus's format: 2 bytes per choice

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ByteSource in(data, size);
  fba::codec::EncoderOptions options;
  options.fap_quant = static_cast<int>(in.Next(32));
  options.intra_period = 1 + static_cast<int>(in.Next(40));
  options.plane_start_codes = in.Next(2) != 0;
  options.ranges = in.Next(4) == 0 ? fba::codec::RangeChoice::kFull : fba::codec::RangeChoice::kTight;
  options.max_error = in.Next(4) == 0 ? static_cast<int>(in.Next(256)) : 0;

  fba::FapTrack track;
  track.fps = 25;
  const int frames = 1 + static_cast<int>(in.Next(24));
  fba::FapMask mask;
  for (int f = 0; f < frames; ++f) {
    if (f == 0 || in.Next(16) == 0)  // occasional mask changes
      for (int n = fba::kFirstLowLevelFap; n <= fba::kNumFaps; ++n) mask.set(n - 1, in.Next(3) == 0);
    fba::FapFrame frame;
    frame.frame_number = f;
    frame.mask = mask;
    const int spread = 1 << in.Next(12);  // small to large movements
    for (int n = fba::kFirstLowLevelFap; n <= fba::kNumFaps; ++n)
      if (mask.test(n - 1))
        frame.values[n - 1] = static_cast<int32_t>(in.Next(2 * spread + 1)) - spread;
    track.frames.push_back(frame);
  }

  auto first = fba::codec::EncodeTrack(track, options);
  if (!first.ok()) {
    if (first.status().message().empty()) std::abort();
    return 0;
  }
  auto second = fba::codec::EncodeTrack(track, options);
  if (!second.ok() || second->bytes != first->bytes) std::abort();

  // Every frame comes back, the ones skip_static skipped included (held from the frame before).
  const fba::codec::DecodeResult decoded =
      fba::codec::DecodeStream(first->bytes, {.lr_copy = false, .output = {.hold_explicit = false}});
  if (!decoded.error.ok() || decoded.track.frames.size() != track.frames.size()) std::abort();
  // Skipping static frames never costs bits.
  fba::codec::EncoderOptions coded_all = options;
  coded_all.skip_static = false;
  auto unskipped = fba::codec::EncodeTrack(track, coded_all);
  if (!unskipped.ok() || unskipped->bytes.size() < first->bytes.size()) std::abort();
  for (size_t f = 0; f < track.frames.size(); ++f) {
    const fba::FapFrame& want = track.frames[f];
    const fba::FapFrame& got = decoded.track.frames[f];
    if (got.mask != want.mask) std::abort();
    for (int n = fba::kFirstLowLevelFap; n <= fba::kNumFaps; ++n) {
      if (!want.has(n)) continue;
      const int64_t bound = std::max<int64_t>(
          options.max_error, static_cast<int64_t>(fba::Fap(n).qp) * options.fap_quant / 2);
      const int64_t err = static_cast<int64_t>(got.value(n)) - want.value(n);
      if (err > bound || -err > bound) std::abort();
    }
  }
  return 0;
}
