// Helpers of the robustness and corruption tests: a streaming decode that records what the API
// exposes about memory, and comparisons of streamed against whole-buffer decoding.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "codec/decoder.h"

namespace fba::codec::testing {

struct StreamedDecode {
  std::vector<DecodedFrame> frames;
  Status error;  // ok, or the final error
  std::vector<std::string> warnings;
  bool end_code = false;
  size_t peak_buffered = 0;  // StreamDecoder::buffered_bytes() after every push
  size_t bytes_pushed = 0;   // how much input the decoder asked for before it ended
  int64_t resyncs = 0;
};

// Feeds `bytes` in chunks of `chunk` bytes, pushing only when the decoder asks for more.
// A decoder asking for data after PushEnd() would hang a caller: that is a test failure.
inline StreamedDecode DecodeInChunks(std::span<const uint8_t> bytes, size_t chunk, const DecoderOptions& options) {
  StreamedDecode out;
  StreamDecoder decoder(options);
  bool ended = false;
  DecodedFrame frame;
  for (;;) {
    auto ev = decoder.Next(frame);
    if (!ev.ok()) {
      out.error = ev.status();
      break;
    }
    if (*ev == DecodeEvent::kEndOfStream) {
      out.end_code = decoder.end_code_seen();
      break;
    }
    if (*ev == DecodeEvent::kFrame) {
      out.frames.push_back(frame);
      continue;
    }
    if (ended) {
      ADD_FAILURE() << "kNeedMoreData after PushEnd()";
      break;
    }
    if (out.bytes_pushed == bytes.size()) {
      decoder.PushEnd();
      ended = true;
      continue;
    }
    const size_t n = std::min(chunk, bytes.size() - out.bytes_pushed);
    decoder.Push(bytes.subspan(out.bytes_pushed, n));
    out.bytes_pushed += n;
    out.peak_buffered = std::max(out.peak_buffered, decoder.buffered_bytes());
  }
  out.warnings = decoder.warnings();
  out.resyncs = decoder.resync_count();
  return out;
}

inline std::span<const uint8_t> AsBytes(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

// Streaming must give what whole-buffer decoding gives: the same frames (values, masks and
// plane info), the same final error and the same warnings.
inline void ExpectStreamedEqualsWhole(std::span<const uint8_t> bytes, const DecoderOptions& options,
                                      std::initializer_list<size_t> chunks) {
  const DecodeResult whole = DecodeStream(bytes, options);
  for (const size_t chunk : chunks) {
    SCOPED_TRACE("chunk " + std::to_string(chunk));
    const StreamedDecode s = DecodeInChunks(bytes, chunk, options);
    ASSERT_EQ(s.frames.size(), whole.frames.size());
    for (size_t i = 0; i < s.frames.size(); ++i) {
      ASSERT_EQ(s.frames[i].frame, whole.frames[i].frame) << "frame " << i;
      ASSERT_EQ(s.frames[i].plane.bit_offset, whole.frames[i].plane.bit_offset) << "frame " << i;
      ASSERT_EQ(s.frames[i].plane.temporal, whole.frames[i].plane.temporal) << "frame " << i;
    }
    EXPECT_EQ(s.error.message(), whole.error.message());
    EXPECT_EQ(s.end_code, whole.end_code);
    // Compared one by one: a whole-vector message could be megabytes.
    EXPECT_EQ(s.warnings.size(), whole.warnings.size());
    for (size_t i = 0; i < std::min(s.warnings.size(), whole.warnings.size()); ++i) {
      ASSERT_EQ(s.warnings[i], whole.warnings[i]) << "warning " << i;
    }
  }
}

}  // namespace fba::codec::testing
