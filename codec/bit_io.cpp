#include "codec/bit_io.h"

#include <algorithm>
#include <utility>

namespace fba::codec {

void BitWriter::StuffToByteBoundary() {
  PutBit(0);
  while (!byte_aligned()) PutBit(1);
}

void BitWriter::Append(const BitWriter& other) {
  const uint64_t n = other.bits_;
  uint64_t i = 0;
  // Whole bytes at a time when this writer is aligned; bit by bit otherwise.
  if (byte_aligned()) {
    const uint64_t whole = n / 8;
    bytes_.insert(bytes_.end(), other.bytes_.begin(), other.bytes_.begin() + static_cast<ptrdiff_t>(whole));
    bits_ += whole * 8;
    i = whole * 8;
  }
  for (; i + 8 <= n; i += 8) PutBits(other.bytes_[i >> 3], 8);
  if (i < n) {
    const int rest = static_cast<int>(n - i);
    PutBits(static_cast<uint32_t>(other.bytes_[i >> 3]) >> (8 - rest), rest);
  }
}

void BitWriter::Truncate(uint64_t position) {
  const uint64_t rel = position - taken_bits_;
  bytes_.resize(static_cast<size_t>((rel + 7) / 8));
  if (rel % 8 != 0) bytes_.back() = static_cast<uint8_t>(bytes_.back() & (0xFF00u >> (rel % 8)));
  bits_ = rel;
}

std::vector<uint8_t> BitWriter::TakeCompleteBytesBefore(uint64_t limit) {
  const uint64_t held_limit = limit < taken_bits_ ? 0 : std::min(limit - taken_bits_, bits_);
  const uint64_t whole = held_limit / 8;
  std::vector<uint8_t> out(bytes_.begin(), bytes_.begin() + static_cast<ptrdiff_t>(whole));
  bytes_.erase(bytes_.begin(), bytes_.begin() + static_cast<ptrdiff_t>(whole));
  bits_ -= whole * 8;
  taken_bits_ += whole * 8;
  return out;
}

std::optional<uint32_t> BitReader::PeekBits(int count) const {
  if (remaining() < static_cast<uint64_t>(count)) return std::nullopt;
  if (count == 0) return 0u;
  return PeekBitsUnchecked(count);
}

std::optional<uint32_t> BitReader::PeekNextBytealigned() const {
  BitReader probe = *this;
  probe.SkipToByteBoundaryD();
  if (probe.pos_ > size_bits_) return std::nullopt;
  return probe.PeekBits(32);
}

void BitReader::SkipToByteBoundaryD() {
  const uint64_t skip = 8 - (pos_ & 7);  // 8 when aligned
  pos_ += skip;
  if (pos_ > size_bits_) {
    pos_ = size_bits_;
    overrun_ = true;
  }
}

bool BitReader::StuffingIsCanonical() const {
  BitReader probe = *this;
  if (probe.ReadBit() != 0) return false;
  while (!probe.byte_aligned())
    if (probe.ReadBit() != 1) return false;
  return !probe.overrun();
}

std::optional<size_t> FindStartCodePrefix(std::span<const uint8_t> data, size_t from) {
  for (size_t i = from; i + 3 < data.size(); ++i) {
    if (data[i + 2] > 1) {
      i += 2;  // no prefix can start at i, i+1 or i+2
      continue;
    }
    if (data[i] == 0 && data[i + 1] == 0 && data[i + 2] == 1) return i;
  }
  return std::nullopt;
}

}  // namespace fba::codec
