#include "codec/coding_state.h"

namespace fba::codec {

bool CodingState::ApplyIntraHeader(const IntraFaceHeader& h) {
  const bool reloaded = ranges.BeginIntraPlane(h.fap_quant);
  ranges.ApplyMinMax(h.minmax, h.mask, h.fap_quant);
  mask = h.mask;
  fap_quant = h.fap_quant;
  active_low.clear();
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
    if (mask.test(static_cast<size_t>(fap - 1))) active_low.push_back(static_cast<uint8_t>(fap));
  models.ResetForIntraPlane(mask, ranges);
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
  for (const uint8_t fap : state.active_low) {
    const Status st = LowLevelToSymbol(fap, frame.value(fap), intra, state.ranges, state.fap_quant, state.recon,
                                       symbols.low[fap]);
    if (!st.ok()) return wrap(st);
  }
  return Status::Ok();
}

Status SymbolsToRecon(const PlaneSymbols& symbols, bool intra, CodingState& state) {
  const int bound = state.ranges.high_level_bound();
  for (int k = 0; k < kNumHighLevel; ++k) {
    if (!state.mask.test(k <= kVisemeBlend ? 0 : 1)) continue;
    FBA_RETURN_IF_ERROR(
        SymbolToHighLevel(k, symbols.high[static_cast<size_t>(k)], intra, bound, state.fap_quant, state.recon));
  }
  for (const uint8_t fap : state.active_low)
    FBA_RETURN_IF_ERROR(SymbolToLowLevel(fap, symbols.low[fap], intra, state.ranges, state.fap_quant, state.recon));
  return Status::Ok();
}

}  // namespace fba::codec
