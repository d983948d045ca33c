#include "codec/plane_data.h"

namespace fba::codec {

std::string SymbolName(int what, Part part) {
  if (part == Part::kBody) return "BAP " + std::to_string(what) + " (" + std::string(Bap(what).name) + ")";
  if (what < 0) return HighLevelName(-1 - what);
  return "FAP " + std::to_string(what) + " (" + std::string(Fap(what).name) + ")";
}

void CodingModels::ResetForIntraPlane(const FapMask& mask, std::span<const uint16_t> active_low,
                                      const RangeState& ranges) {
  const int bound = ranges.high_level_bound();
  std::array<std::array<int, 2>, kNumHighLevel> high{};
  for (int k = 0; k < kNumHighLevel; ++k)
    if (mask.test(k <= kVisemeBlend ? 0 : 1))
      high[static_cast<size_t>(k)] = {HighLevelAlphabet(k, true, bound), HighLevelAlphabet(k, false, bound)};
  ChannelModels::ResetForIntraPlane(active_low, ranges, high);
}

Status AcWriteVisitor::Symbol(AcModel& m, int& s, int what, Part part) {
  if (s < 0 || s >= m.size())
    return OutOfRange("encoder: symbol " + std::to_string(s) + " of " + SymbolName(what, part) +
                      " outside its alphabet of " + std::to_string(m.size()));
  coder_.EncodeSymbol(out_, m, s);
  return Status::Ok();
}

Status AcReadVisitor::SymbolError(int what, Part part) const {
  return ErrorAt(StatusCode::kBitstreamError, ctx_, coder_.DecodePosition(),
                 "arithmetic decoder lost sync while decoding " + SymbolName(what, part));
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

namespace {

// Raw bits a segment of `symbols` symbols reads at most: the fill, 16 shifts per symbol, and a
// stuffing bit every 22 zeros.
uint64_t SegmentReadBound(uint64_t symbols) {
  const uint64_t destuffed = kDecoderFillBits + kMaxShiftsPerSymbol * symbols;
  return destuffed + destuffed / kStuffingZeroRun + 1;
}

}  // namespace

uint64_t BodyDataReadBound(size_t active_baps) { return SegmentReadBound(active_baps); }

uint64_t PlaneDataReadBound(const FapMask& mask, size_t active_low_faps) {
  const auto segment = SegmentReadBound;
  uint64_t bits = segment(active_low_faps);
  if (mask.test(0)) bits += segment(3) + 1;
  if (mask.test(1)) bits += segment(4) + 2;
  return bits;
}

}  // namespace fba::codec
