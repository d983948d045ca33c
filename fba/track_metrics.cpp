#include "fba/track_metrics.h"

#include <algorithm>
#include <cmath>

namespace fba {
namespace {

// Held playback state of one track.
struct Held {
  std::array<int32_t, kNumFaps> values{};
  VisemeParams viseme;
  ExpressionParams expression;
  void Apply(const FapFrame& f) {
    for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n)
      if (f.has(n)) values[static_cast<size_t>(n - 1)] = f.value(n);
    if (f.has(1)) viseme = f.viseme;
    if (f.has(2)) expression = f.expression;
  }
};

FapMask UsedFaps(const FapTrack& t) {
  FapMask used;
  for (const FapFrame& f : t.frames) used |= f.mask;
  return used;
}

}  // namespace

TrackError CompareTracks(const FapTrack& a, const FapTrack& b) {
  TrackError e;
  e.frames_a = a.frames.size();
  e.frames_b = b.frames.size();
  e.frames_compared = std::min(e.frames_a, e.frames_b);
  const FapMask used = UsedFaps(a) | UsedFaps(b);
  for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n)
    if (used.test(static_cast<size_t>(n - 1))) {
      e.per_fap[static_cast<size_t>(n - 1)].active = true;
      ++e.active_faps;
    }
  std::array<double, kNumFaps> sum_sq{};
  double total_sq = 0;
  Held ha, hb;
  for (size_t i = 0; i < e.frames_compared; ++i) {
    ha.Apply(a.frames[i]);
    hb.Apply(b.frames[i]);
    double frame_sq = 0;
    for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
      const size_t k = static_cast<size_t>(n - 1);
      if (!e.per_fap[k].active) continue;
      const double d = static_cast<double>(ha.values[k]) - hb.values[k];
      e.per_fap[k].max_abs = std::max(e.per_fap[k].max_abs, std::fabs(d));
      sum_sq[k] += d * d;
      frame_sq += d * d;
    }
    total_sq += frame_sq;
    e.frame_rms.push_back(e.active_faps > 0 ? std::sqrt(frame_sq / e.active_faps) : 0.0);
    if ((used.test(0)) && !(ha.viseme == hb.viseme)) ++e.viseme_mismatches;
    if ((used.test(1)) && !(ha.expression == hb.expression)) ++e.expression_mismatches;
  }
  if (e.frames_compared > 0) {
    for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
      FapError& f = e.per_fap[static_cast<size_t>(n - 1)];
      if (!f.active) continue;
      f.rms = std::sqrt(sum_sq[static_cast<size_t>(n - 1)] / static_cast<double>(e.frames_compared));
      e.max_abs = std::max(e.max_abs, f.max_abs);
    }
    if (e.active_faps > 0) e.rms = std::sqrt(total_sq / (static_cast<double>(e.frames_compared) * e.active_faps));
  }
  return e;
}

}  // namespace fba
