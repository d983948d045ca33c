#include "codec/level_choice.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "codec/arith.h"

namespace fba::codec {
namespace {

int64_t FloorDiv(int64_t a, int64_t b) {
  const int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}
int64_t CeilDiv(int64_t a, int64_t b) { return -FloorDiv(-a, b); }

LevelInterval Intersect(const LevelInterval& w, const LevelRange& r) {
  return {std::max<int64_t>(w.lo, r.min), std::min<int64_t>(w.hi, r.max)};
}

int64_t Magnitude(int64_t v) { return v < 0 ? -v : v; }

}  // namespace

LevelInterval AdmissibleLevels(int64_t x, int64_t base, int64_t step, int64_t max_error) {
  const int64_t d = x - base;
  if (step == 0) return {d - max_error, d + max_error};
  return {CeilDiv(d - max_error, step), FloorDiv(d + max_error, step)};
}

void LevelHistogram::Count(int64_t level) {
  auto it = std::lower_bound(counts_.begin(), counts_.end(), level, [](const auto& e, int64_t l) { return e.first < l; });
  if (it != counts_.end() && it->first == level)
    ++it->second;
  else
    counts_.insert(it, {level, 1});
}

uint32_t LevelHistogram::count(int64_t level) const {
  auto it = std::lower_bound(counts_.begin(), counts_.end(), level, [](const auto& e, int64_t l) { return e.first < l; });
  return (it != counts_.end() && it->first == level) ? it->second : 0;
}

int64_t LevelHistogram::MostFrequent(const LevelInterval& window, int64_t plain) const {
  // Unseen levels all have count 0; the best of them is the window's level nearest `plain`.
  int64_t best = std::clamp(plain, window.lo, window.hi);
  uint32_t best_count = 0;
  auto rank = [plain](int64_t l) { return std::tuple(Magnitude(l - plain), Magnitude(l), l); };
  auto it = std::lower_bound(counts_.begin(), counts_.end(), window.lo, [](const auto& e, int64_t l) { return e.first < l; });
  for (; it != counts_.end() && it->first <= window.hi; ++it) {
    if (it->second > best_count || (it->second == best_count && rank(it->first) < rank(best))) {
      best = it->first;
      best_count = it->second;
    }
  }
  return best;
}

int64_t ChooseIntraLevel(int64_t x, int64_t step, int64_t max_error, const LevelRange& range,
                         std::optional<int64_t> next_value) {
  const int64_t plain = Quantise(x, step);
  const LevelInterval window = Intersect(AdmissibleLevels(x, 0, step, max_error), range);
  if (window.empty()) return plain;
  const int64_t target = next_value ? Quantise(*next_value, step) : plain;
  return std::clamp(target, window.lo, window.hi);
}

int64_t ChoosePredictedLevel(int64_t x, int64_t base, int64_t step, int64_t max_error, const LevelRange& range,
                             const LevelHistogram& counts) {
  const int64_t plain = Quantise(x - base, step);
  const LevelInterval window = Intersect(AdmissibleLevels(x, base, step, max_error), range);
  if (window.empty()) return plain;
  return counts.MostFrequent(window, plain);
}

std::optional<std::vector<int64_t>> RuleLevels(LevelRule rule, std::span<const int64_t> values, int64_t step,
                                               int64_t max_error, const LevelRange& intra_limit,
                                               const LevelRange& pred_limit) {
  if (values.empty()) return std::nullopt;
  LevelHistogram commonest;  // the nearest rule's P levels
  if (rule == LevelRule::kCommonest) {
    const auto nearest = RuleLevels(LevelRule::kNearest, values, step, max_error, intra_limit, pred_limit);
    if (!nearest) return std::nullopt;
    for (size_t i = 1; i < nearest->size(); ++i) commonest.Count((*nearest)[i]);
  }
  std::vector<int64_t> levels;
  levels.reserve(values.size());
  int64_t level = 0;
  if (rule == LevelRule::kNearest) {
    level = Quantise(values[0], step);
  } else {
    const LevelInterval window = Intersect(AdmissibleLevels(values[0], 0, step, max_error), intra_limit);
    if (window.empty()) return std::nullopt;
    std::optional<int64_t> next;
    if (values.size() > 1) next = values[1];
    level = rule == LevelRule::kTowardZero ? std::clamp<int64_t>(0, window.lo, window.hi)
                                           : ChooseIntraLevel(values[0], step, max_error, intra_limit, next);
  }
  if (!intra_limit.contains(level)) return std::nullopt;
  int64_t recon = Dequantise(level, step);
  if (!FitsInt32(recon)) return std::nullopt;
  levels.push_back(level);
  int64_t previous = 0;
  for (size_t i = 1; i < values.size(); ++i) {
    if (rule == LevelRule::kNearest) {
      level = Quantise(values[i] - recon, step);
      if (!pred_limit.contains(level)) return std::nullopt;
    } else {
      const LevelInterval window = Intersect(AdmissibleLevels(values[i], recon, step, max_error), pred_limit);
      if (window.empty()) return std::nullopt;
      if (rule == LevelRule::kCommonest)
        level = commonest.MostFrequent(window, Quantise(values[i] - recon, step));
      else
        level = std::clamp<int64_t>(rule == LevelRule::kTowardZero ? 0 : previous, window.lo, window.hi);
    }
    recon += Dequantise(level, step);
    if (!FitsInt32(recon)) return std::nullopt;
    levels.push_back(level);
    previous = level;
  }
  return levels;
}

double PeriodCodeLength(const LevelRange& intra_range, int64_t intra_level, const LevelRange& pred_range,
                        std::span<const int64_t> pred_levels) {
  (void)intra_level;  // every intra level costs the same under the uniform model
  double bits = std::log2(static_cast<double>(intra_range.size()));
  if (pred_range.size() <= 1) return bits;  // a one-symbol model codes nothing
  AcModel model;
  model.Reset(pred_range.size(), /*adaptive=*/true);
  for (const int64_t level : pred_levels) {
    const int symbol = static_cast<int>(level - pred_range.min);
    bits += std::log2(static_cast<double>(model.total()) / model.frequency(symbol));
    model.Update(symbol);
  }
  return bits;
}

}  // namespace fba::codec
