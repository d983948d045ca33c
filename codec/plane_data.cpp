#include "codec/plane_data.h"

namespace fba::codec {
namespace {

std::string SymbolName(int what) {
  if (what < 0) return HighLevelName(-1 - what);
  return "FAP " + std::to_string(what) + " (" + std::string(Fap(what).name) + ")";
}

}  // namespace

void CodingModels::ResetForIntraPlane(const FapMask& mask, std::span<const uint8_t> active_low,
                                      const RangeState& ranges) {
  const int bound = ranges.high_level_bound();
  auto high_masked = [&](int k) { return mask.test(k <= kVisemeBlend ? 0 : 1); };
  size_t count = 0;
  for (const uint8_t fap : active_low) count += static_cast<size_t>(ranges.pred(fap).size());
  for (int k = 0; k < kNumHighLevel; ++k)
    if (high_masked(k)) count += static_cast<size_t>(HighLevelAlphabet(k, false, bound));
  counts_.resize(count);
  uint16_t* next = counts_.data();
  for (size_t i = 0; i < active_low.size(); ++i) {
    low_intra[i].Reset(ranges.intra(active_low[i]).size(), /*adaptive=*/false, nullptr);
    low_pred[i].Reset(ranges.pred(active_low[i]).size(), /*adaptive=*/true, next);
    next += low_pred[i].size();
  }
  for (int k = 0; k < kNumHighLevel; ++k) {
    if (!high_masked(k)) continue;
    high_intra[static_cast<size_t>(k)].Reset(HighLevelAlphabet(k, true, bound), false, nullptr);
    high_pred[static_cast<size_t>(k)].Reset(HighLevelAlphabet(k, false, bound), true, next);
    next += high_pred[static_cast<size_t>(k)].size();
  }
}

CodingModels& CodingModels::operator=(const CodingModels& other) {
  if (this == &other) return *this;
  low_intra = other.low_intra;
  low_pred = other.low_pred;
  high_intra = other.high_intra;
  high_pred = other.high_pred;
  counts_ = other.counts_;
  const uint16_t* const from = other.counts_.data();
  const uint16_t* const from_end = from + other.counts_.size();
  auto repoint = [&](AcModel& m) {
    if (m.counts() >= from && m.counts() < from_end) m.Repoint(counts_.data() + (m.counts() - from));
  };
  for (AcModel& m : low_pred) repoint(m);
  for (AcModel& m : high_pred) repoint(m);
  return *this;
}

Status AcWriteVisitor::Symbol(AcModel& m, int& s, int what) {
  if (s < 0 || s >= m.size())
    return OutOfRange("encoder: symbol " + std::to_string(s) + " of " + SymbolName(what) + " outside its alphabet of " +
                      std::to_string(m.size()));
  coder_.EncodeSymbol(out_, m, s);
  return Status::Ok();
}

Status AcReadVisitor::SymbolError(int what) const {
  return ErrorAt(StatusCode::kBitstreamError, ctx_, coder_.DecodePosition(),
                 "arithmetic decoder lost sync while decoding " + SymbolName(what));
}

Status AcReadVisitor::EndSegment() {
  uint64_t violation = 0;
  const bool ok = coder_.FinishDecoding(in_, &violation);
  // Any read past the end means truncation: a complete stream always has at least 33 bits
  // (stuffing and end code) after its last segment, more than the 14-bit read-ahead. (With
  // the segment's own bits missing, the decoded path itself may be wrong, so even an end that
  // seems to lie inside the data proves nothing.)
  if (in_.overrun())
    return ErrorAt(StatusCode::kTruncated, ctx_, in_.end_position(),
                   "stream ends inside the arithmetic-coded segment that starts at bit " + std::to_string(segment_start_));
  if (!ok)
    return ErrorAt(StatusCode::kBitstreamError, ctx_, violation,
                   "start-code emulation: 23 zeros in arithmetic-coded data (stuffing bit is 0, expected 1)");
  return Status::Ok();
}

uint64_t PlaneDataReadBound(const FapMask& mask, size_t active_low_faps) {
  auto segment = [](uint64_t symbols) {
    const uint64_t destuffed = kDecoderFillBits + kMaxShiftsPerSymbol * symbols;
    return destuffed + destuffed / kStuffingZeroRun + 1;
  };
  uint64_t bits = segment(active_low_faps);
  if (mask.test(0)) bits += segment(3) + 1;
  if (mask.test(1)) bits += segment(4) + 2;
  return bits;
}

}  // namespace fba::codec
