#include "codec/arith.h"

#include <algorithm>

namespace fba::codec {

// ---------------------------------------------------------------------------------------
// Model

void AcModel::Reset(int symbols, bool adaptive) {
  if (adaptive) owned_.resize(static_cast<size_t>(symbols));
  Reset(symbols, adaptive, owned_.data());
}

void AcModel::Reset(int symbols, bool adaptive, uint16_t* storage) {
  n_ = symbols;
  adaptive_ = adaptive;
  last_ = symbols / 2;  // a search hint only: the middle is the zero residual of symmetric ranges
  const bool tabled = symbols >= 1 && symbols <= static_cast<int>(kAcMaxFrequency);
  inverse_ = tabled ? TotalInverse(static_cast<uint32_t>(symbols)) : 0;
  freq_ = adaptive ? storage : nullptr;
  if (!adaptive) return;
  std::fill_n(freq_, symbols, uint16_t{1});
  total_ = static_cast<uint32_t>(symbols);
  cum_last_ = static_cast<uint32_t>(symbols - last_);
}

AcModel& AcModel::operator=(const AcModel& other) {
  if (this == &other) return *this;
  const bool owns = other.freq_ != nullptr && other.freq_ == other.owned_.data();
  owned_ = owns ? other.owned_ : std::vector<uint16_t>{};
  freq_ = owns ? owned_.data() : other.freq_;
  total_ = other.total_;
  cum_last_ = other.cum_last_;
  n_ = other.n_;
  last_ = other.last_;
  inverse_ = other.inverse_;
  adaptive_ = other.adaptive_;
  return *this;
}

void AcModel::Halve() {
  // freq[j] becomes (freq[j] + 1) / 2; the total and cum[last] follow.
  total_ = 0;
  cum_last_ = 0;
  for (int j = n_ - 1; j >= 0; --j) {
    uint16_t& f = freq_[j];
    f = static_cast<uint16_t>((f + 1) / 2);
    total_ += f;
    if (j == last_) cum_last_ = total_;
  }
}

// ---------------------------------------------------------------------------------------
// Encoder side

void ArithCoder::StartEncoding() {
  low_ = 0;
  high_ = kAcTop;
  pending_ = 0;
  zero_run_ = 0;
}

void ArithCoder::EmitBit(BitWriter& out, uint32_t bit) {
  if (zero_run_ == kStuffingZeroRun) {
    out.PutBit(1);
    zero_run_ = 0;
  }
  out.PutBit(bit);
  zero_run_ = bit ? 0 : zero_run_ + 1;
}

void ArithCoder::EmitRun(BitWriter& out, uint32_t bit, uint32_t count) {
  if (count == 0) return;
  if (bit == 0) {
    for (; count > 0; --count) EmitBit(out, 0);
    return;
  }
  EmitBit(out, 1);  // may be preceded by stuffing; after it the run of ones needs none
  for (--count; count >= 16; count -= 16) out.PutBits(0xFFFF, 16);
  out.PutBits((1u << count) - 1, static_cast<int>(count));
}

void ArithCoder::EmitBitPlusPending(BitWriter& out, uint32_t bit) {
  EmitBit(out, bit);
  for (; pending_ > 0; --pending_) EmitBit(out, bit ^ 1u);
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

uint32_t ArithCoder::AfterLongZeroRun(BitReader& in, uint32_t bit) {
  if (bit == 1 && zero_run_ == kStuffingZeroRun) {  // the stuffed '1': the next bit is data
    zero_run_ = 0;
    recent_stuffing_[stuffing_bits_ % recent_stuffing_.size()] = destuffed_count_ + 1;  // it precedes bit count + 1
    ++stuffing_bits_;
    if (in.remaining() == 0) {  // the data ends with the stuffing bit: as RefillBitByBit does
      NoteDataEnd();
      return 0;
    }
    return in.ReadBit();
  }
  if (violation_index_ == 0) {
    // A '0' where stuffing is due. Inside the segment's own bits this is corruption; in the
    // read-ahead it is a fixed-length field that followed a long zero run (§6.5).
    violation_index_ = destuffed_count_ + 1;
    violation_position_ = in.position() - 1;
  }
  return bit;
}

uint64_t ArithCoder::RefillBitByBit(uint64_t window, BitReader& in) {
  for (int marker = std::countr_zero(window); kWindowEnd - marker < kMaxShiftsPerSymbol; --marker) {
    uint32_t bit = 0;
    if (in.remaining() > 0) {
      bit = ReadDestuffedBit(in);
    } else {
      // Past the end the decoder reads zeros, as D does; only decoding them is a truncation
      // (FinishDecoding tells), buffering them ahead is not.
      NoteDataEnd();
      ++destuffed_count_;
    }
    window = (window - (uint64_t{1} << marker)) | (uint64_t{bit << 1 | 1u} << (marker - 1));
  }
  return window;
}

uint64_t ArithCoder::RawPositionAfter(uint64_t destuffed_index) const {
  const uint64_t kept = std::min<uint64_t>(stuffing_bits_, recent_stuffing_.size());
  uint64_t later = 0;  // stuffing bits that precede a later de-stuffed bit
  for (uint64_t i = 0; i < kept; ++i) later += recent_stuffing_[i] > destuffed_index ? 1 : 0;
  return segment_start_ + destuffed_index + (stuffing_bits_ - later);
}

void ArithCoder::StartDecoding(BitReader& in, Rewind rewind) {
  rewind_ = rewind;
  zero_run_ = 0;
  destuffed_count_ = 0;
  data_end_index_ = UINT64_MAX;
  stuffing_bits_ = 0;
  violation_index_ = 0;
  segment_start_ = in.position();
  // The 16 fill bits become the code value (low = 0): the marker starts above bit 47.
  StoreRegisters({0, kAcTop + 1, Refill(uint64_t{1} << (kWindowEnd + kDecoderFillBits), in)});
}

uint64_t ArithCoder::DecodePosition() const { return RawPositionAfter(decoded_bits()); }

bool ArithCoder::FinishDecoding(BitReader& in, uint64_t* violation_bit) {
  const uint64_t decoded = decoded_bits();  // D's reads: the 16 fill bits and one per shift
  if (decoded > data_end_index_) in.MarkOverrun();
  const uint64_t own_bits = decoded - kDecoderRewindBits;  // = shifts + 2, what E wrote
  // D stops at a 0 where stuffing is due among the bits it read; the recommended rule only
  // among the segment's own bits (past them it is a field that followed a long zero run).
  const uint64_t checked = rewind_ == Rewind::kReferenceD ? decoded : own_bits;
  if (violation_index_ != 0 && violation_index_ <= checked) {
    if (violation_bit) *violation_bit = violation_position_;
    return false;
  }
  // kReferenceD: move back exactly 14 raw bits from where D's reads ended. Recommended: the raw
  // position after de-stuffed bit N-14, every stuffing bit before it counted.
  in.Seek(rewind_ == Rewind::kReferenceD ? RawPositionAfter(decoded) - kDecoderRewindBits
                                         : RawPositionAfter(own_bits));
  return true;
}

}  // namespace fba::codec
