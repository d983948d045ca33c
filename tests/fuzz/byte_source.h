// Turns a fuzzer's input bytes into choices. Each value reads kBytesPerValue bytes big-endian;
// once the input is used up it reads zeros. The width is part of each target's corpus format:
// changing it would turn the committed seeds into other inputs.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fba::fuzz {

template <int kBytesPerValue>
class ByteSource {
 public:
  ByteSource(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint32_t Next(uint32_t bound) {  // 0..bound-1
    uint32_t v = 0;
    for (int i = 0; i < kBytesPerValue; ++i) v = (v << 8) | (pos_ < size_ ? data_[pos_++] : 0);
    return bound ? v % bound : 0;
  }
  bool empty() const { return pos_ >= size_; }

 private:
  const uint8_t* data_;
  size_t size_, pos_ = 0;
};

}  // namespace fba::fuzz
