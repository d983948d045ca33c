// The adaptive arithmetic coder of the FAP bitstream (fba-bitstream.md §6), one state type
// for both directions: every Encode* has its Decode* twin right beside it, and both narrow the
// interval through the same function, so the two sides cannot drift.
//
// Facts (all §6, "certain"): 16-bit registers with Q1/Q2/Q3 = 16384/32768/49152; a model is
// a cumulative-frequency array with symbol 0 on top (cum[0] = total, cum[n] = 0); halving at
// 16383; only predictive models adapt; 22-zero start-code-emulation stuffing of the coded bits;
// the decoder fills 16 bits per segment and rewinds 14 at its end.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "codec/bit_io.h"
#include "fba/status.h"

namespace fba::codec {

inline constexpr uint32_t kAcTop = 65535;
inline constexpr uint32_t kAcQ1 = 16384;
inline constexpr uint32_t kAcQ2 = 32768;
inline constexpr uint32_t kAcQ3 = 49152;
inline constexpr uint32_t kAcMaxFrequency = 16383;
inline constexpr int kStuffingZeroRun = 22;  // after 22 zeros a '1' is stuffed
inline constexpr int kDecoderFillBits = 16;
inline constexpr int kDecoderRewindBits = 14;
// Upper bound on coded bits per symbol: after narrowing the interval is at least 1 wide
// (length > Q1 >= total), and each shift doubles it until it exceeds Q1 again.
inline constexpr int kMaxShiftsPerSymbol = 15;

// Exact floor(a / total) by multiplication: with inverse = ceil(2^44 / total), total <= 16383
// and a <= 65536 * total (a = length * cum, cum <= total), (a * inverse) >> 44 is exact (the
// error a / 2^44 stays below 1 / total) and the product fits 64 bits. Saves the two integer
// divisions per symbol that dominated decoding time.
inline constexpr int kInverseShift = 44;
uint64_t TotalInverse(uint32_t total);
inline uint32_t DivideByTotal(uint32_t a, uint64_t inverse) {
  return static_cast<uint32_t>((a * inverse) >> kInverseShift);
}

// A model of n symbols. Adaptive models keep cum[0..n] (the frequencies are the differences);
// non-adaptive models are the uniform distribution (§6.4: intra models are rebuilt uniform at
// every intra plane and never updated), cum[j] = n - j, stored implicitly.
class AcModel {
 public:
  void Reset(int symbols, bool adaptive);
  int size() const { return n_; }
  bool adaptive() const { return adaptive_; }
  uint32_t total() const { return adaptive_ ? cum_[0] : static_cast<uint32_t>(n_); }
  uint32_t cum(int s) const { return adaptive_ ? cum_[static_cast<size_t>(s)] : static_cast<uint32_t>(n_ - s); }
  // The symbol s with cum[s+1] <= c < cum[s], i.e. (smallest k >= 1 with cum[k] <= c) - 1.
  int FindSymbol(uint32_t c) const;
  // Halve when the total has reached 16383, then count s once more (§6.2). No-op if not
  // adaptive. (One-symbol models are never updated by the coder: their counts are unobservable.)
  void Update(int s);
  // freq[s] (for tests).
  uint32_t frequency(int s) const { return cum(s) - cum(s + 1); }

 private:
  std::vector<uint16_t> cum_;  // n + 1 entries when adaptive
  int n_ = 0;
  int last_ = 0;  // the last symbol coded (a search hint)
  bool adaptive_ = false;
};

// Coder state for one direction at a time. Encoding: low, high, pending (bits to follow) and the
// zero run of emitted bits. Decoding: low, high, code value, the zero run of read bits, and the
// raw position after each of the last 16 de-stuffed bits (for the §6.5 rewind rule).
class ArithCoder {
 public:
  // How the decoder ends a segment (§6.5).
  enum class Rewind : uint8_t {
    kRecommended,  // seek to the raw position after de-stuffed bit N-14; read-ahead bits are data
    kReferenceD,   // D: move back exactly 14 raw bits; a 0 where stuffing is due is an error
  };

  // --- segment start -------------------------------------------------------------------
  void StartEncoding();
  void StartDecoding(BitReader& in, Rewind rewind = Rewind::kRecommended);

  // --- one symbol ---------------------------------------------------------------------
  // Encodes s (0 <= s < m.size()) and adapts m if it is adaptive.
  void EncodeSymbol(BitWriter& out, AcModel& m, int s);
  // Decodes one symbol and adapts m if adaptive. Returns -1 if the code value left the model
  // (impossible for any bit sequence with a well-formed state; kept as a guard).
  int DecodeSymbol(BitReader& in, AcModel& m);

  // --- segment end --------------------------------------------------------------------
  // Flush (§6.5); returns the number of zeros after the segment's last 1 (the zero run the
  // decoder carries into its read-ahead).
  int FinishEncoding(BitWriter& out);
  // Rewinds `in` to the end of the segment. Fails if stuffing was violated inside the segment's
  // own bits (or anywhere, in kReferenceD mode); `violation_bit` then holds the raw position.
  [[nodiscard]] bool FinishDecoding(BitReader& in, uint64_t* violation_bit);

  // Bits the encoder has emitted in this segment so far (stuffing included).
  uint64_t encoded_bits() const { return encoded_bits_; }

 private:
  // Shared by both directions: the new interval for symbol s (§6.3 steps 1-3).
  void Narrow(const AcModel& m, int s) {
    const uint32_t length = high_ - low_ + 1;
    const uint64_t inverse = TotalInverse(m.total());
    high_ = low_ - 1 + DivideByTotal(length * m.cum(s), inverse);
    low_ = low_ + DivideByTotal(length * m.cum(s + 1), inverse);
  }
  void EmitBit(BitWriter& out, uint32_t bit);
  void EmitBitPlusPending(BitWriter& out, uint32_t bit);
  uint32_t ReadDestuffedBit(BitReader& in);

  uint32_t low_ = 0;
  uint32_t high_ = kAcTop;
  uint32_t pending_ = 0;  // encoder: opposite bits to follow
  uint32_t code_ = 0;     // decoder: code value
  int zero_run_ = 0;
  uint64_t encoded_bits_ = 0;

  // Decoder bookkeeping for the rewind.
  Rewind rewind_ = Rewind::kRecommended;
  uint64_t segment_start_ = 0;        // raw position of the segment's first bit
  uint64_t destuffed_count_ = 0;      // de-stuffed bits read in this segment
  uint64_t stuffing_bits_ = 0;        // stuffing bits removed in this segment
  uint64_t last_stuffing_index_ = 0;  // de-stuffed bit the last stuffing bit preceded
  uint64_t violation_index_ = 0;      // de-stuffed index of the first 0 where stuffing was due
  uint64_t violation_position_ = 0;
};

}  // namespace fba::codec
