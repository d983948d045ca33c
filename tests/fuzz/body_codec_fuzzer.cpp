// Fuzz target: body and face + body streams. A random body track (every BAP kind, any mask,
// small to huge movements), with a random face track for half the inputs, and random encoder
// options (bap_quant, both step tables, intra period, start codes, ranges, skip_static) from
// the input bytes. The encoder either refuses with a message or produces a stream that decodes
// (with the same step table) to every frame, the same masks, every value within
// floor(step / 2), and the same bytes when encoded again. Then the stream is damaged (a byte of
// the input's choice flipped, or cut) and decoded whole and byte by byte: no crash, an error
// with a message or a clean end, and both ways the same frames.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "byte_source.h"
#include "streaming_check.h"

namespace {

using ByteSource = fba::fuzz::ByteSource<3>;  // the corpus's format: 3 bytes per choice

void DecodeDamaged(std::span<const uint8_t> stream, const fba::codec::DecoderOptions& options) {
  const fba::codec::DecodeResult whole = fba::codec::DecodeStream(stream, options);
  if (!whole.error.ok() && whole.error.message().empty()) std::abort();
  // Byte by byte: every plane boundary falls inside a Push at least once.
  fba::fuzz::StreamingCheck check;
  check.error_as_whole = true;
  fba::fuzz::CheckStreamingMatchesWhole(stream, options, whole, check,
                                        [](const auto& a, const auto& b) { return a.body == b.body; });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ByteSource in(data, size);
  fba::codec::EncoderOptions options;
  const bool with_face = in.Next(2) != 0;
  options.object_mask = with_face ? fba::codec::kObjectMaskFaceAndBody : fba::codec::kObjectMaskBaps;
  options.bap_quant = static_cast<int>(in.Next(32));
  options.fap_quant = static_cast<int>(in.Next(8));
  options.bqp_table = in.Next(4) == 0 ? fba::BqpTable::kStandard : fba::BqpTable::kReference;
  options.intra_period = 1 + static_cast<int>(in.Next(40));
  options.plane_start_codes = in.Next(2) != 0;
  options.ranges = in.Next(4) == 0 ? fba::codec::RangeChoice::kFull : fba::codec::RangeChoice::kTight;
  options.skip_static = in.Next(4) != 0;

  fba::BapTrack body;
  fba::FapTrack face;
  const int frames = 1 + static_cast<int>(in.Next(20));
  fba::BapMask mask;
  fba::FapMask face_mask;
  for (int f = 0; f < frames; ++f) {
    if (f == 0 || in.Next(12) == 0) {  // occasional mask changes, sometimes an empty mask
      const uint32_t density = 1 + in.Next(40);
      for (int b = 1; b <= fba::kNumBaps; ++b) mask.set(static_cast<size_t>(b - 1), in.Next(density) == 0);
      for (int n = fba::kFirstLowLevelFap; n <= fba::kNumFaps; ++n) face_mask.set(n - 1, in.Next(4) == 0);
    }
    fba::BapFrame b;
    b.frame_number = f;
    const int spread = 1 << in.Next(20);  // small movements to beyond what any range holds
    const bool hold = f > 0 && in.Next(3) == 0;  // static frames for skip_static
    for (int n = 1; n <= fba::kNumBaps; ++n)
      if (mask.test(static_cast<size_t>(n - 1)))
        b.set(n, hold && body.frames.back().has(n) ? body.frames.back().value(n)
                                                   : static_cast<int32_t>(in.Next(2 * spread + 1)) - spread);
    body.frames.push_back(b);
    fba::FapFrame ff;
    ff.frame_number = f;
    for (int n = fba::kFirstLowLevelFap; n <= fba::kNumFaps; ++n)
      if (face_mask.test(n - 1)) ff.set(n, static_cast<int32_t>(in.Next(401)) - 200);
    face.frames.push_back(ff);
  }
  face.fps = body.fps = 25;

  auto encode = [&] {
    return with_face ? fba::codec::EncodeTracks(face, body, options) : fba::codec::EncodeBodyTrack(body, options);
  };
  auto first = encode();
  if (!first.ok()) {
    if (first.status().message().empty()) std::abort();
    return 0;
  }
  auto second = encode();
  if (!second.ok() || second->bytes != first->bytes) std::abort();

  fba::codec::DecoderOptions dopt;
  dopt.bqp_table = options.bqp_table;
  dopt.lr_copy = false;
  const fba::codec::DecodeResult decoded = fba::codec::DecodeStream(first->bytes, dopt);
  if (!decoded.error.ok() || decoded.body_track.frames.size() != body.frames.size()) std::abort();
  if (with_face && decoded.track.frames.size() != face.frames.size()) std::abort();
  for (size_t f = 0; f < body.frames.size(); ++f) {
    const fba::BapFrame& want = body.frames[f];
    const fba::BapFrame& got = decoded.body_track.frames[f];
    if (got.mask != want.mask) std::abort();
    for (int n = 1; n <= fba::kNumBaps; ++n) {
      if (!want.has(n)) continue;
      const int64_t bound = fba::BapStep(n, options.bap_quant, options.bqp_table) / 2;
      const int64_t err = static_cast<int64_t>(got.value(n)) - want.value(n);
      if (err > bound || -err > bound) std::abort();
    }
  }

  std::vector<uint8_t> damaged = first->bytes;
  const size_t at = in.Next(static_cast<uint32_t>(damaged.size()));
  if (in.Next(2)) damaged[at] ^= static_cast<uint8_t>(1 + in.Next(255));
  else damaged.resize(at);
  dopt.resync = in.Next(2) != 0;
  DecodeDamaged(damaged, dopt);
  return 0;
}
