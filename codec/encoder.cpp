#include "codec/encoder.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace fba::codec {
namespace {

// Where D's nextbits_bytealigned() looks from position x: the next byte boundary, or one whole
// byte further when x is already aligned (§1.2).
uint64_t PeekWindow(uint64_t x) { return (x % 8 == 0) ? x + 8 : (x + 7) / 8 * 8; }

// Bits of a plane inside D's peek window below which the window cannot hold a start code
// (see MayPoseAsStartCode).
constexpr uint64_t kSafePeekBits = 21;

}  // namespace

Result<Encoder> Encoder::Create(const EncoderOptions& options) {
  if (options.fap_quant < 0 || options.fap_quant > kMaxFapQuant)
    return InvalidArgument("fap_quant " + std::to_string(options.fap_quant) + " is outside 0..31");
  if (options.max_error < 0 || options.max_error > kMaxErrorBound)
    return InvalidArgument("max error " + std::to_string(options.max_error) + " is outside 0.." +
                           std::to_string(kMaxErrorBound));
  if (options.intra_period < 1)
    return InvalidArgument("intra period " + std::to_string(options.intra_period) + " must be at least 1 frame");
  if (options.partial_mask_type != kGroupMask && options.partial_mask_type != kGroupMaskInterpolate)
    return InvalidArgument("partial mask type must be 1 or 2");
  TemporalHeader probe;
  if (!(options.fps > 0)) return InvalidArgument("frame rate " + std::to_string(options.fps) + " must be positive");
  if (options.send_frame_rate) FBA_RETURN_IF_ERROR(SetFrameRate(options.fps, probe));
  Encoder enc(options);
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
    enc.steps_[static_cast<size_t>(fap)] = FapStep(fap, options.fap_quant);
  enc.out_.PutBits(kObjectStartCode, 32);
  return enc;
}

std::string Encoder::FrameLabel(const PendingFrame& f) const {
  return options_.source_name + ": frame " + std::to_string(f.number);
}

Status Encoder::AddFrame(const FapFrame& frame, const FrameExtras& extras) {
  if (finished_) return InvalidArgument("encoder: frame added after Finish()");
  if (extras.frames_to_skip < 0 || extras.frames_to_skip > kMaxFramesToSkip)
    return InvalidArgument("encoder: frames_to_skip " + std::to_string(extras.frames_to_skip) + " is out of range");
  pending_.push_back({frame, extras, frames_added_++, frame});
  return EncodeBuffered(false);
}

Status Encoder::Finish() {
  if (finished_) return Status::Ok();
  if (frames_added_ == 0) return InvalidArgument(options_.source_name + ": no frames to encode (a stream needs a plane)");
  FBA_RETURN_IF_ERROR(EncodeBuffered(true));
  out_.StuffToByteBoundary();
  out_.PutBits(kEndCode, 32);
  CheckReadAhead(true);
  finished_ = true;
  return Status::Ok();
}

std::vector<uint8_t> Encoder::TakeBytes() {
  uint64_t limit = out_.position();
  for (const SegmentEnd& c : open_checks_) limit = std::min(limit, c.bit);
  return out_.TakeCompleteBytesBefore(limit);
}

// ---------------------------------------------------------------------------------------
// Period planning

Status Encoder::EncodeBuffered(bool flush_all) {
  for (;;) {
    FBA_RETURN_IF_ERROR(ExtendPlan(flush_all));
    if (plan_.length == 0) return Status::Ok();
    // A period is encoded once it is complete and we know whether a frame follows it (the last
    // plane of the stream gets special care), or when flushing.
    const bool known_follow = pending_.size() > plan_.length;
    if (!flush_all && !(plan_.closed && known_follow)) return Status::Ok();
    if (choosing_levels()) KeepCheapestLevelsPerFap();
    FBA_RETURN_IF_ERROR(EncodePeriod(/*last_of_stream=*/!known_follow));
  }
}

Status Encoder::ExtendPlan(bool flush_all) {
  const int q = options_.fap_quant;
  while (plan_.length < pending_.size() && !plan_.closed) {
    PendingFrame& f = pending_[plan_.length];
    const bool choose = choosing_levels() && !replanning_;
    if (choose) {  // a frame planned again (a new period, a guard intra) starts afresh
      f.frame = f.input;
      f.pinned_static = false;
    }
    if (plan_.length == 0) {
      // The error-bounded intra choice looks one frame ahead.
      if (choose && pending_.size() < 2 && !flush_all) return Status::Ok();
      plan_.coded_mask = CodedMask(f.input);
      // The limits a value must fit: code 31 when the encoder sends the sets, D's defaults (as
      // D will hold them at this plane) when it does not.
      plan_.limits = state_.ranges;
      plan_.limits.BeginIntraPlane(q);
      if (options_.ranges != RangeChoice::kDefaults) {
        MinMaxSets widest;
        widest.present = {true, true, true, true};
        for (auto& set : widest.codes) set.fill(kMaxRangeCode);
        plan_.limits.ApplyMinMax(widest, plan_.coded_mask, q);
      }
      if (choose) ChooseIntraLevels(0);
      plan_.recon = state_.recon;
      plan_.pred_min.fill(0);
      plan_.pred_max.fill(0);
      CodingState probe;
      probe.ranges = plan_.limits;
      probe.mask = plan_.coded_mask;
      probe.fap_quant = q;
      probe.step = steps_;
      for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
        if (probe.mask.test(static_cast<size_t>(fap - 1))) probe.active_low.push_back(static_cast<uint8_t>(fap));
      probe.recon = plan_.recon;
      PlaneSymbols symbols;
      if (Status st = FrameToSymbols(f.frame, true, probe, symbols, FrameLabel(f)); !st.ok())
        return Status(st.code(), st.message() + " (no 5-bit range code reaches it at fap_quant " +
                                     std::to_string(q) + ")");
      for (const uint8_t fap : probe.active_low)
        plan_.intra_level[fap] = LowLevelLevel(fap, f.frame.value(fap), true, q, plan_.recon);
      plan_.recon = probe.recon;
      plan_.length = 1;
      continue;
    }
    if (plan_.length >= std::min(plan_.max_length, static_cast<size_t>(options_.intra_period)) ||
        f.frame.mask != pending_[0].frame.mask || f.extras.force_intra || CodedMask(f.input) != plan_.coded_mask) {
      plan_.closed = true;
      break;
    }
    if (choose) {
      // A frame every coded value of which may stay as it is (level 0 admissible everywhere)
      // is held: skip_static then skips it, which saves a whole plane.
      f.pinned_static = hold_frames_ && MayHold(f.input);
      if (f.pinned_static)
        HoldFrame(f.frame);
      else
        ChoosePredictedLevels(plan_.length);
    }
    if (!PredictedFrameFits(f.frame, f.pinned_static)) {
      if (choose) f.frame = f.input;
      plan_.closed = true;
      break;
    }
    ++plan_.length;
  }
  return Status::Ok();
}

FapMask Encoder::CodedMask(const FapFrame& frame) const {
  FapMask mask = frame.mask;
  if (!options_.mirror_pairs) return mask;
  // A right FAP equal to its left twin (same step, so equal reconstructions) is left out: D's
  // left/right copy restores it after each plane (§5.5).
  for (const auto& pair : LeftRightFapPairs()) {
    if (frame.has(pair[0]) && frame.has(pair[1]) && frame.value(pair[0]) == frame.value(pair[1]) &&
        Fap(pair[0]).qp == Fap(pair[1]).qp)
      mask.reset(static_cast<size_t>(pair[1] - 1));
  }
  return mask;
}

bool Encoder::MayHold(const FapFrame& input) const {
  const FapMask& mask = plan_.coded_mask;
  if (mask.test(0) && input.viseme.def) return false;
  if (mask.test(1) && (input.expression.init_face || input.expression.def)) return false;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    if (!mask.test(static_cast<size_t>(fap - 1))) continue;
    const int64_t d = int64_t{input.value(fap)} - plan_.recon.low[static_cast<size_t>(fap)];
    if (d > ErrorBound(fap) || -d > ErrorBound(fap)) return false;
  }
  // High-level values are quantised plainly: held only where that gives a zero difference.
  Reconstruction trial = plan_.recon;
  const std::array<int, kNumHighLevel> high = HighLevelValues(input);
  for (int k = 0; k < kNumHighLevel; ++k) {
    if (!mask.test(k <= kVisemeBlend ? 0 : 1)) continue;
    int symbol = 0;
    if (!HighLevelToSymbol(k, high[static_cast<size_t>(k)], false, plan_.limits.high_level_bound(),
                           options_.fap_quant, trial, symbol)
             .ok() ||
        trial.high[static_cast<size_t>(k)] != plan_.recon.high[static_cast<size_t>(k)])
      return false;
  }
  return true;
}

void Encoder::HoldFrame(FapFrame& frame) const {
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
    if (plan_.coded_mask.test(static_cast<size_t>(fap - 1)))
      frame.values[static_cast<size_t>(fap - 1)] = plan_.recon.low[static_cast<size_t>(fap)];
}

bool Encoder::PredictedFrameFits(const FapFrame& frame, bool held) {
  const int q = options_.fap_quant;
  Reconstruction trial = plan_.recon;
  std::array<int64_t, kNumFaps + 1> levels{};
  const FapMask& mask = plan_.coded_mask;
  auto coded = [&](int fap) { return mask.test(static_cast<size_t>(fap - 1)); };
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    if (!coded(fap)) continue;
    const size_t f = static_cast<size_t>(fap);
    const int64_t level = LevelForStep(frame.value(fap), false, steps_[f], trial.low[f]);
    const int64_t next = ReconForStep(level, false, steps_[f], trial.low[f]);
    if (!plan_.limits.pred(fap).contains(level) || !FitsInt32(next)) return false;
    trial.low[f] = static_cast<int32_t>(next);
    levels[f] = level;
  }
  const std::array<int, kNumHighLevel> high = HighLevelValues(frame);
  for (int k = 0; k < kNumHighLevel; ++k) {
    if (!coded(k <= kVisemeBlend ? 1 : 2)) continue;
    int symbol = 0;
    if (!HighLevelToSymbol(k, high[static_cast<size_t>(k)], false, plan_.limits.high_level_bound(), q, trial, symbol)
             .ok())
      return false;
  }
  plan_.recon = trial;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    if (!coded(fap)) continue;
    plan_.pred_min[static_cast<size_t>(fap)] = std::min(plan_.pred_min[static_cast<size_t>(fap)], levels[static_cast<size_t>(fap)]);
    plan_.pred_max[static_cast<size_t>(fap)] = std::max(plan_.pred_max[static_cast<size_t>(fap)], levels[static_cast<size_t>(fap)]);
    // A held frame is skipped, so the adaptive models never see its levels.
    if (choosing_levels() && !held) plan_.level_counts.Count(fap, levels[static_cast<size_t>(fap)]);
  }
  return true;
}

// Level choice (error-bounded mode, and half-step ties in plain mode): replace each coded
// low-level value by the reconstruction of the chosen level. The plain quantiser maps that
// value back to exactly the chosen level (a multiple of the step quantises to itself), so the
// planner's tight ranges and the plane writer code the choice as made here.
void Encoder::ChooseIntraLevels(size_t index) {
  FapFrame& frame = pending_[index].frame;
  const FapFrame* next = index + 1 < pending_.size() ? &pending_[index + 1].input : nullptr;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    if (!plan_.coded_mask.test(static_cast<size_t>(fap - 1))) continue;
    const int64_t step = steps_[static_cast<size_t>(fap)];
    std::optional<int64_t> next_value;
    if (next && next->has(fap)) next_value = next->value(fap);
    const int64_t level =
        ChooseIntraLevel(frame.value(fap), step, ErrorBound(fap), plan_.limits.intra(fap), next_value);
    const int64_t value = Dequantise(level, step);
    if (FitsInt32(value)) frame.values[static_cast<size_t>(fap - 1)] = static_cast<int32_t>(value);
  }
}

void Encoder::ChoosePredictedLevels(size_t index) {
  FapFrame& frame = pending_[index].frame;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    if (!plan_.coded_mask.test(static_cast<size_t>(fap - 1))) continue;
    const int64_t step = steps_[static_cast<size_t>(fap)];
    const int64_t base = plan_.recon.low[static_cast<size_t>(fap)];
    const int64_t level = ChoosePredictedLevel(fap, frame.value(fap), base, step, ErrorBound(fap),
                                               plan_.limits.pred(fap), plan_.level_counts);
    const int64_t value = base + Dequantise(level, step);
    if (FitsInt32(value)) frame.values[static_cast<size_t>(fap - 1)] = static_cast<int32_t>(value);
  }
}

// Once a period is planned with levels chosen frame by frame (greedy under the adaptive
// model), try whole-period rules for each FAP as well (RuleLevels: nearest, toward zero, hold
// the previous level, the commonest nearest level), each with the ranges it would get, and
// keep the cheapest sequence. A FAP's levels touch only its own model, range and
// reconstruction, so FAPs mix freely. Ties keep the nearest levels, then the greedy ones.
void Encoder::KeepCheapestLevelsPerFap() {
  const size_t length = plan_.length;
  const FapMask& mask = plan_.coded_mask;
  constexpr std::array kRules = {LevelRule::kNearest, LevelRule::kTowardZero, LevelRule::kHoldPrevious,
                                 LevelRule::kCommonest};
  using Levels = std::vector<int64_t>;
  std::array<Levels, kNumFaps + 1> greedy;  // [FAP]: intra level, then P levels
  std::array<std::array<std::optional<Levels>, kRules.size()>, kNumFaps + 1> by_rule;
  std::vector<int> faps;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    if (!mask.test(static_cast<size_t>(fap - 1))) continue;
    const size_t n = static_cast<size_t>(fap);
    const int64_t step = steps_[n];
    std::vector<int64_t> inputs(length);
    int32_t recon = 0;  // coded values fit int32, and so do their reconstructions
    for (size_t i = 0; i < length; ++i) {
      inputs[i] = pending_[i].input.value(fap);
      const int64_t level = LevelForStep(pending_[i].frame.value(fap), i == 0, step, recon);
      recon = static_cast<int32_t>(ReconForStep(level, i == 0, step, recon));
      greedy[n].push_back(level);
    }
    for (size_t r = 0; r < kRules.size(); ++r) {
      by_rule[n][r] = RuleLevels(kRules[r], inputs, step, ErrorBound(fap), plan_.limits.intra(fap),
                                 plan_.limits.pred(fap));
      if (by_rule[n][r] == greedy[n]) by_rule[n][r].reset();  // nothing to gain
      // A rule may not move a held frame: it would cost the plane that skipping it saves.
      for (size_t i = 1; i < length && by_rule[n][r]; ++i)
        if (pending_[i].pinned_static && (*by_rule[n][r])[i] != 0) by_rule[n][r].reset();
    }
    faps.push_back(fap);
  }
  // The ranges the decoder would hold under each choice (§5.4): one header per rule, every
  // FAP the rule reaches taking the rule's levels (range codes are per FAP).
  auto ranges_for = [&](const PeriodPlan& plan) {
    RangeState ranges = state_.ranges;
    ranges.BeginIntraPlane(options_.fap_quant);
    ranges.ApplyMinMax(ChooseIntraHeader(plan, mask).minmax, mask, options_.fap_quant);
    return ranges;
  };
  std::vector<size_t> coded_p;  // the P frames that will be coded (held ones are skipped)
  for (size_t i = 1; i < length; ++i)
    if (!pending_[i].pinned_static) coded_p.push_back(i);
  auto code_length = [&coded_p](const RangeState& ranges, int fap, const Levels& levels) {
    Levels p;
    p.reserve(coded_p.size());
    for (const size_t i : coded_p) p.push_back(levels[i]);
    return PeriodCodeLength(ranges.intra(fap), levels[0], ranges.pred(fap), p);
  };
  const RangeState greedy_ranges = ranges_for(plan_);
  std::array<double, kNumFaps + 1> best_bits{};
  std::array<int, kNumFaps + 1> best_rule{};  // index into kRules, -1 = greedy
  for (const int fap : faps) {
    best_bits[static_cast<size_t>(fap)] = code_length(greedy_ranges, fap, greedy[static_cast<size_t>(fap)]);
    best_rule[static_cast<size_t>(fap)] = -1;
  }
  for (size_t r = 0; r < kRules.size(); ++r) {
    PeriodPlan rule_plan = plan_;
    bool any = false;
    for (const int fap : faps) {
      const size_t n = static_cast<size_t>(fap);
      if (!by_rule[n][r]) continue;
      const Levels& levels = *by_rule[n][r];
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
    const RangeState rule_ranges = ranges_for(rule_plan);
    for (const int fap : faps) {
      const size_t n = static_cast<size_t>(fap);
      if (!by_rule[n][r]) continue;
      const double bits = code_length(rule_ranges, fap, *by_rule[n][r]);
      // The nearest rule (r = 0) wins ties; a later rule must be strictly cheaper.
      if (r == 0 ? bits <= best_bits[n] : bits < best_bits[n]) {
        best_bits[n] = bits;
        best_rule[n] = static_cast<int>(r);
      }
    }
  }
  std::vector<FapFrame> kept(length);
  bool changed = false;
  for (size_t i = 0; i < length; ++i) kept[i] = pending_[i].frame;
  for (const int fap : faps) {
    const size_t n = static_cast<size_t>(fap);
    if (best_rule[n] < 0) continue;
    changed = true;
    // Code the values the levels reconstruct to: the plain quantiser maps each back to its level.
    const Levels& levels = *by_rule[n][static_cast<size_t>(best_rule[n])];
    int32_t recon = 0;  // RuleLevels keeps every reconstruction within int32
    for (size_t i = 0; i < length; ++i) {
      recon = static_cast<int32_t>(ReconForStep(levels[i], i == 0, steps_[n], recon));
      pending_[i].frame.values[static_cast<size_t>(fap - 1)] = recon;
    }
  }
  if (!changed) return;
  // Plan the period again over the mixed values: every FAP fits its own choice's ranges.
  PeriodPlan planned = plan_;
  plan_ = PeriodPlan{};
  plan_.max_length = length;
  replanning_ = true;
  const Status replanned = ExtendPlan(/*flush_all=*/true);
  replanning_ = false;
  if (replanned.ok() && plan_.length == length) {
    plan_.closed = planned.closed;
    return;
  }
  plan_ = std::move(planned);  // cannot happen; keep the frame-by-frame choice rather than fail
  for (size_t i = 0; i < length; ++i) pending_[i].frame = kept[i];
}

IntraFaceHeader Encoder::ChooseIntraHeader(const PeriodPlan& plan, const FapMask& mask) const {
  IntraFaceHeader face;
  face.fap_quant = options_.fap_quant;
  face.mask = mask;
  face.mask_type = ChooseMaskTypes(mask, options_.partial_mask_type, options_.explicit_full_groups);
  if (options_.ranges == RangeChoice::kDefaults) return face;  // no sets: D's defaults
  face.minmax.present = {true, true, true, true};  // interop rule (§5.4): all four, every masked FAP
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    if (!mask.test(static_cast<size_t>(fap - 1))) continue;
    const size_t f = static_cast<size_t>(fap);
    auto code = [&](int64_t magnitude) {
      return static_cast<uint8_t>(options_.ranges == RangeChoice::kFull
                                      ? kMaxRangeCode
                                      : SmallestRangeCode(std::max<int64_t>(0, magnitude), options_.fap_quant));
    };
    face.minmax.codes[kIntraMax][f] = code(plan.intra_level[f]);
    face.minmax.codes[kIntraMin][f] = code(-plan.intra_level[f]);
    face.minmax.codes[kPredMax][f] = code(plan.pred_max[f]);
    face.minmax.codes[kPredMin][f] = code(-plan.pred_min[f]);
  }
  return face;
}

// ---------------------------------------------------------------------------------------
// Writing planes

// With skip_static the period is written the cheapest of several ways, each measured by a dry
// run of the plane writer from the same state and position: the plan as made, skipping the
// frames it leaves static; the same plan with every frame coded (so skipping never costs
// bits); where levels are chosen, the period planned again holding every frame that may keep
// its values (level 0 admissible everywhere), which the skip then removes; and with
// --max-error, both plans again as the plain quantiser makes them (so the error-bounded mode,
// whose freedom the holds spend differently, never costs more than the plain one).
Status Encoder::EncodePeriod(bool last_of_stream) {
  if (!options_.skip_static) return WritePeriod(last_of_stream, /*skip=*/false, nullptr);
  const size_t length = plan_.length;
  struct Candidate {
    PeriodPlan plan;
    std::vector<FapFrame> frames;
    std::vector<bool> held;
    bool skip = true;
    uint64_t bits = UINT64_MAX;
  };
  auto snapshot = [&](bool skip) {
    Candidate c{plan_, {}, {}, skip};
    for (size_t i = 0; i < length; ++i) {
      c.frames.push_back(pending_[i].frame);
      c.held.push_back(pending_[i].pinned_static);
    }
    const CodingState saved = state_;
    uint64_t bits = 0;
    if (WritePeriod(last_of_stream, skip, &bits).ok()) c.bits = bits;
    state_ = saved;
    return c;
  };
  auto install = [&](const Candidate& c) {
    plan_ = c.plan;
    for (size_t i = 0; i < length; ++i) {
      pending_[i].frame = c.frames[i];
      pending_[i].pinned_static = c.held[i];
    }
  };
  std::vector<Candidate> candidates;
  candidates.push_back(snapshot(true));
  candidates.push_back(snapshot(false));
  auto replan = [&](bool hold, bool plain) {
    const PeriodPlan planned = plan_;
    plan_ = PeriodPlan{};
    plan_.max_length = length;
    hold_frames_ = hold;
    plain_plan_ = plain;
    const Status replanned = ExtendPlan(/*flush_all=*/true);
    // Holding nothing, the plan is the one already measured (its decisions are the same).
    const bool any_held = std::any_of(pending_.begin(), pending_.begin() + static_cast<ptrdiff_t>(plan_.length),
                                      [](const PendingFrame& f) { return f.pinned_static; });
    if (replanned.ok() && plan_.length == length && (any_held || plain)) {
      KeepCheapestLevelsPerFap();
      plan_.closed = planned.closed;
      if (plan_.length == length) candidates.push_back(snapshot(true));
    }
    hold_frames_ = plain_plan_ = false;
  };
  if (choosing_levels() && length > 1) {
    replan(/*hold=*/true, /*plain=*/false);
    if (options_.max_error > 0) {
      replan(false, true);
      replan(true, true);
    }
  }
  const Candidate* best = &candidates[0];
  for (const Candidate& c : candidates)
    if (c.bits < best->bits) best = &c;  // ties keep the earlier: the plan as made, skipping
  install(*best);
  return WritePeriod(last_of_stream, best->skip, nullptr);
}

Status Encoder::WritePeriod(bool last_of_stream, bool skip_static, uint64_t* dry_run_bits) {
  const size_t length = plan_.length;
  const IntraFaceHeader face = ChooseIntraHeader(plan_, plan_.coded_mask);
  std::vector<SegmentEnd> ends;
  PlaneSymbols symbols;
  uint64_t position = out_.position();  // where the next plane starts (simulated in a dry run)
  for (size_t i = 0; i < length;) {
    const PendingFrame& f = pending_[i];
    const bool intra = i == 0;
    FBA_RETURN_IF_ERROR(PreparePlane(f, intra ? &face : nullptr, symbols));
    // Frames after it that would leave every coded value as it leaves them are not coded: its
    // skip_frames skips them (D's semantics, the skipped frames follow the plane) and the
    // decoder holds its values through them, exactly what coding them would give.
    int64_t skip = f.extras.frames_to_skip;
    size_t next = i + 1;
    while (skip_static && next < length && PredictedFrameIsStatic(pending_[next].frame, state_) &&
           skip + 1 + pending_[next].extras.frames_to_skip <= kMaxFramesToSkip)
      skip += 1 + pending_[next++].extras.frames_to_skip;
    // The plane just before a start code (or before the end code) must reach past D's peek
    // window; otherwise D's peek at its start finds that code and skips it.
    const bool guard = !intra && next == length && (last_of_stream || options_.plane_start_codes);
    CodingState saved;
    if (guard) saved = state_;
    BitWriter plane;
    ends.clear();
    FBA_RETURN_IF_ERROR(WritePlane(intra ? &face : nullptr, symbols, skip, /*empty_skip=*/false, plane, ends));
    const bool padded = guard && PeekWindow(position) == PeekWindow(position + plane.position());
    if (padded) {
      // Such a plane has at most 7 bits, so no skip_frames yet: skip_frames with one chunk of
      // 0 frames (5 bits, no change of timing) carries it past the window (11 bits or more).
      state_ = std::move(saved);
      plane = BitWriter{};
      ends.clear();
      FBA_RETURN_IF_ERROR(WritePlane(nullptr, symbols, skip, /*empty_skip=*/true, plane, ends));
    }
    if (dry_run_bits) {
      position += plane.position();
    } else {
      padded_planes_ += padded;
      AppendPlane(plane, ends, f, intra, intra && options_.plane_start_codes, skip);
      skipped_static_ += static_cast<int64_t>(next - i - 1);
      position = out_.position();
    }
    i = next;
  }
  if (dry_run_bits) {
    *dry_run_bits = position - out_.position();
    return Status::Ok();
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<ptrdiff_t>(length));
  plan_ = PeriodPlan{};
  return Status::Ok();
}

Status Encoder::PreparePlane(const PendingFrame& f, const IntraFaceHeader* face, PlaneSymbols& symbols) {
  if (face) state_.ApplyIntraHeader(*face);
  return FrameToSymbols(f.frame, face != nullptr, state_, symbols, FrameLabel(f));
}

Status Encoder::WritePlane(const IntraFaceHeader* face, PlaneSymbols& symbols,
                           int64_t frames_to_skip, bool empty_skip, BitWriter& plane, std::vector<SegmentEnd>& ends) {
  const bool intra = face != nullptr;
  PlaneHeader h;
  h.is_intra = intra;
  h.object_mask = kObjectMaskFaps;
  h.temporal.skip_frames = frames_to_skip > 0 || empty_skip;
  h.temporal.frames_to_skip = frames_to_skip;
  const int64_t frame_index = next_frame_index_;
  if (intra) {
    // Random-access points (plane start codes) and the first plane carry the frame rate; an
    // intra plane forced mid-stream (mask change, range) keeps the rate D already has.
    const bool access_point = first_plane_ || options_.plane_start_codes;
    if (options_.send_frame_rate && access_point) FBA_RETURN_IF_ERROR(SetFrameRate(options_.fps, h.temporal));
    const double t = options_.start_time_seconds + static_cast<double>(frame_index) / options_.fps;
    const double whole = std::round(t);
    // Time codes only where they tell a decoder something: at access points whose time is a
    // whole second, and at a first plane that does not start at 00:00:00.
    const bool on_second = std::fabs(t - whole) < 1e-6;
    const bool wanted = first_plane_ ? t >= 1.0 - 1e-6 || options_.plane_start_codes : access_point && on_second;
    if (options_.send_time_codes && wanted && whole >= 0 && whole < 32.0 * 3600.0) {
      const int64_t secs = first_plane_ ? static_cast<int64_t>(std::floor(t + 1e-6)) : static_cast<int64_t>(whole);
      h.temporal.has_time_code = true;
      h.temporal.time_code_hours = static_cast<int>(secs / 3600);
      h.temporal.time_code_minutes = static_cast<int>(secs / 60 % 60);
      h.temporal.time_code_seconds = static_cast<int>(secs % 60);
    }
    h.face = *face;
  }
  WriteVisitor fixed(plane);
  FBA_RETURN_IF_ERROR(VisitPlaneHeader(fixed, h));
  AcWriteVisitor coded(plane, &ends);
  return VisitPlaneData(coded, state_.mask, state_.active_low, intra, state_.models, symbols);
}

bool Encoder::MayPoseAsStartCode(const BitWriter& plane, uint64_t at) const {
  const uint64_t window = PeekWindow(at) - at;  // offset of D's peek inside this plane
  if (plane.position() <= window) return false;  // the window lies past this plane: checked with the next
  const uint64_t known = std::min<uint64_t>(32, plane.position() - window);
  // What follows a plane puts a 1 within its first 3 bits (a plane starts is_intra, then the
  // object mask 01; stuffing of 2+ bits is 01..1 or, when aligned, 0x7F) or, after a 1-bit
  // stuffing, 23 zeros of a start or end code. Every code has its first 1 at bit 23, so the
  // peek can only match if this plane supplies at least 21 of its bits.
  if (known < kSafePeekBits) return false;
  uint32_t bits = 0;
  for (uint64_t i = 0; i < known; ++i) bits = (bits << 1) | plane.BitAt(window + i);
  for (const uint32_t code : {kEndCode, kPlaneStartCode, kOldPlaneStartCode})
    if ((code >> (32 - known)) == bits) return true;
  return false;
}

void Encoder::AppendPlane(const BitWriter& plane, std::vector<SegmentEnd>& ends, const PendingFrame& f, bool intra,
                          bool want_start_code, int64_t frames_to_skip) {
  const uint64_t at = out_.position();
  bool start_code = want_start_code;
  if (!start_code && MayPoseAsStartCode(plane, at)) {
    start_code = true;
    ++emulation_start_codes_;
  }
  // A start code right behind a plane that ends inside its own peek window would be seen from
  // that plane's start, and D would skip the plane.
  if (start_code && !first_plane_ && !last_plane_had_start_code_ && PeekWindow(last_plane_start_) == PeekWindow(at)) {
    start_code = false;
    warnings_.push_back(FrameLabel(f) + ": plane start code omitted: the previous plane is shorter than D's peek window");
  }
  if (start_code) {
    out_.StuffToByteBoundary();
    out_.PutBits(kPlaneStartCode, 32);
  }
  const uint64_t body = out_.position();
  out_.Append(plane);
  for (const SegmentEnd& e : ends) open_checks_.push_back({body + e.bit, e.trailing_zeros});
  EncodedPlane info;
  info.frame = f.number;
  info.frame_index = next_frame_index_;
  info.intra = intra;
  info.start_code = start_code;
  info.bit_offset = at;
  info.bits = out_.position() - at;
  info.frames_skipped = frames_to_skip;
  planes_.push_back(info);
  next_frame_index_ = info.frame_index + 1 + frames_to_skip;
  last_plane_start_ = at;
  last_plane_had_start_code_ = start_code;
  first_plane_ = false;
  CheckReadAhead(false);
}

void Encoder::CheckReadAhead(bool final) {
  const uint64_t end = out_.position();
  size_t kept = 0;
  for (const SegmentEnd& c : open_checks_) {
    if (!final && c.bit + kDecoderRewindBits > end) {
      open_checks_[kept++] = c;
      continue;
    }
    // §6.5 exact test: D's zero counter continues from the segment's trailing zeros into the
    // 14 raw bits that follow; reaching 22 before one of them is the read-ahead case.
    int run = c.trailing_zeros;
    bool hit = false;
    for (uint64_t i = 0; i < kDecoderRewindBits && c.bit + i < end; ++i) {
      if (run == kStuffingZeroRun) {
        hit = true;
        break;
      }
      run = out_.BitAt(c.bit + i) ? 0 : run + 1;
    }
    if (hit) {
      ++read_ahead_cases_;
      warnings_.push_back(options_.source_name + ": bit " + std::to_string(c.bit) + ": arithmetic segment ends with " +
                          std::to_string(c.trailing_zeros) +
                          " zeros and D's read-ahead reaches 22 zeros (fba-bitstream.md §6.5); the reference decoder "
                          "misreads this stream, this toolkit's decoder reads it as meant");
    }
  }
  open_checks_.resize(kept);
}

Result<EncodedStream> EncodeTrack(const FapTrack& track, EncoderOptions options, bool use_track_fps) {
  if (use_track_fps && track.fps > 0) options.fps = track.fps;
  FBA_ASSIGN_OR_RETURN(Encoder enc, Encoder::Create(options));
  for (const FapFrame& frame : track.frames) FBA_RETURN_IF_ERROR(enc.AddFrame(frame));
  FBA_RETURN_IF_ERROR(enc.Finish());
  EncodedStream out;
  out.bytes = enc.TakeBytes();
  out.planes = enc.planes();
  out.warnings = enc.warnings();
  return out;
}

}  // namespace fba::codec
