#include "codec/prediction.h"

#include <limits>

namespace fba::codec {
namespace {

std::string RangeText(const LevelRange& r) { return "[" + std::to_string(r.min) + ", " + std::to_string(r.max) + "]"; }

bool IsSelect(int k) {
  return k == kVisemeSelect1 || k == kVisemeSelect2 || k == kExpressionSelect1 || k == kExpressionSelect2;
}
int SelectCount(int k) { return (k == kVisemeSelect1 || k == kVisemeSelect2) ? kNumVisemes : kNumExpressions; }

}  // namespace

std::array<int, kMaxRangeCode + 1> RangeMagnitudes(int scaler) {
  std::array<int, kMaxRangeCode + 1> magnitude;
  for (int code = 0; code <= kMaxRangeCode; ++code) magnitude[static_cast<size_t>(code)] = RangeFromScaledCode(code, scaler);
  return magnitude;
}

int SmallestScaledRangeCode(int64_t magnitude, int scaler) {
  if (magnitude <= 0) return 0;
  for (int code = 0; code <= kMaxRangeCode; ++code)
    if (RangeFromScaledCode(code, scaler) >= magnitude) return code;
  return -1;
}

// ---------------------------------------------------------------------------------------
// Ranges

bool RangeState::BeginIntraPlane(int fap_quant) {
  if (fap_quant != 0) high_level_bound_ = HighLevelBound(fap_quant);
  const LevelRange& fap4 = intra_[4];
  if (fap4.min != 0 || fap4.max != 0) return false;
  // The defaults are multiples of 60 (checked with the FAP table) up to 1860 (§2.1), so
  // default / scaler is the magnitude of code default / 60.
  const std::array<int, kMaxRangeCode + 1> magnitude = RangeMagnitudes(RangeScaler(fap_quant));
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    const int i = magnitude[static_cast<size_t>(Fap(fap).default_intra_range / kRangeDelta)];
    const int p = magnitude[static_cast<size_t>(Fap(fap).default_p_range / kRangeDelta)];
    intra_[static_cast<size_t>(fap)] = {-i, i};
    pred_[static_cast<size_t>(fap)] = {-p, p};
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// Low-level FAPs

int64_t LowLevelLevel(int fap, int64_t value, bool intra, int fap_quant, const Reconstruction& recon) {
  const int64_t step = FapStep(fap, fap_quant);
  return intra ? Quantise(value, step) : Quantise(value - recon.low[static_cast<size_t>(fap)], step);
}

Status ApplyLowLevelLevel(int fap, int64_t level, bool intra, int fap_quant, Reconstruction& recon) {
  int32_t& r = recon.low[static_cast<size_t>(fap)];
  const int64_t next = (intra ? 0 : int64_t{r}) + Dequantise(level, FapStep(fap, fap_quant));
  if (!FitsInt32(next)) return LeavesInt32("FAP " + std::to_string(fap) + " (" + std::string(Fap(fap).name) + ")");
  r = static_cast<int32_t>(next);
  return Status::Ok();
}

Status LevelOutOfRange(const std::string& what, int64_t value, bool intra, int64_t level, const LevelRange& range) {
  return OutOfRange(what + " value " + std::to_string(value) + (intra ? " needs intra level " : " needs predicted level ") +
                    std::to_string(level) + ", outside the range " + RangeText(range));
}

Status LeavesInt32(const std::string& what) {
  return OutOfRange("reconstructed value of " + what + " leaves the 32-bit range");
}

Status LowLevelToSymbol(int fap, int64_t value, bool intra, const RangeState& ranges, int fap_quant,
                        Reconstruction& recon, int& symbol) {
  const int64_t level = LowLevelLevel(fap, value, intra, fap_quant, recon);
  const LevelRange& range = intra ? ranges.intra(fap) : ranges.pred(fap);
  if (!range.contains(level))
    return LevelOutOfRange("FAP " + std::to_string(fap) + " (" + std::string(Fap(fap).name) + ")", value, intra, level,
                           range);
  symbol = static_cast<int>(level - range.min);
  return ApplyLowLevelLevel(fap, level, intra, fap_quant, recon);
}

Status SymbolToLowLevel(int fap, int symbol, bool intra, const RangeState& ranges, int fap_quant,
                        Reconstruction& recon) {
  const LevelRange& range = intra ? ranges.intra(fap) : ranges.pred(fap);
  return ApplyLowLevelLevel(fap, int64_t{symbol} + range.min, intra, fap_quant, recon);
}

// ---------------------------------------------------------------------------------------
// High-level FAPs (§4.3)

const char* HighLevelName(int k) {
  static constexpr const char* kNames[kNumHighLevel] = {
      "viseme_select1",     "viseme_select2",        "viseme_blend",          "expression_select1",
      "expression_intensity1", "expression_select2", "expression_intensity2"};
  return kNames[k];
}

std::array<int, kNumHighLevel> HighLevelValues(const FapFrame& f) {
  return {f.viseme.select1,    f.viseme.select2,       f.viseme.blend,         f.expression.select1,
          f.expression.intensity1, f.expression.select2, f.expression.intensity2};
}

void SetHighLevelValues(const std::array<int, kNumHighLevel>& v, FapFrame& f) {
  f.viseme.select1 = v[kVisemeSelect1];
  f.viseme.select2 = v[kVisemeSelect2];
  f.viseme.blend = v[kVisemeBlend];
  f.expression.select1 = v[kExpressionSelect1];
  f.expression.intensity1 = v[kExpressionIntensity1];
  f.expression.select2 = v[kExpressionSelect2];
  f.expression.intensity2 = v[kExpressionIntensity2];
}

int HighLevelAlphabet(int k, bool intra, int bound) {
  if (IsSelect(k)) return intra ? SelectCount(k) : 2 * SelectCount(k) - 1;
  return intra ? bound + 1 : 2 * bound + 1;
}

Status HighLevelToSymbol(int k, int value, bool intra, int bound, int fap_quant, Reconstruction& recon,
                         int& symbol) {
  int& prev = recon.high[static_cast<size_t>(k)];
  const int alphabet = HighLevelAlphabet(k, intra, bound);
  int64_t sym = 0;
  int64_t next = 0;
  if (IsSelect(k)) {
    if (value < 0 || value >= SelectCount(k))
      return OutOfRange(std::string(HighLevelName(k)) + " = " + std::to_string(value) + " is outside 0.." +
                        std::to_string(SelectCount(k) - 1));
    sym = intra ? value : int64_t{value} - prev + (SelectCount(k) - 1);
    next = value;
  } else {
    int64_t level = Quantise(intra ? int64_t{value} : int64_t{value} - prev, fap_quant);
    auto recon_of = [&](int64_t l) { return (intra ? 0 : int64_t{prev}) + Dequantise(l, fap_quant); };
    // The top level can reconstruct above 63 (M = (63 + q/2) / q gives 64 at q = 2, 65 at 5, 66
    // at 6): D outputs that, but no .fap file can hold it. Of the levels whose reconstruction
    // lies within 0..63, take the one nearest the value, so our streams never need the cap.
    if (value >= 0 && value <= kMaxHighLevelWeight) {
      while (recon_of(level) > kMaxHighLevelWeight) --level;
      while (recon_of(level) < 0) ++level;
    }
    sym = intra ? level : level + bound;
    next = recon_of(level);
  }
  if (sym < 0 || sym >= alphabet)
    return OutOfRange(std::string(HighLevelName(k)) + " = " + std::to_string(value) + " cannot be coded: " +
                      (intra ? "intra" : "predicted") + " symbol " + std::to_string(sym) + " outside 0.." +
                      std::to_string(alphabet - 1) + " (M = " + std::to_string(bound) + ")");
  symbol = static_cast<int>(sym);
  prev = static_cast<int>(next);
  return Status::Ok();
}

Status SymbolToHighLevel(int k, int symbol, bool intra, int bound, int fap_quant, Reconstruction& recon) {
  int& prev = recon.high[static_cast<size_t>(k)];
  if (IsSelect(k)) {
    prev = intra ? symbol : prev + symbol - (SelectCount(k) - 1);
    return Status::Ok();
  }
  const int64_t level = intra ? symbol : symbol - bound;
  const int64_t next = (intra ? 0 : prev) + Dequantise(level, fap_quant);
  if (!FitsInt32(next))
    return OutOfRange(std::string("reconstructed ") + HighLevelName(k) + " leaves the 32-bit range");
  prev = static_cast<int>(next);
  return Status::Ok();
}

}  // namespace fba::codec
