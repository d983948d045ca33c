#include "codec/arith.h"

namespace fba::codec {

// ---------------------------------------------------------------------------------------
// Model

void AcModel::Reset(int symbols, bool adaptive) {
  n_ = symbols;
  adaptive_ = adaptive;
  if (!adaptive) return;
  cum_.resize(static_cast<size_t>(symbols) + 1);
  for (int j = 0; j <= symbols; ++j) cum_[static_cast<size_t>(j)] = static_cast<uint16_t>(symbols - j);
}

int AcModel::FindSymbol(uint32_t c) const {
  if (!adaptive_) return n_ - 1 - static_cast<int>(c);  // cum[k] = n - k <= c  <=>  k >= n - c
  // cum is strictly decreasing, so s = #{ j in 1..n : cum[j] > c }.
  const uint16_t* cum = cum_.data();
  if (n_ <= 64) {
    int count = 0;
    for (int j = 1; j <= n_; ++j) count += cum[j] > c;
    return count;
  }
  int lo = 1, hi = n_;  // the answer k lies in [lo, hi]; cum[n] = 0 <= c always
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (cum[mid] <= c) hi = mid;
    else lo = mid + 1;
  }
  return lo - 1;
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
  if (m.size() > 1) {  // a one-symbol model owns the whole interval: nothing changes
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
  if (zero_run_ >= kStuffingZeroRun) {
    if (bit == 1 && zero_run_ == kStuffingZeroRun) {  // the stuffed '1': the next bit is data
      bit = in.ReadBit();
      zero_run_ = bit ? 0 : 1;
    } else {
      // A '0' where stuffing is due. Inside the segment's own bits this is corruption; in the
      // read-ahead it is a fixed-length field that followed a long zero run (§6.5).
      if (violation_index_ == 0) {
        violation_index_ = destuffed_count_ + 1;
        violation_position_ = in.position() - 1;
      }
      zero_run_ = bit ? 0 : zero_run_ + 1;
    }
  } else {
    zero_run_ = bit ? 0 : zero_run_ + 1;
  }
  ++destuffed_count_;
  position_after_[destuffed_count_ & 15] = in.position();
  return bit;
}

void ArithCoder::StartDecoding(BitReader& in, Rewind rewind) {
  rewind_ = rewind;
  zero_run_ = 0;
  low_ = 0;
  high_ = kAcTop;
  code_ = 0;
  destuffed_count_ = 0;
  violation_index_ = 0;
  for (int i = 0; i < kDecoderFillBits; ++i) code_ = (code_ << 1) | ReadDestuffedBit(in);
}

int ArithCoder::DecodeSymbol(BitReader& in, AcModel& m) {
  if (m.size() <= 1) {
    m.Update(0);
    return 0;
  }
  const uint32_t length = high_ - low_ + 1;
  const uint32_t total = m.total();
  const uint32_t c = ((code_ - low_ + 1) * total - 1) / length;
  if (code_ < low_ || c >= total) return -1;
  const int s = m.FindSymbol(c);
  Narrow(m, s);
  for (;;) {
    if (high_ < kAcQ2) {
      // nothing to subtract
    } else if (low_ >= kAcQ2) {
      code_ -= kAcQ2;
      low_ -= kAcQ2;
      high_ -= kAcQ2;
    } else if (low_ >= kAcQ1 && high_ < kAcQ3) {
      code_ -= kAcQ1;
      low_ -= kAcQ1;
      high_ -= kAcQ1;
    } else {
      break;
    }
    low_ = 2 * low_;
    high_ = 2 * high_ + 1;
    code_ = 2 * code_ + ReadDestuffedBit(in);
  }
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
  in.Seek(position_after_[own_bits & 15]);
  return true;
}

}  // namespace fba::codec
