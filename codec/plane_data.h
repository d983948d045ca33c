// The coded part of a plane (fba-bitstream.md §1.6): the viseme and expression segments with
// their fixed-length flags, then the low-level segment. Described once by VisitPlaneData and
// driven by an arithmetic-coding writer or reader visitor.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "codec/arith.h"
#include "codec/prediction.h"
#include "codec/syntax.h"

namespace fba::codec {

// One intra (uniform, fixed) and one P (adaptive) model per masked FAP and per high-level value.
// The low-level models are in coding order, [i] for the i-th masked FAP, so the decoder's
// symbol loop walks them in memory order instead of looking each one up.
struct CodingModels {
  std::array<AcModel, kNumFaps + 1> low_intra;  // [i]: the i-th masked FAP 3..68
  std::array<AcModel, kNumFaps + 1> low_pred;
  std::array<AcModel, kNumHighLevel> high_intra;
  std::array<AcModel, kNumHighLevel> high_pred;

  // §6.4: at every intra plane both sets are rebuilt uniform, only for masked FAPs: the
  // low-level ones for `active_low` (the masked FAPs 3..68 in coding order), in its order.
  void ResetForIntraPlane(const FapMask& mask, std::span<const uint8_t> active_low, const RangeState& ranges);

  CodingModels() = default;
  CodingModels(const CodingModels& other) { *this = other; }
  CodingModels& operator=(const CodingModels& other);  // the copy's models count in its own storage
  CodingModels(CodingModels&&) = default;
  CodingModels& operator=(CodingModels&&) = default;

 private:
  // The counts of every adaptive model, one allocation for the plane (a fresh decoder would
  // otherwise make one per masked FAP).
  std::vector<uint16_t> counts_;
};

// Where an encoded segment ended, for the encoder's read-ahead check (§6.5).
struct SegmentEnd {
  uint64_t bit = 0;        // position right after the segment's last bit, in the writer
  int trailing_zeros = 0;  // zeros after its last 1
};

class AcWriteVisitor {
 public:
  static constexpr bool kReading = false;
  AcWriteVisitor(BitWriter& out, std::vector<SegmentEnd>* ends) : out_(out), fixed_(out), ends_(ends) {}
  void BeginSegment() { coder_.StartEncoding(); }
  // `what`: FAP number (3..68) or -1 - k for high-level value k.
  Status Symbol(AcModel& m, int& s, int what);
  // Twin of AcReadVisitor::Symbols: symbols[i] with models[i] for the FAPs `which`, in order.
  template <class Out>
  Status Symbols(std::span<AcModel> models, std::span<const uint8_t> which, Out& symbols) {
    for (size_t i = 0; i < which.size(); ++i) FBA_RETURN_IF_ERROR(Symbol(models[i], symbols[i], which[i]));
    return Status::Ok();
  }
  Status EndSegment() {
    const int zeros = coder_.FinishEncoding(out_);
    if (ends_) ends_->push_back({out_.position(), zeros});
    return Status::Ok();
  }
  Status Bits(int count, int& field, const char* name) { return fixed_.Bits(count, field, name); }

 private:
  BitWriter& out_;
  WriteVisitor fixed_;
  ArithCoder coder_;
  std::vector<SegmentEnd>* ends_;
};

class AcReadVisitor {
 public:
  static constexpr bool kReading = true;
  AcReadVisitor(BitReader& in, const ErrorContext& ctx, ArithCoder::Rewind rewind)
      : in_(in), ctx_(ctx), fixed_(in, ctx), rewind_(rewind) {}
  void BeginSegment() {
    segment_start_ = in_.position();
    coder_.StartDecoding(in_, rewind_);
  }
  Status Symbol(AcModel& m, int& s, int what) {
    s = coder_.DecodeSymbol(in_, m);
    if (s < 0) return SymbolError(what);
    return Status::Ok();
  }
  template <class Out>
  Status Symbols(std::span<AcModel> models, std::span<const uint8_t> which, Out& symbols) {
    const int failed = DecodeSymbolsTo(coder_, in_, models.first(which.size()), symbols.data());
    if (failed >= 0) return SymbolError(which[static_cast<size_t>(failed)]);
    return Status::Ok();
  }
  Status EndSegment();
  Status Bits(int count, int& field, const char* name) { return fixed_.Bits(count, field, name); }

 private:
  Status SymbolError(int what) const;
  BitReader& in_;
  const ErrorContext& ctx_;
  ReadVisitor fixed_;
  ArithCoder coder_;
  ArithCoder::Rewind rewind_;
  uint64_t segment_start_ = 0;
};

template <class V>
Status VisitPlaneData(V& v, const FapMask& mask, std::span<const uint8_t> active_low_faps, bool intra,
                      CodingModels& models, PlaneSymbols& s) {
  auto& high = intra ? models.high_intra : models.high_pred;
  if (mask.test(0)) {  // FAP 1, viseme
    v.BeginSegment();
    for (int k = kVisemeSelect1; k <= kVisemeBlend; ++k)
      FBA_RETURN_IF_ERROR(v.Symbol(high[static_cast<size_t>(k)], s.high[static_cast<size_t>(k)], -1 - k));
    FBA_RETURN_IF_ERROR(v.EndSegment());
    FBA_RETURN_IF_ERROR(v.Bits(1, s.flags.viseme_def, "viseme_def"));
  }
  if (mask.test(1)) {  // FAP 2, expression
    v.BeginSegment();
    for (int k = kExpressionSelect1; k <= kExpressionIntensity2; ++k)
      FBA_RETURN_IF_ERROR(v.Symbol(high[static_cast<size_t>(k)], s.high[static_cast<size_t>(k)], -1 - k));
    FBA_RETURN_IF_ERROR(v.EndSegment());
    FBA_RETURN_IF_ERROR(v.Bits(1, s.flags.init_face, "init_face"));
    FBA_RETURN_IF_ERROR(v.Bits(1, s.flags.expression_def, "expression_def"));
  }
  // The low-level segment is always present, even when empty (then it is just "01").
  auto& low = intra ? models.low_intra : models.low_pred;
  v.BeginSegment();
  FBA_RETURN_IF_ERROR(v.Symbols(low, active_low_faps, s.low));
  return v.EndSegment();
}

// Upper bound on the raw bits VisitPlaneData reads (read-ahead included), so the streaming
// decoder knows when enough input is buffered to decode a plane without running dry.
uint64_t PlaneDataReadBound(const FapMask& mask, size_t active_low_faps);

}  // namespace fba::codec
