// The coded part of a plane: the face's viseme and expression segments with their fixed-length
// flags, then its low-level segment (fba-bitstream.md §1.6); the body's one segment (fba-bap.md
// §2.5). Described once by VisitPlaneData and VisitBodyData, which share the segment's
// description (VisitChannelSegment), and driven by an arithmetic-coding writer or reader visitor.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "codec/arith.h"
#include "codec/prediction.h"
#include "codec/syntax.h"

namespace fba::codec {

// One intra (uniform, fixed) and one P (adaptive) model per masked parameter of a channel
// (channel.h) and per high-level value. The low-level models are in coding order, [i] for the
// i-th masked slot, so the decoder's symbol loop walks them in memory order instead of looking
// each one up. The face has kHigh = 7 high-level values, the body none.
template <size_t kLow, size_t kHigh>
class ChannelModels {
 public:
  std::array<AcModel, kLow> low_intra;  // [i]
  std::array<AcModel, kLow> low_pred;
  std::array<AcModel, kHigh> high_intra;  // [k]
  std::array<AcModel, kHigh> high_pred;

  // §6.4 (fba-bap.md §3.2): at every intra plane both sets are rebuilt uniform, only for what
  // is masked: the low-level models of `active` (coding order) sized by `ranges`, and each
  // high-level value k with high_sizes[k] = {intra, P} symbols ({0, 0}: not masked).
  template <class Ranges>
  void ResetForIntraPlane(std::span<const uint16_t> active, const Ranges& ranges,
                          std::span<const std::array<int, 2>> high_sizes = {}) {
    size_t count = 0;
    for (const uint16_t slot : active) count += static_cast<size_t>(ranges.pred(slot).size());
    for (const auto& sizes : high_sizes) count += static_cast<size_t>(sizes[1]);
    counts_.resize(count);
    uint16_t* next = counts_.data();
    for (size_t i = 0; i < active.size(); ++i) {
      low_intra[i].Reset(ranges.intra(active[i]).size(), /*adaptive=*/false, nullptr);
      low_pred[i].Reset(ranges.pred(active[i]).size(), /*adaptive=*/true, next);
      next += low_pred[i].size();
    }
    for (size_t k = 0; k < high_sizes.size(); ++k) {
      if (high_sizes[k][0] == 0) continue;
      high_intra[k].Reset(high_sizes[k][0], false, nullptr);
      high_pred[k].Reset(high_sizes[k][1], true, next);
      next += high_pred[k].size();
    }
  }

  ChannelModels() = default;
  ChannelModels(const ChannelModels& other) { *this = other; }
  ChannelModels& operator=(const ChannelModels& other) {  // the copy's models count in its own storage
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
  ChannelModels(ChannelModels&&) = default;
  ChannelModels& operator=(ChannelModels&&) = default;

 private:
  // The counts of every adaptive model, one allocation for the plane (a fresh decoder would
  // otherwise make one per masked parameter).
  std::vector<uint16_t> counts_;
};

// The face's: FAPs 3..68 and the seven high-level values.
struct CodingModels : ChannelModels<kNumFaps + 1, kNumHighLevel> {
  void ResetForIntraPlane(const FapMask& mask, std::span<const uint16_t> active_low, const RangeState& ranges);
};
// The body's: BAPs 1..296.
using BodyModels = ChannelModels<kNumBaps + 1, 0>;

// Which part a coded symbol belongs to (for messages).
enum class Part : uint8_t { kFace, kBody };
// "FAP 3 (open_jaw)", "viseme_blend" (what = -1 - k), "BAP 184 (HumanoidRoot_rt_body_turn)".
std::string SymbolName(int what, Part part);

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
  // `what`: FAP number (3..68) or -1 - k for high-level value k; BAP number when `part` is
  // kBody.
  Status Symbol(AcModel& m, int& s, int what, Part part = Part::kFace);
  // Twin of AcReadVisitor::Symbols: symbols[i] with models[i] for the slots `which`, in order.
  Status Symbols(std::span<AcModel> models, std::span<const uint16_t> which, int* symbols, Part part) {
    for (size_t i = 0; i < which.size(); ++i) FBA_RETURN_IF_ERROR(Symbol(models[i], symbols[i], which[i], part));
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
  Status Symbol(AcModel& m, int& s, int what, Part part = Part::kFace) {
    s = coder_.DecodeSymbol(in_, m);
    if (s < 0) return SymbolError(what, part);
    return Status::Ok();
  }
  Status Symbols(std::span<AcModel> models, std::span<const uint16_t> which, int* symbols, Part part) {
    const int failed = DecodeSymbolsTo(coder_, in_, models.first(which.size()), symbols);
    if (failed >= 0) return SymbolError(which[static_cast<size_t>(failed)], part);
    return Status::Ok();
  }
  Status EndSegment();
  Status Bits(int count, int& field, const char* name) { return fixed_.Bits(count, field, name); }

 private:
  Status SymbolError(int what, Part part) const;
  BitReader& in_;
  const ErrorContext& ctx_;
  ReadVisitor fixed_;
  ArithCoder coder_;
  ArithCoder::Rewind rewind_;
  uint64_t segment_start_ = 0;
};

// One channel's segment (§1.6's low-level segment, fba-bap.md §2.5's body segment): always
// present, even when nothing is masked (then it is just the flush bits "01"), one symbol per
// slot of `which` with models[i].
template <class V>
Status VisitChannelSegment(V& v, std::span<AcModel> models, std::span<const uint16_t> which, int* symbols, Part part) {
  v.BeginSegment();
  FBA_RETURN_IF_ERROR(v.Symbols(models, which, symbols, part));
  return v.EndSegment();
}

template <class V>
Status VisitPlaneData(V& v, const FapMask& mask, std::span<const uint16_t> active_low_faps, bool intra,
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
  auto& low = intra ? models.low_intra : models.low_pred;
  return VisitChannelSegment(v, low, active_low_faps, s.low.data(), Part::kFace);
}

// The body data after its intra header (fba-bap.md §2.5, §2.6): the one body segment.
template <class V>
Status VisitBodyData(V& v, std::span<const uint16_t> active_baps, bool intra, BodyModels& models,
                     BodySymbols& s) {
  return VisitChannelSegment(v, intra ? models.low_intra : models.low_pred, active_baps, s.data(), Part::kBody);
}

// Upper bound on the raw bits VisitPlaneData reads (read-ahead included), so the streaming
// decoder knows when enough input is buffered to decode a plane without running dry.
uint64_t PlaneDataReadBound(const FapMask& mask, size_t active_low_faps);
// The same for VisitBodyData.
uint64_t BodyDataReadBound(size_t active_baps);

}  // namespace fba::codec
