#include "codec/arith.h"

namespace fba::codec {

// ---------------------------------------------------------------------------------------
// Model

namespace {

struct InverseTable {
  std::array<uint64_t, kAcMaxFrequency + 2> inverse{};
  InverseTable() {
    for (uint32_t t = 1; t < inverse.size(); ++t)
      inverse[t] = ((uint64_t{1} << kInverseShift) + t - 1) / t;
  }
};

}  // namespace

uint64_t TotalInverse(uint32_t total) {
  static const InverseTable table;
  return table.inverse[total];
}

void AcModel::Reset(int symbols, bool adaptive) {
  n_ = symbols;
  adaptive_ = adaptive;
  last_ = symbols / 2;  // a search hint only: the middle is the zero residual of symmetric ranges
  if (!adaptive) return;
  cum_.resize(static_cast<size_t>(symbols) + 1);
  for (int j = 0; j <= symbols; ++j) cum_[static_cast<size_t>(j)] = static_cast<uint16_t>(symbols - j);
}

int AcModel::FindSymbol(uint32_t c) const {
  if (!adaptive_) return n_ - 1 - static_cast<int>(c);  // cum[k] = n - k <= c  <=>  k >= n - c
  const uint16_t* cum = cum_.data();
  // Walk from the last symbol: smooth tracks code nearby residuals one after another, so this
  // usually takes a step or two. cum[0] > c and cum[n] = 0 <= c bound both walks.
  int s = last_;
  if (c >= cum[s]) {
    do {
      --s;
    } while (c >= cum[s]);
  } else {
    while (cum[s + 1] > c) ++s;
  }
  return s;
}

void AcModel::Update(int s) {
  if (!adaptive_) return;
  uint16_t* cum = cum_.data();
  if (cum[0] == kAcMaxFrequency) {
    // freq[j] = cum[j] - cum[j+1] becomes (freq[j] + 1) / 2; rebuild from the bottom up.
    uint32_t old_below = 0;  // old cum[j+1]
    uint32_t new_below = 0;  // new cum[j+1]
    for (int j = n_ - 1; j >= 0; --j) {
      const uint32_t old_here = cum[j];
      new_below += (old_here - old_below + 1) / 2;
      old_below = old_here;
      cum[j] = static_cast<uint16_t>(new_below);
    }
  }
  for (int j = 0; j <= s; ++j) ++cum[j];
  last_ = s;
}

// ---------------------------------------------------------------------------------------
// Encoder side

void ArithCoder::StartEncoding() {
  low_ = 0;
  high_ = kAcTop;
  pending_ = 0;
  zero_run_ = 0;
  encoded_bits_ = 0;
}

void ArithCoder::EmitBit(BitWriter& out, uint32_t bit) {
  if (zero_run_ == kStuffingZeroRun) {
    out.PutBit(1);
    ++encoded_bits_;
    zero_run_ = 0;
  }
  out.PutBit(bit);
  ++encoded_bits_;
  zero_run_ = bit ? 0 : zero_run_ + 1;
}

void ArithCoder::EmitBitPlusPending(BitWriter& out, uint32_t bit) {
  EmitBit(out, bit);
  for (; pending_ > 0; --pending_) EmitBit(out, bit ^ 1u);
}

void ArithCoder::EncodeSymbol(BitWriter& out, AcModel& m, int s) {
  if (m.size() <= 1) return;  // a one-symbol model owns the whole interval: nothing changes
  Narrow(m, s);
  for (;;) {
    if (high_ < kAcQ2) {
      EmitBitPlusPending(out, 0);
    } else if (low_ >= kAcQ2) {
      EmitBitPlusPending(out, 1);
      low_ -= kAcQ2;
      high_ -= kAcQ2;
    } else if (low_ >= kAcQ1 && high_ < kAcQ3) {
      ++pending_;
      low_ -= kAcQ1;
      high_ -= kAcQ1;
    } else {
      break;
    }
    low_ = 2 * low_;
    high_ = 2 * high_ + 1;
  }
  m.Update(s);
}

int ArithCoder::FinishEncoding(BitWriter& out) {
  ++pending_;
  EmitBitPlusPending(out, low_ < kAcQ1 ? 0u : 1u);
  const int trailing_zeros = zero_run_;
  low_ = 0;
  high_ = kAcTop;
  zero_run_ = 0;
  return trailing_zeros;
}

// ---------------------------------------------------------------------------------------
// Decoder side

uint32_t ArithCoder::ReadDestuffedBit(BitReader& in) {
  uint32_t bit = in.ReadBit();
  if (zero_run_ >= kStuffingZeroRun) [[unlikely]] {
    if (bit == 1 && zero_run_ == kStuffingZeroRun) {  // the stuffed '1': the next bit is data
      bit = in.ReadBit();
      zero_run_ = 0;  // the stuffing '1' ended the run
      ++stuffing_bits_;
      last_stuffing_index_ = destuffed_count_ + 1;  // it precedes de-stuffed bit number count + 1
    } else if (violation_index_ == 0) {
      // A '0' where stuffing is due. Inside the segment's own bits this is corruption; in the
      // read-ahead it is a fixed-length field that followed a long zero run (§6.5).
      violation_index_ = destuffed_count_ + 1;
      violation_position_ = in.position() - 1;
    }
  }
  zero_run_ = bit ? 0 : zero_run_ + 1;
  ++destuffed_count_;
  return bit;
}

void ArithCoder::StartDecoding(BitReader& in, Rewind rewind) {
  rewind_ = rewind;
  zero_run_ = 0;
  low_ = 0;
  high_ = kAcTop;
  code_ = 0;
  destuffed_count_ = 0;
  stuffing_bits_ = 0;
  last_stuffing_index_ = 0;
  violation_index_ = 0;
  segment_start_ = in.position();
  for (int i = 0; i < kDecoderFillBits; ++i) code_ = (code_ << 1) | ReadDestuffedBit(in);
}

int ArithCoder::DecodeSymbol(BitReader& in, AcModel& m) {
  if (m.size() <= 1) return 0;  // the whole interval: nothing is read, nothing changes
  const uint32_t length = high_ - low_ + 1;
  const uint32_t total = m.total();
  // floor(num / length) through a double division: exact, since num < 2^30 and length < 2^17
  // (an integer quotient is exact, and any other lies at least 1/length below the next
  // integer, far more than the rounding error). Faster than a 32-bit integer division.
  const uint32_t num = (code_ - low_ + 1) * total - 1;
  const uint32_t c = static_cast<uint32_t>(static_cast<double>(num) / static_cast<double>(length));
  if (code_ < low_ || c >= total) return -1;
  const int s = m.FindSymbol(c);
  Narrow(m, s);

  // §6.5 step 5 without its data-dependent loop. While the top bits of low and high agree
  // (high < Q2, or low >= Q2) the loop shifts them out: k = the common prefix length. After
  // that low = 0.., high = 1.., and each "low >= Q1 and high < Q3" step drops the second bit
  // while low has 1 and high has 0 there: m = the length of that run. (An E3 step keeps the
  // top bits apart, so no prefix shift can follow it.) code_ goes through the same steps.
  uint32_t low = low_, high = high_, code = code_;
  const uint32_t diff = low ^ high;
  const int k = diff == 0 ? 16 : __builtin_clz(diff) - 16;
  low = (low << k) & 0xFFFFu;
  high = ((high << k) | ((1u << k) - 1)) & 0xFFFFu;
  const uint32_t run = ((low & ~high) & 0x7FFFu) << 17;  // bit 14 at bit 31
  const int e3 = __builtin_clz(~run);
  const int shifts = k + e3;
  uint32_t bits = 0;
  for (int i = 0; i < shifts; ++i) bits = (bits << 1) | ReadDestuffedBit(in);
  code = ((code << k) & 0xFFFFu) | (bits >> e3);
  const uint32_t e3_mask = (1u << e3) - 1;
  low = (low & 0x8000u) | ((low << e3) & 0x7FFFu);
  high = (high & 0x8000u) | ((high << e3) & 0x7FFFu) | e3_mask;
  code = (code & 0x8000u) | ((code << e3) & 0x7FFFu) | (bits & e3_mask);
  low_ = low;
  high_ = high;
  code_ = code;
  m.Update(s);
  return s;
}

bool ArithCoder::FinishDecoding(BitReader& in, uint64_t* violation_bit) {
  const uint64_t own_bits = destuffed_count_ - kDecoderRewindBits;  // = shifts + 2, what E wrote
  if (rewind_ == Rewind::kReferenceD) {
    if (violation_index_ != 0) {
      if (violation_bit) *violation_bit = violation_position_;
      return false;
    }
    in.Seek(in.position() - kDecoderRewindBits);
    return true;
  }
  if (violation_index_ != 0 && violation_index_ <= own_bits) {
    if (violation_bit) *violation_bit = violation_position_;
    return false;
  }
  // Raw position after de-stuffed bit N-14: every stuffing bit before it counts. Stuffing bits
  // are at least 22 de-stuffed bits apart, so at most the last one lies in the read-ahead.
  const uint64_t stuffing = stuffing_bits_ - (last_stuffing_index_ > own_bits ? 1 : 0);
  in.Seek(segment_start_ + own_bits + stuffing);
  return true;
}

}  // namespace fba::codec
