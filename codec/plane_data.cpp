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
  for (size_t i = 0; i < active_low.size(); ++i) {
    low_intra[i].Reset(ranges.intra(active_low[i]).size(), /*adaptive=*/false);
    low_pred[i].Reset(ranges.pred(active_low[i]).size(), /*adaptive=*/true);
  }
  const int bound = ranges.high_level_bound();
  for (int k = 0; k < kNumHighLevel; ++k) {
    const bool masked = mask.test(k <= kVisemeBlend ? 0 : 1);
    if (!masked) continue;
    high_intra[static_cast<size_t>(k)].Reset(HighLevelAlphabet(k, true, bound), false);
    high_pred[static_cast<size_t>(k)].Reset(HighLevelAlphabet(k, false, bound), true);
  }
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
