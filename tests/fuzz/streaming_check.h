// The streaming decoder against the whole-buffer decode of the same bytes, for the fuzz targets
// that decode streams (stream_decoder, body_codec). Aborts unless StreamDecoder, fed `chunk`
// bytes at a time and then PushEnd() once, gives the frames of `whole` (each compared by
// `same_frame`), never asks for more data after the end (a hang), keeps its buffer within
// `max_buffered` bytes, and on an error stops with a message (`error_as_whole`: the very message
// of the whole decode).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <span>

#include "codec/decoder.h"

namespace fba::fuzz {

struct StreamingCheck {
  size_t chunk = 1;
  size_t max_buffered = static_cast<size_t>(-1);
  bool error_as_whole = false;
};

template <typename SameFrame>
void CheckStreamingMatchesWhole(std::span<const uint8_t> stream, const codec::DecoderOptions& options,
                                const codec::DecodeResult& whole, const StreamingCheck& check,
                                SameFrame same_frame) {
  codec::StreamDecoder decoder(options);
  size_t fed = 0, frames = 0;
  codec::DecodedFrame frame;
  for (;;) {
    auto event = decoder.Next(frame);
    if (!event.ok()) {
      if (event.status().message().empty()) std::abort();
      if (check.error_as_whole && event.status().message() != whole.error.message()) std::abort();
      break;
    }
    if (*event == codec::DecodeEvent::kEndOfStream) break;
    if (*event == codec::DecodeEvent::kFrame) {
      if (frames >= whole.frames.size() || !same_frame(whole.frames[frames], frame)) std::abort();
      ++frames;
      continue;
    }
    if (fed > stream.size()) std::abort();  // more data asked for after PushEnd
    if (fed == stream.size()) {
      decoder.PushEnd();
      ++fed;
      continue;
    }
    const size_t n = std::min(check.chunk, stream.size() - fed);
    decoder.Push(stream.subspan(fed, n));
    fed += n;
    if (decoder.buffered_bytes() > check.max_buffered) std::abort();
  }
  if (frames != whole.frames.size()) std::abort();
}

}  // namespace fba::fuzz
