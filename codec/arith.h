// The adaptive arithmetic coder of the FAP bitstream (fba-bitstream.md §6), one state type
// for both directions: every Encode* has its Decode* twin right beside it, and both narrow the
// interval through the same function, so the two sides cannot drift.
//
// Facts (all §6, "certain"): 16-bit registers with Q1/Q2/Q3 = 16384/32768/49152; a model is
// a cumulative-frequency array with symbol 0 on top (cum[0] = total, cum[n] = 0); halving at
// 16383; only predictive models adapt; 22-zero start-code-emulation stuffing of the coded bits;
// the decoder fills 16 bits per segment and rewinds 14 at its end.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <span>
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
// (length > Q1 >= total), each shift doubles it, and it never exceeds 2^16. A width of exactly
// 1 (low = high) takes all 16 shifts: its top bits agree until the last.
inline constexpr int kMaxShiftsPerSymbol = 16;

// Exact floor(a / total) by multiplication: with inverse = ceil(2^44 / total), total <= 16383
// and a <= 65536 * total (a = length * cum, cum <= total), (a * inverse) >> 44 is exact (the
// error a / 2^44 stays below 1 / total) and the product fits 64 bits. Saves the two integer
// divisions per symbol that dominated decoding time.
inline constexpr int kInverseShift = 44;
struct InverseTable {
  std::array<uint64_t, kAcMaxFrequency + 2> inverse{};
  constexpr InverseTable() {
    for (uint32_t t = 1; t < inverse.size(); ++t) inverse[t] = ((uint64_t{1} << kInverseShift) + t - 1) / t;
  }
};
inline constexpr InverseTable kInverseTable{};
inline uint64_t TotalInverse(uint32_t total) { return kInverseTable.inverse[total]; }
// floor(width * cum / total) from cum * inverse: the place in an interval `width` wide where a
// cumulative count falls (see kInverseShift for why the product is exact and fits).
inline uint32_t ScaledBound(uint64_t cum_times_inverse, uint32_t width) {
  return static_cast<uint32_t>((cum_times_inverse * width) >> kInverseShift);
}

// Where symbol s lies in an interval `width` wide, as offsets from its low end (§6.3 steps 1-3:
// the new low is low + below, the new high low + above - 1).
struct SymbolBounds {
  uint32_t below;  // floor(width * cum[s+1] / total)
  uint32_t above;  // floor(width * cum[s] / total)
};

// A model of n symbols. Adaptive models keep the frequencies, their total and the cumulative
// count at the last symbol coded; non-adaptive models are the uniform distribution (§6.4:
// intra models are rebuilt uniform at every intra plane and never updated), cum[j] = n - j,
// stored implicitly.
//
// Why frequencies and not the cumulative array: counting s adds 1 to cum[0..s], half the model
// for the zero residual of a symmetric range, while with frequencies it adds 1 to freq[s] and
// the total. The search walks from the last symbol anyway, so it rebuilds the cumulative
// counts it passes from the one it starts at, and hands the two around s to the coder.
class AcModel {
 public:
  // cum[s] and cum[s+1] of one symbol: its part of the total is [below, above).
  struct CumRange {
    uint32_t above;
    uint32_t below;
  };

  AcModel() = default;
  AcModel(const AcModel& other) { *this = other; }
  AcModel& operator=(const AcModel& other);
  AcModel(AcModel&&) = default;  // a moved vector keeps its buffer, so the counts stay put
  AcModel& operator=(AcModel&&) = default;

  // The model keeps its counts in a vector of its own.
  void Reset(int symbols, bool adaptive);
  // The counts live in `storage` (symbols entries when adaptive), which the caller owns and
  // keeps alive: CodingModels puts all of a plane's models in one allocation. A copy of such a
  // model shares the storage until the owner calls Repoint.
  void Reset(int symbols, bool adaptive, uint16_t* storage);
  void Repoint(uint16_t* storage) { freq_ = storage; }
  const uint16_t* counts() const { return freq_; }
  int size() const { return n_; }
  bool adaptive() const { return adaptive_; }
  uint32_t total() const { return adaptive_ ? total_ : static_cast<uint32_t>(n_); }
  // TotalInverse(total()), kept current by Reset and Update: the table is 128 KB, and looking
  // it up when the model changes keeps that load off the next symbol's critical path.
  uint64_t total_inverse() const { return inverse_; }
  uint32_t frequency(int s) const { return adaptive_ ? freq_[static_cast<size_t>(s)] : 1u; }
  // cum[s] and cum[s+1]: adaptive models walk from the last symbol, |s - last| steps.
  CumRange Range(int s) const;
  uint32_t cum(int s) const { return s == n_ ? 0u : Range(s).above; }  // 0 <= s <= n (for tests)
  // The symbol s with cum[s+1] <= c < cum[s], i.e. (smallest k >= 1 with cum[k] <= c) - 1.
  int FindSymbol(uint32_t c) const;
  // The symbol whose bounds in an interval `width` wide hold `offset`, the code value's
  // distance from low (offset < width). Adaptive models only; `range` gets Range(s) and
  // `bounds` its bounds.
  //
  // This is the symbol of §6.5 step 2, c = floor(((offset + 1) * total - 1) / width) with
  // cum[s+1] <= c < cum[s], without c: for integers, c >= C exactly when (offset + 1) * total
  // > width * C, that is when offset >= floor(width * C / total). So the search compares the
  // offset with the bounds the narrowing needs anyway, and the num product leaves the chain.
  int FindSymbolAt(uint32_t offset, uint32_t width, CumRange& range, SymbolBounds& bounds) const;
  // Halve when the total has reached 16383, then count s once more (§6.2). No-op if not
  // adaptive. (One-symbol models are never updated by the coder: their counts are
  // unobservable.) `range` must be Range(s), which the coder has at hand.
  void Update(int s, CumRange range);
  void Update(int s) { Update(s, Range(s)); }

 private:
  void Halve();
  uint16_t* freq_ = nullptr;        // n entries when adaptive, each >= 1: owned_ or the caller's
  std::vector<uint16_t> owned_;
  uint32_t total_ = 0;          // their sum, cum[0]
  uint32_t cum_last_ = 0;       // cum[last_]
  int n_ = 0;
  int last_ = 0;  // the last symbol coded: where the search starts
  uint64_t inverse_ = 0;
  bool adaptive_ = false;
};

// Coder state for one direction at a time. Encoding: low, high, pending (bits to follow) and the
// zero run of emitted bits. Decoding: low, high, the code value (as its distance from low, with
// the de-stuffed bits read ahead), the zero run of read bits, and the counts of de-stuffed and
// stuffing bits that place the §6.5 rewind.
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
  // A whole low-level segment: decodes one symbol with each of `models` in order and hands it
  // to put(i, symbol), with the coder registers held in locals across symbols (the decoder's
  // hot loop). Returns the index i whose symbol left its model, or -1 when all decoded.
  template <class Put>
  int DecodeSymbols(BitReader& in, std::span<AcModel> models, Put&& put);

  // --- segment end --------------------------------------------------------------------
  // Flush (§6.5); returns the number of zeros after the segment's last 1 (the zero run the
  // decoder carries into its read-ahead).
  int FinishEncoding(BitWriter& out);
  // Rewinds `in` to the end of the segment. Fails if stuffing was violated inside the segment's
  // own bits (or anywhere, in kReferenceD mode); `violation_bit` then holds the raw position.
  [[nodiscard]] bool FinishDecoding(BitReader& in, uint64_t* violation_bit);
  // Raw position of the next bit the decoder has not used (it reads ahead; `in` is further on).
  uint64_t DecodePosition() const;

 private:
  // Shared by both directions: where symbol s lies in an interval `width` wide (SymbolBounds),
  // then the renormalisation's shifts (see Renormalise below).
  //
  // floor(width * cum / total) as (cum * inverse) * width, the same product (below 2^61, see
  // kInverseShift): cum * inverse does not wait for the width. The empty asm keeps the compiler
  // from folding width * cum back in.
  static SymbolBounds BoundsOf(uint32_t width, AcModel::CumRange range, uint64_t inverse) {
    uint64_t below = range.below * inverse, above = range.above * inverse;
    asm("" : "+r"(below), "+r"(above));
    return {ScaledBound(below, width), ScaledBound(above, width)};
  }
  // Narrows [low, high] to a symbol's bounds; returns the new width.
  static uint32_t Narrow(uint32_t& low, uint32_t& high, SymbolBounds b) {
    high = low - 1 + b.above;
    low = low + b.below;
    return b.above - b.below;
  }
  static int CommonPrefix(uint32_t low, uint32_t high) {
    return __builtin_clz(((low ^ high) << 16) | 0x8000u);  // 16 when low == high
  }
  static int ShiftCount(uint32_t low, uint32_t high, uint32_t width, int prefix);
  struct Shifts {
    int prefix;  // k: leading bits low and high agree on, shifted out
    int middle;  // e3: "low >= Q1 and high < Q3" steps after them
  };
  static Shifts Renormalise(uint32_t& low, uint32_t& high);
  // The decoder state a symbol touches, copied to locals for a run of symbols. The code value
  // is kept as its distance from low, at the top of a 64-bit word with the next de-stuffed bits
  // below it: every renormalisation shift maps low and the code value by the same x -> 2x - c
  // (c = 0 or 2^16 for a prefix bit, 2 * Q1 for a middle step), so the distance just doubles and
  // takes in the next bit, and one shift of the word does all of a symbol's steps. That keeps
  // the bit reader off the chain from one symbol to the next.
  //
  // Below the distance come the bits read ahead, then a single 1 that marks their end: with
  // fewer than 16 of them (the most one symbol can take) the marker sits above bit 31, so
  // "refill?" is one test of the low word and no count needs a register.
  //
  // The interval is kept as low and its width (high - low + 1) rather than high: narrowing
  // gives the width as above - below, and every shift doubles it, so the next symbol's width
  // is one shift away from the shift count instead of two steps after the new low and high.
  static constexpr int kOffsetShift = 48;  // bits 63..48: code - low
  static constexpr int kWindowEnd = 47;    // the marker's place with nothing read ahead
  struct DecodeRegisters {
    uint32_t low, width;
    uint64_t window;  // code - low, the bits read ahead, the end marker, zeros
  };
  static int BufferedBits(uint64_t window) { return kWindowEnd - std::countr_zero(window); }
  static bool NeedsRefill(uint64_t window) { return static_cast<uint32_t>(window) == 0; }
  DecodeRegisters LoadRegisters() const { return {low_, high_ - low_ + 1, window_}; }
  void StoreRegisters(const DecodeRegisters& r) {
    low_ = r.low;
    high_ = r.low + r.width - 1;
    window_ = r.window;
  }
  int DecodeWith(DecodeRegisters& r, BitReader& in, AcModel& m);
  // Reads ahead until at least kMaxShiftsPerSymbol bits are buffered: 32 raw bits at once where
  // no stuffing bit can be among them, else bit by bit through the stuffing bookkeeping. By
  // value, so the symbol loop's registers never need an address (and stay in registers).
  uint64_t Refill(uint64_t window, BitReader& in);
  uint64_t RefillBitByBit(uint64_t window, BitReader& in);
  uint64_t decoded_bits() const {
    return destuffed_count_ - static_cast<uint64_t>(static_cast<int64_t>(BufferedBits(window_)));
  }
  // Raw position right after de-stuffed bit `destuffed_index`: the segment start, that many
  // bits, and every stuffing bit that preceded one of them.
  uint64_t RawPositionAfter(uint64_t destuffed_index) const;
  // The data ran out here: what is read from now on are zeros past the end.
  void NoteDataEnd() { data_end_index_ = std::min(data_end_index_, destuffed_count_); }
  void EmitBit(BitWriter& out, uint32_t bit);
  void EmitBits(BitWriter& out, uint32_t bits, int count);  // count <= 16
  void EmitRun(BitWriter& out, uint32_t bit, uint32_t count);
  void EmitBitPlusPending(BitWriter& out, uint32_t bit);
  uint32_t ReadDestuffedBit(BitReader& in);
  uint32_t AfterLongZeroRun(BitReader& in, uint32_t bit);

  uint32_t low_ = 0;
  uint32_t high_ = kAcTop;
  uint32_t pending_ = 0;  // encoder: opposite bits to follow
  int zero_run_ = 0;      // zeros at the end of the bits written (encoder) or read (decoder)
  uint64_t window_ = 0;   // decoder: DecodeRegisters::window

  // Decoder bookkeeping for the rewind.
  Rewind rewind_ = Rewind::kRecommended;
  uint64_t segment_start_ = 0;    // raw position of the segment's first bit
  uint64_t destuffed_count_ = 0;  // de-stuffed bits read in this segment (decoded and buffered)
  uint64_t data_end_index_ = 0;   // de-stuffed bits read when the data ran out (zeros follow)
  uint64_t stuffing_bits_ = 0;    // stuffing bits removed in this segment
  // The de-stuffed bit each of the last stuffing bits preceded (ring, by stuffing_bits_): at
  // most 3 can lie past the segment's own bits (14 read-ahead + at most 47 buffered, and 22
  // zeros between any two stuffing bits).
  std::array<uint64_t, 4> recent_stuffing_{};
  uint64_t violation_index_ = 0;  // de-stuffed index of the first 0 where stuffing was due
  uint64_t violation_position_ = 0;
};

// ArithCoder::DecodeSymbols into symbols[i], in the copy built for this processor (see
// arith_dispatch.cpp): the decoder's low-level segments go through here.
int DecodeSymbolsTo(ArithCoder& coder, BitReader& in, std::span<AcModel> models, int* symbols);
// The copy for the x86-64 baseline, and whether DecodeSymbolsTo runs the other one (tests
// compare the two).
int DecodeSymbolsToBaseline(ArithCoder& coder, BitReader& in, std::span<AcModel> models, int* symbols);
bool DecodeSymbolsToUsesBitManipulation();

// ---------------------------------------------------------------------------------------
// Hot paths, inline so the plane decoder's symbol loop needs no calls.

inline int AcModel::FindSymbol(uint32_t c) const {
  if (!adaptive_) return n_ - 1 - static_cast<int>(c);  // cum[k] = n - k <= c  <=>  k >= n - c
  int s = 0;
  while (Range(s).below > c) ++s;  // cum[n] = 0 ends it (tests only: no need to be quick)
  return s;
}

inline AcModel::CumRange AcModel::Range(int s) const {
  if (!adaptive_) return {static_cast<uint32_t>(n_ - s), static_cast<uint32_t>(n_ - s - 1)};
  const uint16_t* freq = freq_;
  uint32_t above = cum_last_;  // cum[j]
  int j = last_;
  for (; j > s; --j) above += freq[j - 1];
  for (; j < s; ++j) above -= freq[j];
  return {above, above - freq[s]};
}

inline int AcModel::FindSymbolAt(uint32_t offset, uint32_t width, CumRange& range, SymbolBounds& bounds) const {
  // Walk from the last symbol: smooth tracks code nearby residuals one after another, so this
  // usually takes a step or two. The bounds of cum[0] (= width > offset) and of cum[n] (= 0)
  // end both walks. The last symbol's two bounds multiply cum * inverse before the width (the
  // empty asm keeps that order), so only one product waits for the width; a walk multiplies
  // each count by inverse * width. Each step keeps one count and a pointer.
  const uint16_t* const freq = freq_;
  const uint16_t* at = freq + last_;
  uint32_t above = cum_last_;  // cum[s]
  uint32_t below = above - *at;  // cum[s+1]
  uint64_t above_scaled = uint64_t{above} * inverse_, below_scaled = uint64_t{below} * inverse_;
  asm("" : "+r"(above_scaled), "+r"(below_scaled));
  bounds = {ScaledBound(below_scaled, width), ScaledBound(above_scaled, width)};
  // A walk's bound of cum, with scale = inverse * width (computed only when a walk starts).
  auto walk_bound = [](uint32_t cum, uint64_t scale) { return static_cast<uint32_t>((cum * scale) >> kInverseShift); };
  if (offset >= bounds.above) {  // the symbol lies below: cum grows towards 0
    const uint64_t scale = inverse_ * width;
    do {
      above += *--at;
      bounds.above = walk_bound(above, scale);
    } while (offset >= bounds.above);
    asm("" : "+r"(at));  // (so that the compiler does not carry the other count through the walk)
    below = above - *at;
    bounds.below = walk_bound(below, scale);
  } else if (offset < bounds.below) {  // the symbol lies above
    const uint64_t scale = inverse_ * width;
    do {
      below -= *++at;
      bounds.below = walk_bound(below, scale);
    } while (offset < bounds.below);
    asm("" : "+r"(at));
    above = below + *at;
    bounds.above = walk_bound(above, scale);
  }
  range = {above, below};
  return static_cast<int>(at - freq);
}

inline void AcModel::Update(int s, CumRange range) {
  if (!adaptive_) return;
  if (total_ == kAcMaxFrequency) [[unlikely]] {
    Halve();
    range = Range(s);
  }
  ++freq_[s];  // cum[0..s] grow by one, the rest stay
  ++total_;
  inverse_ = TotalInverse(total_);
  cum_last_ = range.above + 1;
  last_ = s;
}

// Both directions renormalise the same way (§6.3 step 4 / §6.5 step 5), without the
// data-dependent loop. While the top bits of low and high agree (high < Q2, or low >= Q2) the
// loop shifts them out: k = their common prefix. After that low = 0.., high = 1.., and each
// "low >= Q1 and high < Q3" step drops the second bit while low has 1 and high has 0 there:
// e3 = the length of that run. (Such a step keeps the top bits apart, so no prefix shift can
// follow it.) The encoder emits the prefix (pending bits after its first bit) and defers e3
// bits; the decoder shifts its code value through the same steps.
//
// The total n = k + e3 comes from the width instead of a second count after the first: every
// step doubles high - low + 1, the loop stops only once it exceeds Q1 and never goes past
// 2^16, so n is the fewest doublings f that pass Q1, or f + 1. One more step is taken when
// f stops inside the prefix, or when the pair of bits after position f is low 1, high 0. Bit
// 15 after the steps is low's 0 and high's 1 at the first differing place (or, with no
// place, the last of 16 shifts). Checked against the literal loop for every low <= high.
inline int ArithCoder::ShiftCount(uint32_t low, uint32_t high, uint32_t width, int prefix) {
  const int fewest = std::max(0, __builtin_clz(2 * width - 1) - 16);  // width * 2^f > Q1
  // (| of two 0/1 values, not ||: a branch here would be data-dependent)
  const int one_more =
      static_cast<int>(fewest < prefix) | static_cast<int>(((low & ~high) << (fewest + 1)) >> 15 & 1u);
  return fewest + one_more;
}

inline ArithCoder::Shifts ArithCoder::Renormalise(uint32_t& low, uint32_t& high) {
  const int prefix = CommonPrefix(low, high);
  const int n = ShiftCount(low, high, high - low + 1, prefix);
  low = (low << n) & 0x7FFFu;
  high = (((high << n) | ((1u << n) - 1)) & 0x7FFFu) | 0x8000u;
  return {prefix, n - prefix};
}

inline void ArithCoder::EncodeSymbol(BitWriter& out, AcModel& m, int s) {
  if (m.size() <= 1) return;  // a one-symbol model owns the whole interval: nothing changes
  const AcModel::CumRange range = m.Range(s);
  Narrow(low_, high_, BoundsOf(high_ - low_ + 1, range, m.total_inverse()));
  const uint32_t narrowed_low = low_;
  const Shifts shifts = Renormalise(low_, high_);
  if (const int k = shifts.prefix; k > 0) {
    const uint32_t prefix = narrowed_low >> (16 - k);
    const uint32_t first = prefix >> (k - 1);
    EmitBits(out, first, 1);
    EmitRun(out, first ^ 1u, pending_);
    pending_ = 0;
    EmitBits(out, prefix & ((1u << (k - 1)) - 1), k - 1);
  }
  pending_ += static_cast<uint32_t>(shifts.middle);
  m.Update(s, range);
}

inline void ArithCoder::EmitBits(BitWriter& out, uint32_t bits, int count) {
  // No stuffing can fall inside when the zero run cannot reach 22 before the last bit.
  if (zero_run_ + count <= kStuffingZeroRun) {
    if (count == 0) return;
    out.PutBits(bits, count);
    zero_run_ = bits == 0 ? zero_run_ + count : __builtin_ctz(bits);
    return;
  }
  for (int i = count - 1; i >= 0; --i) EmitBit(out, (bits >> i) & 1u);
}

// One symbol on the registers r (§6.5 decoding steps 1-5, then §6.2's update).
[[gnu::always_inline]] inline int ArithCoder::DecodeWith(DecodeRegisters& r, BitReader& in, AcModel& m) {
  if (m.size() <= 1) return 0;  // the whole interval: nothing is read, nothing changes
  if (NeedsRefill(r.window)) [[unlikely]] r.window = Refill(r.window, in);
  const uint32_t length = r.width;
  const auto offset = static_cast<uint32_t>(r.window >> kOffsetShift);  // code - low
  if (offset >= length) [[unlikely]] return -1;  // code above high
  AcModel::CumRange range;
  SymbolBounds bounds;
  int s;
  if (m.adaptive()) {
    s = m.FindSymbolAt(offset, length, range, bounds);
  } else {
    // §6.5 step 2: c = floor(num / length), num < 2^30. A double division gives it exactly (an
    // integer quotient is exact, any other lies at least 1/length below the next integer, far
    // more than the rounding error).
    const uint32_t num = (offset + 1) * m.total() - 1;
    s = m.FindSymbol(static_cast<uint32_t>(static_cast<double>(num) / length));
    range = m.Range(s);
    bounds = BoundsOf(length, range, m.total_inverse());
  }
  // Renormalise as Renormalise does, on low and the width: the steps map low to
  // (low << n) mod 2^15 and double the width n times; the code value keeps its distance.
  uint32_t low = r.low, high = 0;
  const uint32_t width = Narrow(low, high, bounds);
  const int n = ShiftCount(low, high, width, CommonPrefix(low, high));
  r.window = (r.window - (uint64_t{low - r.low} << kOffsetShift)) << n;
  r.low = (low << n) & 0x7FFFu;
  r.width = width << n;
  m.Update(s, range);
  return s;
}

// A stuffing bit can only be due among 32 raw bits read after `zero_run` zeros if their
// leading zeros complete a run of 22, or if they hold 22 zeros in a row themselves.
inline bool StuffingMayBeDue(uint32_t raw, int zero_run) {
  if (zero_run + std::countl_zero(raw) >= kStuffingZeroRun) return true;
  // Bit i of `zeros` ends up set when raw bits i, i+1, ..., i+21 are all 0.
  uint32_t zeros = ~raw;
  zeros &= zeros >> 1;  // 2 in a row
  zeros &= zeros >> 2;  // 4
  zeros &= zeros >> 4;  // 8
  zeros &= zeros >> 8;  // 16
  zeros &= zeros >> 6;  // 22
  return zeros != 0;
}

inline uint64_t ArithCoder::Refill(uint64_t window, BitReader& in) {
  if (in.remaining() >= 32) {
    const uint32_t raw = in.PeekBitsUnchecked(32);
    if (!StuffingMayBeDue(raw, zero_run_)) [[likely]] {
      in.SkipUnchecked(32);
      zero_run_ = std::countr_zero(raw);  // raw != 0: 32 zeros would hold 22
      destuffed_count_ += 32;
      // The 32 bits take the marker's place (bit 32 or above) and the marker moves below them.
      const int marker = std::countr_zero(window);
      return (window - (uint64_t{1} << marker)) | ((uint64_t{raw} << 1 | 1u) << (marker - 32));
    }
  }
  return RefillBitByBit(window, in);
}

inline int ArithCoder::DecodeSymbol(BitReader& in, AcModel& m) {
  DecodeRegisters r = LoadRegisters();
  const int s = DecodeWith(r, in, m);
  StoreRegisters(r);
  return s;
}

template <class Put>
[[gnu::always_inline]] inline int ArithCoder::DecodeSymbols(BitReader& in, std::span<AcModel> models, Put&& put) {
  DecodeRegisters r = LoadRegisters();
  for (size_t i = 0; i < models.size(); ++i) {
    const int s = DecodeWith(r, in, models[i]);
    if (s < 0) [[unlikely]] {
      StoreRegisters(r);
      return static_cast<int>(i);
    }
    put(i, s);
  }
  StoreRegisters(r);
  return -1;
}

inline uint32_t ArithCoder::ReadDestuffedBit(BitReader& in) {
  uint32_t bit = in.ReadBit();
  if (zero_run_ >= kStuffingZeroRun) [[unlikely]] bit = AfterLongZeroRun(in, bit);
  zero_run_ = bit ? 0 : zero_run_ + 1;
  ++destuffed_count_;
  return bit;
}

}  // namespace fba::codec
