// Quantisation, ranges and closed-loop prediction (fba-bitstream.md §4.3, §5; the body's
// fba-bap.md §2.4, §3.3-§3.4 are the same rules with other steps and scalers), shared by the
// encoder and the decoder. Each value->symbol function has its symbol->value twin beside it;
// both update the same reconstruction, so the encoder predicts exactly what the decoder sees.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <climits>
#include <string>

#include "codec/syntax.h"
#include "fba/bap_table.h"
#include "fba/fap_table.h"
#include "fba/fap_track.h"
#include "fba/status.h"

namespace fba::codec {

inline constexpr int kRangeDelta = 60;  // one min/max code step (§1.4)
inline constexpr int kMaxFapQuant = 31;

// §5.1 quantiser: identity for step 0; a dead zone of trunc(step/2), then rounding half up.
inline int64_t Quantise(int64_t x, int64_t step) {
  if (step == 0) return x;
  const int64_t half = step / 2;
  const int64_t mag = x < 0 ? -x : x;
  const int64_t level = mag <= half ? 0 : (mag + half) / step;
  return x < 0 ? -level : level;
}
inline int64_t Dequantise(int64_t level, int64_t step) { return level * std::max<int64_t>(step, 1); }  // step >= 0

// Step of low-level FAP `fap` (§5.2): QP_i * fap_quant (0 = lossless).
inline int64_t FapStep(int fap, int fap_quant) { return static_cast<int64_t>(Fap(fap).qp) * fap_quant; }

// Range code <-> magnitude in quantised units (§1.4, fba-bap.md §2.4): trunc(c * 60 / scaler).
// The face's scaler is fap_quant, the body's bap_pred_scale[bap_quant]; both are 1 when the
// quantiser is 0.
inline int RangeFromScaledCode(int code, int scaler) { return code * kRangeDelta / scaler; }
// Smallest code whose range reaches `magnitude` (>= 0), or -1 if even code 31 does not.
int SmallestScaledRangeCode(int64_t magnitude, int scaler);
inline int RangeScaler(int fap_quant) { return fap_quant == 0 ? 1 : fap_quant; }
inline int RangeFromCode(int code, int fap_quant) { return RangeFromScaledCode(code, RangeScaler(fap_quant)); }
inline int SmallestRangeCode(int64_t magnitude, int fap_quant) {
  return SmallestScaledRangeCode(magnitude, RangeScaler(fap_quant));
}
inline int BapRangeScaler(int bap_quant) { return bap_quant == 0 ? 1 : BapPredScale(bap_quant); }

struct LevelRange {
  int min = 0;
  int max = 0;
  int size() const { return max - min + 1; }
  bool contains(int64_t level) const { return level >= min && level <= max; }
};

// trunc(c * 60 / scaler) for every code at one scaler, computed once: an intra plane needs it
// for up to four codes per masked parameter.
std::array<int, kMaxRangeCode + 1> RangeMagnitudes(int scaler);

// D's intra and P level ranges of one part's parameters, by parameter number (slot). A range
// that was never transmitted is 0/0 (for the body, D's constructor value is unknown, fba-bap.md
// §3.6; a valid stream sends every masked BAP's sets in the first intra plane that masks it).
template <size_t kSlots>
class LevelRanges {
 public:
  const LevelRange& intra(int slot) const { return intra_[static_cast<size_t>(slot)]; }
  const LevelRange& pred(int slot) const { return pred_[static_cast<size_t>(slot)]; }
  // The transmitted sets take effect for the masked parameters from `first_slot` on; sets not
  // sent keep their ranges, unrescaled (fba-bap.md §2.4).
  template <class Mask>
  void ApplyCodes(const RangeCodeSets<kSlots>& sets, const Mask& mask, int scaler, int first_slot = 1) {
    const std::array<int, kMaxRangeCode + 1> magnitude = RangeMagnitudes(scaler);
    auto code = [&](int set, size_t slot) { return magnitude[sets.codes[static_cast<size_t>(set)][slot] & kMaxRangeCode]; };
    for (size_t slot = static_cast<size_t>(first_slot); slot < kSlots; ++slot) {
      if (!mask.test(slot - 1)) continue;
      if (sets.present[kIntraMax]) intra_[slot].max = code(kIntraMax, slot);
      if (sets.present[kIntraMin]) intra_[slot].min = -code(kIntraMin, slot);
      if (sets.present[kPredMax]) pred_[slot].max = code(kPredMax, slot);
      if (sets.present[kPredMin]) pred_[slot].min = -code(kPredMin, slot);
    }
  }

 protected:
  std::array<LevelRange, kSlots> intra_{};  // [slot]; all 0/0 before the first plane
  std::array<LevelRange, kSlots> pred_{};
};
using BodyRanges = LevelRanges<kNumBaps + 1>;

// The high-level alphabet bound M (§4.3): trunc((63 + trunc(q/2)) / q).
inline int HighLevelBound(int fap_quant) { return (63 + fap_quant / 2) / fap_quant; }

// D's range state (§5.4). At every intra plane, before the min/max sets are applied: if FAP 4's
// intra range is 0/0 (always so at the first), the defaults of all FAPs 3..68 are reloaded,
// scaled by the new fap_quant. M is recomputed whenever fap_quant != 0 and kept otherwise.
class RangeState : public LevelRanges<kNumFaps + 1> {
 public:
  RangeState() = default;
  // Returns true if the defaults were reloaded.
  bool BeginIntraPlane(int fap_quant);
  void ApplyMinMax(const MinMaxSets& sets, const FapMask& mask, int fap_quant) {
    ApplyCodes(sets, mask, RangeScaler(fap_quant), kFirstLowLevelFap);
  }
  int high_level_bound() const { return high_level_bound_; }

 private:
  int high_level_bound_ = 63;
};

// The seven high-level values of §4.3, in coding order k = 0..6.
enum HighLevelIndex : int {
  kVisemeSelect1 = 0,
  kVisemeSelect2,
  kVisemeBlend,
  kExpressionSelect1,
  kExpressionIntensity1,
  kExpressionSelect2,
  kExpressionIntensity2,
  kNumHighLevel
};
const char* HighLevelName(int k);
std::array<int, kNumHighLevel> HighLevelValues(const FapFrame& frame);
void SetHighLevelValues(const std::array<int, kNumHighLevel>& v, FapFrame& frame);
// Alphabet (symbol count) of value k in intra or P planes for bound M.
int HighLevelAlphabet(int k, bool intra, int bound);

// Symbols of one plane, as coded by the arithmetic coder.
struct PlaneSymbols {
  std::array<int, kNumHighLevel> high{};
  HighLevelFlags flags;
  std::array<int, kNumFaps + 1> low{};  // [i]: the i-th masked FAP 3..68, in coding order
};

// Symbols of one plane's body part: [i] for the i-th masked BAP in coding order.
using BodySymbols = std::array<int, kNumBaps + 1>;

// The reconstruction both sides keep (the closed-loop predictor). D holds a FAP's last value
// while it is outside the mask (§5.5); the decoder's is also its output, left/right copies
// included (see StreamDecoder::FinishFrame).
struct Reconstruction {
  std::array<int32_t, kNumFaps + 1> low{};  // [FAP number]
  std::array<int, kNumHighLevel> high{};
};

// The two ways a value fails to code, worded once for every part: "<what> value V needs intra
// level L, outside the range [a, b]" and "reconstructed value of <what> leaves the 32-bit
// range". `what` names the parameter ("FAP 4 (lower_t_midlip)", "BAP 39 (r_elbow_flexion)").
Status LevelOutOfRange(const std::string& what, int64_t value, bool intra, int64_t level, const LevelRange& range);
Status LeavesInt32(const std::string& what);

// Low-level FAP: value -> symbol (encoder) and symbol -> value (decoder). On failure the
// message says what did not fit (the caller adds frame and plane).
Status LowLevelToSymbol(int fap, int64_t value, bool intra, const RangeState& ranges, int fap_quant,
                        Reconstruction& recon, int& symbol);
Status SymbolToLowLevel(int fap, int symbol, bool intra, const RangeState& ranges, int fap_quant,
                        Reconstruction& recon);

// Level and reconstruction with the step already known (the hot loops' form of the two below).
inline int64_t LevelForStep(int64_t value, bool intra, int64_t step, int32_t recon) {
  return Quantise(intra ? value : value - recon, step);
}
inline int64_t ReconForStep(int64_t level, bool intra, int64_t step, int32_t recon) {
  return (intra ? 0 : int64_t{recon}) + Dequantise(level, step);
}
inline bool FitsInt32(int64_t v) { return v >= INT32_MIN && v <= INT32_MAX; }

// The level a value would be coded with (no range check); used by the range chooser.
int64_t LowLevelLevel(int fap, int64_t value, bool intra, int fap_quant, const Reconstruction& recon);
// Advances `recon` as if `level` had been coded.
Status ApplyLowLevelLevel(int fap, int64_t level, bool intra, int fap_quant, Reconstruction& recon);

Status HighLevelToSymbol(int k, int value, bool intra, int bound, int fap_quant, Reconstruction& recon,
                         int& symbol);
Status SymbolToHighLevel(int k, int symbol, bool intra, int bound, int fap_quant, Reconstruction& recon);

}  // namespace fba::codec
