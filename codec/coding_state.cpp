#include "codec/coding_state.h"

#include <cstdint>

namespace fba::codec {
namespace {

struct LowLevelFaps {
  std::array<uint16_t, kNumFaps - kFirstLowLevelFap + 1> faps{};
  LowLevelFaps() {
    for (size_t i = 0; i < faps.size(); ++i) faps[i] = static_cast<uint16_t>(kFirstLowLevelFap + static_cast<int>(i));
  }
};

std::string BapWhat(int bap) { return "BAP " + std::to_string(bap) + " (" + std::string(Bap(bap).name) + ")"; }

}  // namespace

std::span<const uint16_t> LowLevelFapOrder() {
  static const LowLevelFaps order;
  return order.faps;
}

bool CodingState::ApplyIntraHeader(const IntraFaceHeader& h) {
  const bool reloaded = ranges.BeginIntraPlane(h.fap_quant);
  ranges.ApplyMinMax(h.minmax, h.mask, h.fap_quant);
  mask = h.mask;
  fap_quant = h.fap_quant;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) step[static_cast<size_t>(fap)] = FapStep(fap, fap_quant);
  low.Build(mask, LowLevelFapOrder(), ranges, step);
  mirror_copies.clear();
  mirror_copies.reserve(LeftRightFapPairs().size());
  for (const auto& pair : LeftRightFapPairs()) {
    const bool left = mask.test(static_cast<size_t>(pair[0] - 1));
    const bool right = mask.test(static_cast<size_t>(pair[1] - 1));
    if (left != right)
      mirror_copies.emplace_back(static_cast<uint8_t>(left ? pair[0] : pair[1]), static_cast<uint8_t>(left ? pair[1] : pair[0]));
  }
  models.ResetForIntraPlane(mask, low.active, ranges);
  have_intra = true;
  return reloaded;
}

Status FrameToSymbols(const FapFrame& frame, bool intra, CodingState& state, PlaneSymbols& symbols,
                      const std::string& frame_label) {
  auto wrap = [&](const Status& st) { return Status(st.code(), frame_label + ": " + st.message()); };
  const std::array<int, kNumHighLevel> high = HighLevelValues(frame);
  const int bound = state.ranges.high_level_bound();
  for (int k = 0; k < kNumHighLevel; ++k) {
    if (!state.mask.test(k <= kVisemeBlend ? 0 : 1)) continue;
    const Status st = HighLevelToSymbol(k, high[static_cast<size_t>(k)], intra, bound, state.fap_quant, state.recon,
                                        symbols.high[static_cast<size_t>(k)]);
    if (!st.ok()) return wrap(st);
  }
  symbols.flags.viseme_def = frame.viseme.def ? 1 : 0;
  symbols.flags.init_face = frame.expression.init_face ? 1 : 0;
  symbols.flags.expression_def = frame.expression.def ? 1 : 0;
  // The slow one-FAP call only to word an error.
  auto describe = [&](uint16_t fap, int64_t value, bool in_intra, int64_t, const LevelRange&) {
    int unused = 0;
    const Status st = LowLevelToSymbol(fap, value, in_intra, state.ranges, state.fap_quant, state.recon, unused);
    return wrap(st.ok() ? OutOfRange("internal: fast and slow paths disagree") : st);
  };
  return ChannelValuesToSymbols(
      [&](uint16_t fap) { return int64_t{frame.value(fap)}; }, intra, state.ranges, state.step, state.low,
      state.recon.low, symbols.low.data(), describe);
}

bool PredictedFrameIsStatic(const FapFrame& frame, const CodingState& state) {
  if (state.mask.test(0) && frame.viseme.def) return false;
  if (state.mask.test(1) && (frame.expression.init_face || frame.expression.def)) return false;
  for (const uint16_t fap : state.low.active)
    if (LevelForStep(frame.value(fap), false, state.step[fap], state.recon.low[fap]) != 0) return false;
  const std::array<int, kNumHighLevel> high = HighLevelValues(frame);
  Reconstruction trial = state.recon;
  for (int k = 0; k < kNumHighLevel; ++k) {
    if (!state.mask.test(k <= kVisemeBlend ? 0 : 1)) continue;
    int symbol = 0;
    const Status st = HighLevelToSymbol(k, high[static_cast<size_t>(k)], false, state.ranges.high_level_bound(),
                                        state.fap_quant, trial, symbol);
    if (!st.ok() || trial.high[static_cast<size_t>(k)] != state.recon.high[static_cast<size_t>(k)]) return false;
  }
  return true;
}

Status HighLevelSymbolsToRecon(const PlaneSymbols& symbols, bool intra, CodingState& state) {
  const int bound = state.ranges.high_level_bound();
  for (int k = 0; k < kNumHighLevel; ++k) {
    if (!state.mask.test(k <= kVisemeBlend ? 0 : 1)) continue;
    FBA_RETURN_IF_ERROR(
        SymbolToHighLevel(k, symbols.high[static_cast<size_t>(k)], intra, bound, state.fap_quant, state.recon));
  }
  return Status::Ok();
}

Status LowLevelSymbolsToRecon(const PlaneSymbols& symbols, bool intra, CodingState& state) {
  return ChannelSymbolsToRecon(symbols.low.data(), intra, state.low, state.recon.low,
                               [](uint16_t fap) { return LeavesInt32("FAP " + std::to_string(fap) + " (" +
                                                                     std::string(Fap(fap).name) + ")"); });
}

int BodyCodingState::FirstBapWithoutRanges(const IntraBodyHeader& h) const {
  BapMask missing;
  for (int k = 0; k < kNumMinMaxSets; ++k)
    if (!h.minmax.present[static_cast<size_t>(k)]) missing |= h.mask & ~ranges_sent[static_cast<size_t>(k)];
  if (missing.none()) return 0;
  for (const uint16_t bap : BapCodingOrder())
    if (missing.test(bap - 1u)) return bap;
  return 0;
}

void BodyCodingState::ApplyIntraHeader(const IntraBodyHeader& h) {
  ranges.ApplyCodes(h.minmax, h.mask, BapRangeScaler(h.bap_quant));
  for (int k = 0; k < kNumMinMaxSets; ++k)
    if (h.minmax.present[static_cast<size_t>(k)]) ranges_sent[static_cast<size_t>(k)] |= h.mask;
  mask = h.mask;
  bap_quant = h.bap_quant;
  for (int bap = 1; bap <= kNumBaps; ++bap) step[static_cast<size_t>(bap)] = BapStep(bap, bap_quant, table);
  tables.Build(mask, BapCodingOrder(), ranges, step);
  models.ResetForIntraPlane(tables.active, ranges);
  have_intra = true;
}

Status BodyFrameToSymbols(const BapFrame& frame, bool intra, BodyCodingState& state, BodySymbols& symbols,
                          const std::string& frame_label) {
  auto describe = [&](uint16_t bap, int64_t value, bool in_intra, int64_t level, const LevelRange& range) {
    const Status st = range.contains(level) ? LeavesInt32(BapWhat(bap)) : LevelOutOfRange(BapWhat(bap), value, in_intra, level, range);
    return Status(st.code(), frame_label + ": " + st.message());
  };
  return ChannelValuesToSymbols(
      [&](uint16_t bap) { return int64_t{frame.value(bap)}; }, intra, state.ranges, state.step, state.tables,
      state.recon, symbols.data(), describe);
}

bool PredictedBodyFrameIsStatic(const BapFrame& frame, const BodyCodingState& state) {
  for (const uint16_t bap : state.active())
    if (LevelForStep(frame.value(bap), false, state.step[bap], state.recon[bap]) != 0) return false;
  return true;
}

Status BodySymbolsToRecon(const BodySymbols& symbols, bool intra, BodyCodingState& state) {
  return ChannelSymbolsToRecon(symbols.data(), intra, state.tables, state.recon,
                               [](uint16_t bap) { return LeavesInt32(BapWhat(bap)); });
}

}  // namespace fba::codec
