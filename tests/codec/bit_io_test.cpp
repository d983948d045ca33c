// BitWriter / BitReader: MSB-first order, bounds, sticky overrun, stuffing and peeks (§1.2).
#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <vector>

#include "codec/bit_io.h"

namespace fba::codec {
namespace {

TEST(BitIo, MsbFirstRoundTrip) {
  BitWriter w;
  w.PutBits(0b101, 3);
  w.PutBits(0x1234, 16);
  w.PutBit(1);
  EXPECT_EQ(w.position(), 20u);
  ASSERT_EQ(w.bytes().size(), 3u);
  EXPECT_EQ(w.bytes()[0], 0b10100010);  // 101 then the top 5 bits of 0x1234 (00010)
  BitReader r(w.bytes());
  EXPECT_EQ(r.ReadBits(3), 0b101u);
  EXPECT_EQ(r.ReadBits(16), 0x1234u);
  EXPECT_EQ(r.ReadBit(), 1u);
  EXPECT_EQ(r.position(), 20u);
  EXPECT_FALSE(r.overrun());
}

TEST(BitIo, ReaderNeverReadsPastTheEnd) {
  const std::vector<uint8_t> data = {0xFF};
  BitReader r(data);
  EXPECT_EQ(r.ReadBits(8), 0xFFu);
  EXPECT_FALSE(r.overrun());
  EXPECT_EQ(r.ReadBits(4), 0u);  // past the end: zeros
  EXPECT_TRUE(r.overrun());
  EXPECT_EQ(r.ReadBit(), 0u);
  EXPECT_TRUE(r.overrun());  // sticky
  EXPECT_EQ(r.position(), 8u);
  EXPECT_FALSE(r.PeekBits(1).has_value());
}

// ReadBits and PeekBits take a field in one load of up to 8 bytes when it is all there; near
// the end (fewer than 8 bytes left, or fewer bits than asked) they must still equal reading bit
// by bit, zeros and the overrun flag included.
TEST(BitIo, FieldReadsEqualBitByBitEverywhere) {
  std::mt19937 rng(20261215);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> data(rng() % 24);
    for (uint8_t& b : data) b = static_cast<uint8_t>(rng());
    BitReader fields(data);
    BitReader bits(data);
    while (bits.position() <= data.size() * 8 + 40) {
      const int count = 1 + static_cast<int>(rng() % 32);
      const std::optional<uint32_t> peeked = fields.PeekBits(count);
      uint32_t expected = 0;
      for (int i = 0; i < count; ++i) expected = (expected << 1) | bits.ReadBit();
      ASSERT_EQ(peeked.has_value(), !bits.overrun()) << "trial " << trial;
      if (peeked) {
        ASSERT_EQ(*peeked, expected) << "trial " << trial;
      }
      ASSERT_EQ(fields.ReadBits(count), expected) << "trial " << trial << " count " << count;
      ASSERT_EQ(fields.position(), bits.position());
      ASSERT_EQ(fields.overrun(), bits.overrun());
      if (bits.overrun()) break;
    }
  }
}

TEST(BitIo, NextStartCodeStuffing) {
  BitWriter w;
  w.PutBits(0b110, 3);
  w.StuffToByteBoundary();  // '0' then '1's
  EXPECT_EQ(w.bytes()[0], 0b11001111);
  w.StuffToByteBoundary();  // aligned: a whole 0x7F
  EXPECT_EQ(w.bytes()[1], 0x7F);
  BitReader r(w.bytes());
  r.ReadBits(3);
  EXPECT_TRUE(r.StuffingIsCanonical());
  r.SkipToByteBoundaryD();
  EXPECT_EQ(r.position(), 8u);
  EXPECT_TRUE(r.StuffingIsCanonical());
  r.SkipToByteBoundaryD();  // aligned: D skips a whole byte
  EXPECT_EQ(r.position(), 16u);
}

TEST(BitIo, PeekNextBytealignedSkipsAByteWhenAligned) {
  BitWriter w;
  w.PutBits(0x7F, 8);
  w.PutBits(0x000001B1, 32);
  BitReader r(w.bytes());
  EXPECT_EQ(r.PeekNextBytealigned().value(), 0x000001B1u);  // aligned at 0: skip the 0x7F
  r.ReadBits(3);
  EXPECT_EQ(r.PeekNextBytealigned().value(), 0x000001B1u);  // unaligned: to the boundary
  r.Seek(8);
  EXPECT_FALSE(r.PeekNextBytealigned().has_value());  // would skip into the code: too short
}

TEST(BitIo, AppendAndTakeKeepAbsolutePositions) {
  BitWriter a, b;
  a.PutBits(0b1, 1);
  b.PutBits(0xABCD, 16);
  b.PutBits(0b01, 2);
  a.Append(b);
  EXPECT_EQ(a.position(), 19u);
  const std::vector<uint8_t> first = a.TakeCompleteBytes();
  EXPECT_EQ(first.size(), 2u);
  EXPECT_EQ(a.first_held_bit(), 16u);
  EXPECT_EQ(a.BitAt(17), 0u);
  EXPECT_EQ(a.BitAt(18), 1u);
  a.PutBits(0x1F, 5);
  EXPECT_EQ(a.position(), 24u);
  std::vector<uint8_t> all = first;
  const std::vector<uint8_t> rest = a.TakeCompleteBytes();
  all.insert(all.end(), rest.begin(), rest.end());
  BitReader r(all);
  EXPECT_EQ(r.ReadBit(), 1u);
  EXPECT_EQ(r.ReadBits(16), 0xABCDu);
  EXPECT_EQ(r.ReadBits(2), 0b01u);
  EXPECT_EQ(r.ReadBits(5), 0x1Fu);
}

TEST(BitIo, FindStartCodePrefix) {
  const std::vector<uint8_t> data = {0x12, 0x00, 0x00, 0x00, 0x01, 0xBB, 0x00, 0x00, 0x01};
  EXPECT_EQ(FindStartCodePrefix(data, 0).value(), 2u);
  EXPECT_FALSE(FindStartCodePrefix(data, 3).has_value());  // 00 00 01 at the end lacks its value byte
  EXPECT_TRUE(IsPlaneStartCode(0x00000103));
  EXPECT_TRUE(IsObjectStartCode(0x00000101));
}

}  // namespace
}  // namespace fba::codec
