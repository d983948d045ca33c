// Bit-level I/O for the FBA bitstream (fba-bitstream.md §1): an MSB-first writer and a
// bounds-checked MSB-first reader, start codes, next_start_code stuffing and start-code search.
// The arithmetic-coded bits (with their 22-zero emulation stuffing) go through arith.h, which
// sits on top of these two classes.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace fba::codec {

// Start codes (§1.1). The "old" values are accepted on input only.
inline constexpr uint32_t kObjectStartCode = 0x000001BA;
inline constexpr uint32_t kOldObjectStartCode = 0x00000101;
inline constexpr uint32_t kPlaneStartCode = 0x000001BB;
inline constexpr uint32_t kOldPlaneStartCode = 0x00000103;
inline constexpr uint32_t kEndCode = 0x000001B1;  // visual_object_sequence_end_code

inline bool IsPlaneStartCode(uint32_t code) { return code == kPlaneStartCode || code == kOldPlaneStartCode; }
inline bool IsObjectStartCode(uint32_t code) { return code == kObjectStartCode || code == kOldObjectStartCode; }

// Appends bits MSB first. Complete bytes can be taken out while writing goes on (streaming
// output); bit positions stay absolute, counted from the first bit ever written.
class BitWriter {
 public:
  void PutBit(uint32_t bit) {
    if ((bits_ & 7) == 0) bytes_.push_back(0);
    if (bit) bytes_.back() = static_cast<uint8_t>(bytes_.back() | (0x80u >> (bits_ & 7)));
    ++bits_;
  }
  // The low `count` bits of `value`, most significant first. count <= 32.
  void PutBits(uint32_t value, int count) {
    while (count > 0) {
      const int used = static_cast<int>(bits_ & 7);
      if (used == 0) bytes_.push_back(0);
      const int room = 8 - used;
      const int take = count < room ? count : room;
      const uint32_t chunk = (value >> (count - take)) & ((1u << take) - 1);
      bytes_.back() = static_cast<uint8_t>(bytes_.back() | (chunk << (room - take)));
      bits_ += static_cast<uint64_t>(take);
      count -= take;
    }
  }

  // Absolute number of bits written so far.
  uint64_t position() const { return taken_bits_ + bits_; }
  bool byte_aligned() const { return (bits_ & 7) == 0; }

  // next_start_code(): a '0' then '1's up to the byte boundary; a whole 0x7F byte when the
  // position is already aligned (§1.2).
  void StuffToByteBoundary();

  // Appends every bit written to `other` (which must not have had bytes taken out).
  void Append(const BitWriter& other);
  // Drops every bit from absolute position `position` on (the encoder's roll-back of a period).
  // Precondition: first_held_bit() <= position <= position().
  void Truncate(uint64_t position);

  // Bit at an absolute position that has not been taken out yet.
  uint32_t BitAt(uint64_t absolute) const {
    const uint64_t rel = absolute - taken_bits_;
    return (bytes_[rel >> 3] >> (7 - (rel & 7))) & 1u;
  }
  // Lowest absolute position still held (not taken out).
  uint64_t first_held_bit() const { return taken_bits_; }

  // Removes and returns the complete bytes; a partial last byte stays.
  std::vector<uint8_t> TakeCompleteBytes() { return TakeCompleteBytesBefore(position()); }
  // The same, but only bytes that end at or before absolute bit `limit`.
  std::vector<uint8_t> TakeCompleteBytesBefore(uint64_t limit);
  // Everything written and still held, the last byte zero-padded.
  const std::vector<uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
  uint64_t bits_ = 0;        // bits held in bytes_
  uint64_t taken_bits_ = 0;  // bits already handed out by TakeCompleteBytes
};

// Reads bits MSB first from a byte span. It never reads out of bounds: a read past the end
// returns 0 and sets a sticky overrun flag. Positions are absolute: `base_bit` is the stream
// position of data[0] (the streaming decoder drops consumed bytes and keeps counting).
class BitReader {
 public:
  BitReader() = default;
  BitReader(std::span<const uint8_t> data, uint64_t base_bit = 0)
      : data_(data.data()), size_bits_(static_cast<uint64_t>(data.size()) * 8), base_bit_(base_bit) {}

  uint32_t ReadBit() {
    if (pos_ >= size_bits_) {
      overrun_ = true;
      return 0;
    }
    const uint32_t bit = (data_[pos_ >> 3] >> (7 - (pos_ & 7))) & 1u;
    ++pos_;
    return bit;
  }
  // count <= 32. Past the end the missing bits read as 0 (and set the overrun flag).
  uint32_t ReadBits(int count) {
    if (count > 0 && remaining() >= static_cast<uint64_t>(count)) [[likely]] {
      const uint32_t v = PeekBitsUnchecked(count);
      pos_ += static_cast<uint64_t>(count);
      return v;
    }
    uint32_t v = 0;
    for (int i = 0; i < count; ++i) v = (v << 1) | ReadBit();
    return v;
  }
  // The next `count` (1..32) bits, known to be there (remaining() >= count), without moving.
  uint32_t PeekBitsUnchecked(int count) const {
    const uint64_t byte = pos_ >> 3;
    const uint64_t size_bytes = size_bits_ >> 3;
    uint64_t window = 0;  // the 8 bytes from `byte`, zero past the end
    if (byte + 8 <= size_bytes) {
      __builtin_memcpy(&window, data_ + byte, sizeof window);
      if constexpr (std::endian::native == std::endian::little) window = __builtin_bswap64(window);
    } else {
      for (uint64_t i = 0; i < 8; ++i) window = (window << 8) | (byte + i < size_bytes ? data_[byte + i] : 0u);
    }
    return static_cast<uint32_t>((window << (pos_ & 7)) >> (64 - count));
  }
  void SkipUnchecked(int count) { pos_ += static_cast<uint64_t>(count); }
  // The next `count` (<= 32) bits without moving, or nothing if the data ends first.
  std::optional<uint32_t> PeekBits(int count) const;

  uint64_t position() const { return base_bit_ + pos_; }
  void Seek(uint64_t absolute) { pos_ = absolute - base_bit_; }
  uint64_t remaining() const { return pos_ >= size_bits_ ? 0 : size_bits_ - pos_; }
  uint64_t end_position() const { return base_bit_ + size_bits_; }
  bool byte_aligned() const { return (pos_ & 7) == 0; }
  bool overrun() const { return overrun_; }
  void ClearOverrun() { overrun_ = false; }
  // For readers that buffer ahead (the arithmetic decoder): a read past the end happened.
  void MarkOverrun() { overrun_ = true; }

  // D's nextbits_bytealigned(): the 32 bits after the next byte boundary, where an aligned
  // position always skips one whole byte (assumed to be the 0x7F stuffing; D does not check
  // it, §10.6). Nothing if the data ends first.
  std::optional<uint32_t> PeekNextBytealigned() const;
  // D's next_start_code(): skip to the boundary, a whole byte when aligned; unchecked.
  void SkipToByteBoundaryD();
  // True if the bits up to the boundary (or the whole byte when aligned) are the canonical
  // '0' + '1's stuffing. Does not move.
  bool StuffingIsCanonical() const;

 private:
  const uint8_t* data_ = nullptr;
  uint64_t size_bits_ = 0;
  uint64_t pos_ = 0;  // relative to data_
  uint64_t base_bit_ = 0;
  bool overrun_ = false;
};

// Byte offset of the next byte-aligned start-code prefix 00 00 01 at or after `from`, or
// nothing. The byte after the prefix (the start code's value) must also be present.
std::optional<size_t> FindStartCodePrefix(std::span<const uint8_t> data, size_t from);

}  // namespace fba::codec
