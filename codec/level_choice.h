// Error-bounded level choice (codec/README.md, "Error-bounded mode"): with --max-error E the
// encoder may code, per low-level FAP value, any level whose closed-loop reconstruction lies
// within E of the input (E = floor(step / 2) in plain mode, for FAPs and BAPs alike). These functions pick that level; the encoder then codes the value the
// level reconstructs to, which the plain quantiser maps back to exactly that level, so the
// period planner, the tight range choice and the plane writer need nothing else.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "codec/prediction.h"
#include "fba/fap_table.h"

namespace fba::codec {

// Largest accepted max_error (FAP units): far beyond any FAP value, and small enough that
// x +- max_error never overflows.
inline constexpr int kMaxErrorBound = 1 << 30;

// Inclusive level interval; empty when lo > hi.
struct LevelInterval {
  int64_t lo = 0;
  int64_t hi = -1;
  bool empty() const { return lo > hi; }
  bool contains(int64_t level) const { return level >= lo && level <= hi; }
};

// Levels l with |base + dequant(l, step) - x| <= max_error (step 0: dequant is the identity).
LevelInterval AdmissibleLevels(int64_t x, int64_t base, int64_t step, int64_t max_error);

// How often each level was chosen: the adaptive P model's frequency of a level is 1 + its
// count since the intra plane (§6.2) until the model's first halving, whatever the alphabet,
// so levels can be ranked before the tight ranges are known.
class LevelHistogram {
 public:
  void Count(int64_t level);
  uint32_t count(int64_t level) const;
  // The level of `window` with the largest count; ties go to the level nearest `plain`, then
  // to the smaller magnitude, then to the lower level. `window` must not be empty.
  int64_t MostFrequent(const LevelInterval& window, int64_t plain) const;

 private:
  std::vector<std::pair<int64_t, uint32_t>> counts_;  // (level, count), sorted by level; few
};

// The P levels chosen since the intra plane, per parameter (slot: FAP or BAP number).
template <size_t kSlots>
class PredictedLevelCounts {
 public:
  void Count(int slot, int64_t level) { counts_[static_cast<size_t>(slot)].Count(level); }
  const LevelHistogram& of(int slot) const { return counts_[static_cast<size_t>(slot)]; }

 private:
  std::array<LevelHistogram, kSlots> counts_{};  // [slot]
};

// The intra level of value x: inside `range` and within max_error of x if possible, nearest to
// `next_value`'s plain intra level (the following frame, when it carries the FAP: its first P
// residual is then small), else nearest to x's own plain level. Falls back to the plain level
// when no level of `range` reaches x within max_error.
int64_t ChooseIntraLevel(int64_t x, int64_t step, int64_t max_error, const LevelRange& range,
                         std::optional<int64_t> next_value);

// The predicted level of value x after reconstruction `base`: among the admissible levels of
// `range`, the one the adaptive model makes cheapest (the most frequent in `counts`, the
// parameter's P levels so far); the plain level when none is admissible.
int64_t ChoosePredictedLevel(int64_t x, int64_t base, int64_t step, int64_t max_error, const LevelRange& range,
                             const LevelHistogram& counts);

// Whole-period rules the encoder also tries for each FAP, beside its frame-by-frame choice:
// the nearest level (the plain quantiser), the admissible level nearest zero, and the
// admissible level nearest the previous P level (long runs of one symbol), and the admissible
// level the nearest rule uses most often over the period (fewer distinct symbols).
enum class LevelRule { kNearest, kTowardZero, kHoldPrevious, kCommonest };

// One FAP's levels over a period under `rule`, closed loop: the intra level of values[0]
// (nearest, or toward values[1] as ChooseIntraLevel does), then the P level of each later
// value. Every level lies in its limits and reconstructs within max_error of its value (the
// nearest rule: within the quantiser's own bound) to an int32; nullopt when one cannot.
std::optional<std::vector<int64_t>> RuleLevels(LevelRule rule, std::span<const int64_t> values, int64_t step,
                                               int64_t max_error, const LevelRange& intra_limit,
                                               const LevelRange& pred_limit);

// Ideal code length in bits of one FAP's levels over an intra period: the intra level under its
// uniform model, then the P levels under the adaptive P model as the coder updates it (§6.2,
// halving included). The arithmetic coder spends this within a few bits per segment, so the
// encoder compares level sequences by it. Levels must lie inside their ranges.
double PeriodCodeLength(const LevelRange& intra_range, int64_t intra_level, const LevelRange& pred_range,
                        std::span<const int64_t> pred_levels);

}  // namespace fba::codec
