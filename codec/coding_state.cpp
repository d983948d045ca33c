#include "codec/coding_state.h"

#include <cstdint>

namespace fba::codec {

bool CodingState::ApplyIntraHeader(const IntraFaceHeader& h) {
  const bool reloaded = ranges.BeginIntraPlane(h.fap_quant);
  ranges.ApplyMinMax(h.minmax, h.mask, h.fap_quant);
  mask = h.mask;
  fap_quant = h.fap_quant;
  active_low.clear();
  low_recon.clear();
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    const int64_t fap_step = FapStep(fap, fap_quant);
    step[static_cast<size_t>(fap)] = fap_step;
    if (!mask.test(static_cast<size_t>(fap - 1))) continue;
    active_low.push_back(static_cast<uint8_t>(fap));
    low_recon.push_back({ranges.intra(fap).min, ranges.pred(fap).min, Dequantise(1, fap_step)});
  }
  mirror_copies.clear();
  for (const auto& pair : LeftRightFapPairs()) {
    const bool left = mask.test(static_cast<size_t>(pair[0] - 1));
    const bool right = mask.test(static_cast<size_t>(pair[1] - 1));
    if (left != right)
      mirror_copies.emplace_back(static_cast<uint8_t>(left ? pair[0] : pair[1]), static_cast<uint8_t>(left ? pair[1] : pair[0]));
  }
  models.ResetForIntraPlane(mask, active_low, ranges);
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
  for (size_t i = 0; i < state.active_low.size(); ++i) {
    const uint8_t fap = state.active_low[i];
    // LowLevelToSymbol with the step precomputed; the slow call only to word an error.
    const LevelRange& range = intra ? state.ranges.intra(fap) : state.ranges.pred(fap);
    int32_t& r = state.recon.low[fap];
    const int64_t level = LevelForStep(frame.value(fap), intra, state.step[fap], r);
    const int64_t next = ReconForStep(level, intra, state.step[fap], r);
    if (!range.contains(level) || !FitsInt32(next)) [[unlikely]] {
      const Status st = LowLevelToSymbol(fap, frame.value(fap), intra, state.ranges, state.fap_quant, state.recon,
                                         symbols.low[i]);
      return wrap(st.ok() ? OutOfRange("internal: fast and slow paths disagree") : st);
    }
    symbols.low[i] = static_cast<int>(level - range.min);
    r = static_cast<int32_t>(next);
  }
  return Status::Ok();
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
  // SymbolToLowLevel over the plane, from the per-plane table (the decoder's hot loop).
  const size_t count = state.active_low.size();
  const CodingState::LowLevelRecon* slot = state.low_recon.data();
  const uint8_t* faps = state.active_low.data();
  int32_t* recon = state.recon.low.data();
  auto level_of = [&](size_t i) { return int64_t{symbols.low[i]} + (intra ? slot[i].intra_min : slot[i].pred_min); };
  for (size_t i = 0; i < count; ++i) {
    const int64_t level = level_of(i);
    const int64_t next = (intra ? 0 : int64_t{recon[faps[i]]}) + level * slot[i].scale;
    if (!FitsInt32(next)) [[unlikely]] {
      const Status error = ApplyLowLevelLevel(faps[i], level, intra, state.fap_quant, state.recon);  // words it
      // Take the plane's values so far back out. (Only P values can get here: an intra level
      // times its step stays within 1860 * 512.)
      if (!intra)
        for (size_t j = 0; j < i; ++j)
          recon[faps[j]] = static_cast<int32_t>(recon[faps[j]] - level_of(j) * slot[j].scale);
      return error;
    }
    recon[faps[i]] = static_cast<int32_t>(next);
  }
  return Status::Ok();
}

}  // namespace fba::codec
