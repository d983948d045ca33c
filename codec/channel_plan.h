// The encoder's plan of one channel (channel.h) over an intra period, shared by the face's
// low-level FAPs and the body's BAPs: the intra levels and the range of closed-loop P levels
// that the tight range codes must hold, the P-fit test that decides where a period ends, the
// level choice (level_choice.h) and the smallest range codes. The encoder keeps one plan per
// part and drives both through these functions.
//
// A Frame is a FapFrame or a BapFrame: values[n - 1] is parameter n, has(n) its mask bit.
#pragma once

#include <algorithm>
#include <array>
#include <bitset>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "codec/level_choice.h"
#include "codec/prediction.h"
#include "codec/syntax.h"

namespace fba::codec {

template <size_t kSlots>
struct ChannelPlan {
  using Mask = std::bitset<kSlots - 1>;
  ChannelPlan() = default;
  explicit ChannelPlan(int first) : first_slot(first) {}
  int first_slot = 1;  // the face's FAPs 1 and 2 are high level: its channel starts at 3
  Mask coded;          // the period's coded mask (bits below first_slot are not the channel's)
  std::array<int64_t, kSlots> intra_level{};  // [slot] of the intra frame
  std::array<int64_t, kSlots> pred_min{};     // [slot] over the P frames so far (0 if none)
  std::array<int64_t, kSlots> pred_max{};
  PredictedLevelCounts<kSlots> counts;  // the P levels chosen so far (for the level choice)

  template <class F>
  void ForEachCoded(F&& f) const {
    for (int slot = first_slot; slot < static_cast<int>(kSlots); ++slot)
      if (coded.test(static_cast<size_t>(slot - 1))) f(slot);
  }
};

template <class Frame>
int32_t& ValueAt(Frame& frame, int slot) {
  return frame.values[static_cast<size_t>(slot - 1)];
}

// The intra frame's plain levels.
template <size_t kSlots, class Frame>
void RecordIntraLevels(ChannelPlan<kSlots>& plan, const Frame& frame, const std::array<int64_t, kSlots>& step) {
  plan.ForEachCoded([&](int slot) {
    plan.intra_level[static_cast<size_t>(slot)] = Quantise(frame.value(slot), step[static_cast<size_t>(slot)]);
  });
}

// Level choice (plain mode's half-step ties, or the error-bounded mode): each coded value is
// replaced by the reconstruction of the chosen level, which the plain quantiser maps back to
// exactly that level, so the tight ranges and the plane writer code the choice as made here.
// Intra: toward the next frame's plain level (its first P residual is then small). A value no
// level of the limits can hold is left as it is, so that the error names the input.
template <size_t kSlots, class Frame, class Ranges, class Bound>
void ChooseIntraLevels(const ChannelPlan<kSlots>& plan, Frame& frame, const Frame* next,
                       const std::array<int64_t, kSlots>& step, Bound&& bound, const Ranges& limits) {
  plan.ForEachCoded([&](int slot) {
    const int64_t s = step[static_cast<size_t>(slot)];
    std::optional<int64_t> next_value;
    if (next && next->has(slot)) next_value = next->value(slot);
    const int64_t level = ChooseIntraLevel(frame.value(slot), s, bound(slot), limits.intra(slot), next_value);
    const int64_t value = Dequantise(level, s);
    if (limits.intra(slot).contains(level) && FitsInt32(value)) ValueAt(frame, slot) = static_cast<int32_t>(value);
  });
}

// P: the admissible level the adaptive model makes cheapest, from the plan's reconstruction.
template <size_t kSlots, class Frame, class Ranges, class Bound>
void ChoosePredictedLevels(const ChannelPlan<kSlots>& plan, Frame& frame, const std::array<int64_t, kSlots>& step,
                           Bound&& bound, const std::array<int32_t, kSlots>& recon, const Ranges& limits) {
  plan.ForEachCoded([&](int slot) {
    const int64_t s = step[static_cast<size_t>(slot)];
    const int64_t base = recon[static_cast<size_t>(slot)];
    const int64_t level =
        ChoosePredictedLevel(frame.value(slot), base, s, bound(slot), limits.pred(slot), plan.counts.of(slot));
    const int64_t value = base + Dequantise(level, s);
    if (limits.pred(slot).contains(level) && FitsInt32(value)) ValueAt(frame, slot) = static_cast<int32_t>(value);
  });
}

// Whether a P frame fits the period: its plain levels against `trial` (the reconstruction so
// far) all lie in the P limits, with reconstructions within int32. On success `trial` is the
// new reconstruction and levels[slot] the frame's levels.
template <size_t kSlots, class Frame, class Ranges>
bool TryPredictedLevels(const ChannelPlan<kSlots>& plan, const Frame& frame, const std::array<int64_t, kSlots>& step,
                        const Ranges& limits, std::array<int32_t, kSlots>& trial, std::array<int64_t, kSlots>& levels) {
  bool fits = true;
  plan.ForEachCoded([&](int slot) {
    if (!fits) return;
    const size_t n = static_cast<size_t>(slot);
    const int64_t level = LevelForStep(frame.value(slot), false, step[n], trial[n]);
    const int64_t next = ReconForStep(level, false, step[n], trial[n]);
    if (!limits.pred(slot).contains(level) || !FitsInt32(next)) {
      fits = false;
      return;
    }
    trial[n] = static_cast<int32_t>(next);
    levels[n] = level;
  });
  return fits;
}

// A fitting P frame joins the period: its levels widen the P extremes (and are counted for the
// level choice).
template <size_t kSlots>
void CommitPredictedLevels(ChannelPlan<kSlots>& plan, const std::array<int64_t, kSlots>& levels, bool count) {
  plan.ForEachCoded([&](int slot) {
    const size_t n = static_cast<size_t>(slot);
    plan.pred_min[n] = std::min(plan.pred_min[n], levels[n]);
    plan.pred_max[n] = std::max(plan.pred_max[n], levels[n]);
    if (count) plan.counts.Count(slot, levels[n]);
  });
}

// The four sets for every coded slot (the interop rule: all four, every masked parameter, in
// every intra plane): the smallest codes holding the period's levels, or 31 everywhere.
template <size_t kSlots>
RangeCodeSets<kSlots> RangeCodesOf(const ChannelPlan<kSlots>& plan, int scaler, bool full) {
  RangeCodeSets<kSlots> sets;
  sets.present = {true, true, true, true};
  auto code = [&](int64_t magnitude) {
    return static_cast<uint8_t>(full ? kMaxRangeCode : SmallestScaledRangeCode(std::max<int64_t>(0, magnitude), scaler));
  };
  plan.ForEachCoded([&](int slot) {
    const size_t n = static_cast<size_t>(slot);
    sets.codes[kIntraMax][n] = code(plan.intra_level[n]);
    sets.codes[kIntraMin][n] = code(-plan.intra_level[n]);
    sets.codes[kPredMax][n] = code(plan.pred_max[n]);
    sets.codes[kPredMin][n] = code(-plan.pred_min[n]);
  });
  return sets;
}

// Once a period is planned with levels chosen frame by frame (greedy under the adaptive
// model), try whole-period rules for each slot as well (RuleLevels: nearest, toward zero, hold
// the previous level, the commonest nearest level), each with the ranges it would get, and
// keep the cheapest sequence. A slot's levels touch only its own model, range and
// reconstruction, so slots mix freely. Ties keep the nearest levels, then the greedy ones.
//
// input(i, slot) is frame i's input value, coded(i, slot) a reference to the value it codes
// (rewritten here); ranges_for(plan) gives the ranges the decoder would hold for a plan's
// levels; held[i] says frame i is held for skip_static (its levels stay 0, and it is not
// coded). Returns whether any coded value changed (the caller then plans the period again).
template <size_t kSlots, class Input, class Coded, class Bound, class Ranges, class RangesFor>
bool KeepCheapestLevels(const ChannelPlan<kSlots>& plan, size_t length, Input&& input, Coded&& coded,
                        const std::array<int64_t, kSlots>& step, Bound&& bound, const Ranges& limits,
                        RangesFor&& ranges_for, const std::vector<bool>& held) {
  constexpr std::array kRules = {LevelRule::kNearest, LevelRule::kTowardZero, LevelRule::kHoldPrevious,
                                 LevelRule::kCommonest};
  using Levels = std::vector<int64_t>;
  std::vector<int> slots;
  plan.ForEachCoded([&](int slot) { slots.push_back(slot); });
  std::vector<Levels> greedy(slots.size());  // [k]: the intra level, then the P levels
  std::vector<std::array<std::optional<Levels>, kRules.size()>> by_rule(slots.size());
  for (size_t k = 0; k < slots.size(); ++k) {
    const int slot = slots[k];
    const int64_t s = step[static_cast<size_t>(slot)];
    std::vector<int64_t> inputs(length);
    int32_t recon = 0;  // coded values fit int32, and so do their reconstructions
    for (size_t i = 0; i < length; ++i) {
      inputs[i] = input(i, slot);
      const int64_t level = LevelForStep(coded(i, slot), i == 0, s, recon);
      recon = static_cast<int32_t>(ReconForStep(level, i == 0, s, recon));
      greedy[k].push_back(level);
    }
    for (size_t r = 0; r < kRules.size(); ++r) {
      by_rule[k][r] = RuleLevels(kRules[r], inputs, s, bound(slot), limits.intra(slot), limits.pred(slot));
      if (by_rule[k][r] == greedy[k]) by_rule[k][r].reset();  // nothing to gain
      // A rule may not move a held frame: it would cost the plane that skipping it saves.
      for (size_t i = 1; i < length && by_rule[k][r]; ++i)
        if (held[i] && (*by_rule[k][r])[i] != 0) by_rule[k][r].reset();
    }
  }
  std::vector<size_t> coded_p;  // the P frames that will be coded (held ones are skipped)
  for (size_t i = 1; i < length; ++i)
    if (!held[i]) coded_p.push_back(i);
  auto code_length = [&coded_p](const auto& ranges, int slot, const Levels& levels) {
    Levels p;
    p.reserve(coded_p.size());
    for (const size_t i : coded_p) p.push_back(levels[i]);
    return PeriodCodeLength(ranges.intra(slot), levels[0], ranges.pred(slot), p);
  };
  const auto greedy_ranges = ranges_for(plan);
  std::vector<double> best_bits(slots.size());
  std::vector<int> best_rule(slots.size(), -1);  // index into kRules, -1 = greedy
  for (size_t k = 0; k < slots.size(); ++k) best_bits[k] = code_length(greedy_ranges, slots[k], greedy[k]);
  for (size_t r = 0; r < kRules.size(); ++r) {
    // One set of ranges per rule, every slot the rule reaches taking the rule's levels (range
    // codes are per slot).
    ChannelPlan<kSlots> rule_plan = plan;
    bool any = false;
    for (size_t k = 0; k < slots.size(); ++k) {
      if (!by_rule[k][r]) continue;
      const size_t n = static_cast<size_t>(slots[k]);
      const Levels& levels = *by_rule[k][r];
      rule_plan.intra_level[n] = levels[0];
      rule_plan.pred_min[n] = 0;
      rule_plan.pred_max[n] = 0;
      for (size_t i = 1; i < levels.size(); ++i) {
        rule_plan.pred_min[n] = std::min(rule_plan.pred_min[n], levels[i]);
        rule_plan.pred_max[n] = std::max(rule_plan.pred_max[n], levels[i]);
      }
      any = true;
    }
    if (!any) continue;
    const auto rule_ranges = ranges_for(rule_plan);
    for (size_t k = 0; k < slots.size(); ++k) {
      if (!by_rule[k][r]) continue;
      const double bits = code_length(rule_ranges, slots[k], *by_rule[k][r]);
      // The nearest rule (r = 0) wins ties; a later rule must be strictly cheaper.
      if (r == 0 ? bits <= best_bits[k] : bits < best_bits[k]) {
        best_bits[k] = bits;
        best_rule[k] = static_cast<int>(r);
      }
    }
  }
  bool changed = false;
  for (size_t k = 0; k < slots.size(); ++k) {
    if (best_rule[k] < 0) continue;
    changed = true;
    // Code the values the levels reconstruct to: the plain quantiser maps each back to its level.
    const int slot = slots[k];
    const Levels& levels = *by_rule[k][static_cast<size_t>(best_rule[k])];
    int32_t recon = 0;  // RuleLevels keeps every reconstruction within int32
    for (size_t i = 0; i < length; ++i) {
      recon = static_cast<int32_t>(ReconForStep(levels[i], i == 0, step[static_cast<size_t>(slot)], recon));
      coded(i, slot) = recon;
    }
  }
  return changed;
}

}  // namespace fba::codec
