#include "codec/coding_state.h"

#include <cstdint>

namespace fba::codec {

bool CodingState::ApplyIntraHeader(const IntraFaceHeader& h) {
  const bool reloaded = ranges.BeginIntraPlane(h.fap_quant);
  ranges.ApplyMinMax(h.minmax, h.mask, h.fap_quant);
  mask = h.mask;
  fap_quant = h.fap_quant;
  active_low.clear();
  mask_runs.clear();
  active_low.reserve(kNumFaps);  // once for the largest mask, not one growth step at a time
  mask_runs.reserve(kNumFaps / 2);
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    const int64_t fap_step = FapStep(fap, fap_quant);
    step[static_cast<size_t>(fap)] = fap_step;
    if (!mask.test(static_cast<size_t>(fap - 1))) continue;
    const size_t i = active_low.size();
    low_intra_min[i] = ranges.intra(fap).min;
    low_pred_min[i] = ranges.pred(fap).min;
    low_scale[i] = static_cast<int32_t>(Dequantise(1, fap_step));  // QP_i * 31 at most
    if (!mask_runs.empty() && mask_runs.back().first_fap + mask_runs.back().length == fap)
      ++mask_runs.back().length;
    else
      mask_runs.push_back({static_cast<uint8_t>(fap), static_cast<uint8_t>(i), 1});
    active_low.push_back(static_cast<uint8_t>(fap));
  }
  mirror_copies.clear();
  mirror_copies.reserve(LeftRightFapPairs().size());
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

bool PredictedFrameIsStatic(const FapFrame& frame, const CodingState& state) {
  if (state.mask.test(0) && frame.viseme.def) return false;
  if (state.mask.test(1) && (frame.expression.init_face || frame.expression.def)) return false;
  for (const uint8_t fap : state.active_low)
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
  // SymbolToLowLevel over the plane, from the per-plane tables (the decoder's hot loop).
  const int32_t* const min = intra ? state.low_intra_min.data() : state.low_pred_min.data();
  const int32_t* const scale = state.low_scale.data();
  const int* const sym = symbols.low.data();
  int32_t* const recon = state.recon.low.data();
  auto delta_of = [&](size_t i) {  // level * scale, within int32 (see CodingState::low_scale)
    return static_cast<uint32_t>(sym[i] + min[i]) * static_cast<uint32_t>(scale[i]);
  };
  if (intra) {  // an intra value is its level times the step: it cannot leave int32
    for (const CodingState::MaskRun& run : state.mask_runs)
      for (size_t j = 0; j < run.length; ++j)
        recon[run.first_fap + j] = static_cast<int32_t>(delta_of(run.first_index + j));
    return Status::Ok();
  }
  // Prediction plus level * scale, added modulo 2^32; a sum whose sign differs from the signs
  // of both its terms left int32. The sums go in first and come back out if any did, so the
  // loop has no branch and vectorises.
  uint32_t left_int32 = 0;
  for (const CodingState::MaskRun& run : state.mask_runs) {
    uint32_t* const r = reinterpret_cast<uint32_t*>(recon + run.first_fap);
    for (size_t j = 0; j < run.length; ++j) {
      const uint32_t delta = delta_of(run.first_index + j), sum = r[j] + delta;
      left_int32 |= (r[j] ^ sum) & (delta ^ sum);
      r[j] = sum;
    }
  }
  if (left_int32 >> 31 == 0) [[likely]]
    return Status::Ok();
  for (const CodingState::MaskRun& run : state.mask_runs) {
    uint32_t* const r = reinterpret_cast<uint32_t*>(recon + run.first_fap);
    for (size_t j = 0; j < run.length; ++j) r[j] -= delta_of(run.first_index + j);
  }
  for (size_t i = 0; i < state.active_low.size(); ++i) {  // the first value that leaves, to word it
    const uint8_t fap = state.active_low[i];
    const int64_t level = int64_t{sym[i]} + min[i];
    if (!FitsInt32(int64_t{recon[fap]} + level * scale[i]))
      return ApplyLowLevelLevel(fap, level, intra, state.fap_quant, state.recon);
  }
  return OutOfRange("internal: a reconstructed value left int32 but none is found");
}

}  // namespace fba::codec
