// A channel: a part's low-level parameters, coded as one adaptive-AC symbol per masked
// parameter in one segment, predicted closed loop from the last reconstruction. The face's
// FAPs 3..68 (fba-bitstream.md §5) and the body's BAPs 1..296 (fba-bap.md §3) are both channels;
// they differ in their steps, their coding order and their range scaler, which the caller
// gives. Everything a channel does between planes is here, once, for both parts.
//
// Slots are parameter numbers: FAP n or BAP n is slot n (slot 0 unused), and a part's mask
// has bit n - 1 for it. Per-plane tables are by coding-order index i (the i-th masked slot).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "codec/prediction.h"
#include "fba/status.h"

namespace fba::codec {

// A run of masked slots with consecutive numbers in coding order: slots first_slot.. are coded
// as indices first_index.., so a P plane's reconstruction walks both the coding-order tables and
// the reconstruction in memory order, and vectorises. (A face mask has a handful of runs; a
// full body mask some fifty, since the body's groups interleave.)
struct MaskRun {
  uint16_t first_slot;
  uint16_t first_index;
  uint16_t length;
};

// What reconstructing the i-th masked slot from its symbol takes, set at every intra plane:
// level = symbol + min, value = level * scale (plus the prediction in P planes), scale = the
// step or 1 when the quantiser is 0. A level of any range is at most 1860 / scaler and a step
// at most 512 * scaler (FAP QP or BQP 512), so |level * scale| <= 1860 * 512, within int32.
template <size_t kSlots>
struct ChannelTables {
  std::vector<uint16_t> active;  // the masked slots, in coding order
  std::array<int32_t, kSlots> intra_min{};
  std::array<int32_t, kSlots> pred_min{};
  std::array<int32_t, kSlots> scale{};
  std::vector<MaskRun> runs;

  // The tables of `mask` walked in `order` (every slot of the part, coding order) with the
  // ranges just set for the plane and the steps [slot] of its quantiser.
  template <class Mask, class Ranges>
  void Build(const Mask& mask, std::span<const uint16_t> order, const Ranges& ranges,
             const std::array<int64_t, kSlots>& step) {
    active.clear();
    runs.clear();
    active.reserve(order.size());  // once for the largest mask, not one growth step at a time
    runs.reserve(order.size() / 2);
    for (const uint16_t slot : order) {
      if (!mask.test(static_cast<size_t>(slot - 1))) continue;
      const size_t i = active.size();
      intra_min[i] = ranges.intra(slot).min;
      pred_min[i] = ranges.pred(slot).min;
      scale[i] = static_cast<int32_t>(Dequantise(1, step[slot]));
      if (!runs.empty() && runs.back().first_slot + runs.back().length == slot)
        ++runs.back().length;
      else
        runs.push_back({slot, static_cast<uint16_t>(i), 1});
      active.push_back(slot);
    }
  }
};

// The encoder's side: the symbols[i] of the values value_of(slot) of the masked slots, updating
// the reconstruction [slot]. A value whose level lies outside its range (or whose reconstruction
// leaves int32) fails with describe(slot, value, intra, level, range), which words the error.
template <size_t kSlots, class ValueOf, class Ranges, class Describe>
Status ChannelValuesToSymbols(ValueOf&& value_of, bool intra, const Ranges& ranges,
                              const std::array<int64_t, kSlots>& step, const ChannelTables<kSlots>& tables,
                              std::array<int32_t, kSlots>& recon, int* symbols, Describe&& describe) {
  for (size_t i = 0; i < tables.active.size(); ++i) {
    const uint16_t slot = tables.active[i];
    const LevelRange& range = intra ? ranges.intra(slot) : ranges.pred(slot);
    int32_t& r = recon[slot];
    const int64_t value = value_of(slot);
    const int64_t level = LevelForStep(value, intra, step[slot], r);
    const int64_t next = ReconForStep(level, intra, step[slot], r);
    if (!range.contains(level) || !FitsInt32(next)) [[unlikely]]
      return describe(slot, value, intra, level, range);
    symbols[i] = static_cast<int>(level - range.min);
    r = static_cast<int32_t>(next);
  }
  return Status::Ok();
}

// The decoder's side (its hot loop): the reconstruction [slot] from a plane's symbols[i], all or
// nothing: a plane whose value would leave int32 leaves the reconstruction (which is also D's
// held output) as it was, and fails with leaves_int32(slot).
template <size_t kSlots, class LeavesInt32>
Status ChannelSymbolsToRecon(const int* symbols, bool intra, const ChannelTables<kSlots>& tables,
                             std::array<int32_t, kSlots>& reconstruction, LeavesInt32&& leaves_int32) {
  const int32_t* const min = intra ? tables.intra_min.data() : tables.pred_min.data();
  const int32_t* const scale = tables.scale.data();
  int32_t* const recon = reconstruction.data();
  auto delta_of = [&](size_t i) {  // level * scale, within int32 (see ChannelTables)
    return static_cast<uint32_t>(symbols[i] + min[i]) * static_cast<uint32_t>(scale[i]);
  };
  if (intra) {  // an intra value is its level times the step: it cannot leave int32
    for (const MaskRun& run : tables.runs)
      for (size_t j = 0; j < run.length; ++j) recon[run.first_slot + j] = static_cast<int32_t>(delta_of(run.first_index + j));
    return Status::Ok();
  }
  // Prediction plus level * scale, added modulo 2^32; a sum whose sign differs from the signs
  // of both its terms left int32. The sums go in first and come back out if any did, so the
  // loop has no branch and vectorises.
  uint32_t left_int32 = 0;
  for (const MaskRun& run : tables.runs) {
    uint32_t* const r = reinterpret_cast<uint32_t*>(recon + run.first_slot);
    for (size_t j = 0; j < run.length; ++j) {
      const uint32_t delta = delta_of(run.first_index + j), sum = r[j] + delta;
      left_int32 |= (r[j] ^ sum) & (delta ^ sum);
      r[j] = sum;
    }
  }
  if (left_int32 >> 31 == 0) [[likely]]
    return Status::Ok();
  for (const MaskRun& run : tables.runs) {
    uint32_t* const r = reinterpret_cast<uint32_t*>(recon + run.first_slot);
    for (size_t j = 0; j < run.length; ++j) r[j] -= delta_of(run.first_index + j);
  }
  for (size_t i = 0; i < tables.active.size(); ++i) {  // the first value that leaves, to word it
    const uint16_t slot = tables.active[i];
    const int64_t level = int64_t{symbols[i]} + min[i];
    if (!FitsInt32(int64_t{recon[slot]} + level * scale[i])) return leaves_int32(slot);
  }
  return OutOfRange("internal: a reconstructed value left int32 but none is found");
}

}  // namespace fba::codec
