// The encoder's front half: options, frames in, and the planning of each intra period for the
// face and the body part (channel_plan.h). Writing the planned periods is encoder_output.cpp.
#include "codec/encoder.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace fba::codec {

Result<Encoder> Encoder::Create(const EncoderOptions& options) {
  const int mask = options.object_mask;
  if (mask != kObjectMaskFaps && mask != kObjectMaskBaps && mask != kObjectMaskFaceAndBody)
    return InvalidArgument("object mask " + std::to_string(mask) + " must be 1 (face), 2 (body) or 3 (both)");
  if (options.fap_quant < 0 || options.fap_quant > kMaxFapQuant)
    return InvalidArgument("fap_quant " + std::to_string(options.fap_quant) + " is outside 0..31");
  if (options.bap_quant < 0 || options.bap_quant > kMaxBapQuant)
    return InvalidArgument("bap_quant " + std::to_string(options.bap_quant) + " is outside 0..31");
  if (options.max_error < 0 || options.max_error > kMaxErrorBound)
    return InvalidArgument("max error " + std::to_string(options.max_error) + " is outside 0.." +
                           std::to_string(kMaxErrorBound));
  if (options.intra_period < 1)
    return InvalidArgument("intra period " + std::to_string(options.intra_period) + " must be at least 1 frame");
  if (options.partial_mask_type != kGroupMask && options.partial_mask_type != kGroupMaskInterpolate)
    return InvalidArgument("partial mask type must be 1 or 2");
  if ((mask & kObjectMaskBaps) && options.ranges == RangeChoice::kDefaults)
    return InvalidArgument("--ranges defaults applies to faces only: the reference decoder has no default BAP ranges "
                           "(fba-bap.md §2.4), so body planes always send their min/max codes");
  TemporalHeader probe;
  if (!(options.fps > 0)) return InvalidArgument("frame rate " + std::to_string(options.fps) + " must be positive");
  if (options.send_frame_rate) FBA_RETURN_IF_ERROR(SetFrameRate(options.fps, probe));
  Encoder enc(options);
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
    enc.steps_[static_cast<size_t>(fap)] = FapStep(fap, options.fap_quant);
  for (int bap = 1; bap <= kNumBaps; ++bap)
    enc.body_steps_[static_cast<size_t>(bap)] = BapStep(bap, options.bap_quant, options.bqp_table);
  if (mask == kObjectMaskBaps && options.send_frame_rate && std::lround(options.fps) != options.fps)
    enc.warnings_.push_back(options.source_name + ": the frame rate " + std::to_string(options.fps) +
                            " is sent as " + std::to_string(std::clamp(std::lround(options.fps), 1L, 255L)) +
                            ": the reference decoder reads a body-only plane's frame rate without its fraction "
                            "(fba-bap.md §1.2)");
  enc.out_.PutBits(kObjectStartCode, 32);
  return enc;
}

std::string Encoder::FrameLabel(const PendingFrame& f) const {
  return options_.source_name + ": frame " + std::to_string(f.number);
}

Status Encoder::AddFrame(const FapFrame& frame, const FrameExtras& extras) {
  if (options_.object_mask != kObjectMaskFaps)
    return InvalidArgument("encoder: AddFrame takes face frames; this stream is object mask " +
                           std::to_string(options_.object_mask) + " (AddBodyFrame, AddFrames)");
  return AddPending(&frame, nullptr, extras);
}

Status Encoder::AddBodyFrame(const BapFrame& body, const FrameExtras& extras) {
  if (options_.object_mask != kObjectMaskBaps)
    return InvalidArgument("encoder: AddBodyFrame takes body frames; this stream is object mask " +
                           std::to_string(options_.object_mask) + " (AddFrame, AddFrames)");
  return AddPending(nullptr, &body, extras);
}

Status Encoder::AddFrames(const FapFrame& face, const BapFrame& body, const FrameExtras& extras) {
  if (options_.object_mask != kObjectMaskFaceAndBody)
    return InvalidArgument("encoder: AddFrames takes face + body frames; this stream is object mask " +
                           std::to_string(options_.object_mask) + " (AddFrame, AddBodyFrame)");
  return AddPending(&face, &body, extras);
}

Status Encoder::AddPending(const FapFrame* face, const BapFrame* body, const FrameExtras& extras) {
  if (finished_) return InvalidArgument("encoder: frame added after Finish()");
  if (extras.frames_to_skip < 0 || extras.frames_to_skip > kMaxFramesToSkip)
    return InvalidArgument("encoder: frames_to_skip " + std::to_string(extras.frames_to_skip) + " is out of range");
  PendingFrame f;
  if (face) f.frame = f.input = *face;
  if (body) f.body = f.body_input = *body;
  f.extras = extras;
  f.number = frames_added_++;
  pending_.push_back(std::move(f));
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
    if (choosing_levels()) KeepCheapestLevels();
    bool rewritten = false;
    FBA_RETURN_IF_ERROR(EncodePeriod(/*last_of_stream=*/!known_follow, rewritten));
    if (rewritten) plan_ = PeriodPlan{};  // a P plane became intra: plan again from the period's start
  }
}

Status Encoder::ExtendPlan(bool flush_all) {
  while (plan_.length < pending_.size() && !plan_.closed) {
    PendingFrame& f = pending_[plan_.length];
    const bool choose_face = has_face() && choosing_face_levels() && !replanning_;
    const bool choose_body = has_body() && choosing_body_levels() && !replanning_;
    // A frame planned again (a new period, a guard intra) starts afresh.
    if (choose_face) f.frame = f.input;
    if (choose_body) f.body = f.body_input;
    if (choose_face || choose_body) f.pinned_static = false;
    if (plan_.length == 0) {
      // The level choice's intra levels look one frame ahead.
      if ((choose_face || choose_body) && pending_.size() < 2 && !flush_all) return Status::Ok();
      if (has_face()) FBA_RETURN_IF_ERROR(PlanFaceIntra(f, choose_face));
      if (has_body()) FBA_RETURN_IF_ERROR(PlanBodyIntra(f, choose_body));
      plan_.length = 1;
      continue;
    }
    const PendingFrame& first = pending_[0];
    const bool face_changed =
        has_face() && (f.frame.mask != first.frame.mask || CodedMask(f.input) != plan_.face.coded);
    const bool body_changed = has_body() && f.body.mask != first.body.mask;
    if (plan_.length >= std::min(plan_.max_length, static_cast<size_t>(options_.intra_period)) || face_changed ||
        body_changed || f.extras.force_intra) {
      plan_.closed = true;
      break;
    }
    // A frame every coded value of which may stay as it is (level 0 admissible everywhere) is
    // held: skip_static then skips it, which saves a whole plane.
    if (choose_face || choose_body) {
      f.pinned_static = hold_frames_ && MayHold(f);
      if (f.pinned_static) HoldFrame(f);
    }
    if (!PredictedFrameFits(f, choose_face && !f.pinned_static, choose_body && !f.pinned_static)) {
      if (choose_face) f.frame = f.input;
      if (choose_body) f.body = f.body_input;
      plan_.closed = true;
      break;
    }
    ++plan_.length;
  }
  return Status::Ok();
}

Status Encoder::PlanFaceIntra(PendingFrame& f, bool choose) {
  const int q = options_.fap_quant;
  ChannelPlan<kNumFaps + 1>& plan = plan_.face;
  plan.coded = CodedMask(f.input);
  // The limits a value must fit: code 31 when the encoder sends the sets, D's defaults (as D
  // will hold them at this plane) when it does not.
  plan_.face_limits = state_.ranges;
  plan_.face_limits.BeginIntraPlane(q);
  if (options_.ranges != RangeChoice::kDefaults) plan_.face_limits.ApplyMinMax(MinMaxSets::Widest(), plan.coded, q);
  if (choose) {
    const FapFrame* next = pending_.size() > 1 ? &pending_[1].input : nullptr;
    ChooseIntraLevels(plan, f.frame, next, steps_, [this](int fap) { return ErrorBound(fap); }, plan_.face_limits);
  }
  plan_.face_recon = state_.recon;
  CodingState probe;
  probe.ranges = plan_.face_limits;
  probe.mask = plan.coded;
  probe.fap_quant = q;
  probe.step = steps_;
  probe.low.Build(probe.mask, LowLevelFapOrder(), probe.ranges, probe.step);
  probe.recon = plan_.face_recon;
  PlaneSymbols symbols;
  if (Status st = FrameToSymbols(f.frame, true, probe, symbols, FrameLabel(f)); !st.ok())
    return Status(st.code(), st.message() + " (no 5-bit range code reaches it at fap_quant " + std::to_string(q) + ")");
  RecordIntraLevels(plan, f.frame, steps_);
  plan_.face_recon = probe.recon;
  return Status::Ok();
}

Status Encoder::PlanBodyIntra(PendingFrame& f, bool choose) {
  const int q = options_.bap_quant;
  ChannelPlan<kNumBaps + 1>& plan = plan_.body;
  plan.coded = f.body.mask;
  // Ranges persist in D: the limits are the state's with code 31 for the masked BAPs.
  plan_.body_limits = body_state_.ranges;
  plan_.body_limits.ApplyCodes(BapMinMaxSets::Widest(), plan.coded, BapRangeScaler(q));
  if (choose) {
    const BapFrame* next = pending_.size() > 1 ? &pending_[1].body_input : nullptr;
    ChooseIntraLevels(plan, f.body, next, body_steps_, [this](int bap) { return BodyErrorBound(bap); },
                      plan_.body_limits);
  }
  BodyCodingState probe(options_.bqp_table);
  probe.ranges = plan_.body_limits;
  probe.mask = plan.coded;
  probe.bap_quant = q;
  probe.step = body_steps_;
  probe.tables.Build(probe.mask, BapCodingOrder(), probe.ranges, probe.step);
  probe.recon = body_state_.recon;
  BodySymbols symbols;
  if (Status st = BodyFrameToSymbols(f.body, true, probe, symbols, FrameLabel(f)); !st.ok())
    return Status(st.code(), st.message() + " (no 5-bit range code reaches it at bap_quant " + std::to_string(q) +
                                 " with the " + std::string(BqpTableName(options_.bqp_table)) + " BQP table)");
  RecordIntraLevels(plan, f.body, body_steps_);
  plan_.body_recon = probe.recon;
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

// Chooses the frame's P levels (when choosing) and tests whether both parts fit the period;
// only a frame that fits in both joins it.
bool Encoder::PredictedFrameFits(PendingFrame& f, bool choose_face, bool choose_body) {
  Reconstruction face_trial = plan_.face_recon;
  std::array<int64_t, kNumFaps + 1> face_levels{};
  if (has_face()) {
    if (choose_face)
      ChoosePredictedLevels(plan_.face, f.frame, steps_, [this](int fap) { return ErrorBound(fap); },
                            plan_.face_recon.low, plan_.face_limits);
    if (!TryPredictedLevels(plan_.face, f.frame, steps_, plan_.face_limits, face_trial.low, face_levels)) return false;
    const std::array<int, kNumHighLevel> high = HighLevelValues(f.frame);
    for (int k = 0; k < kNumHighLevel; ++k) {
      if (!plan_.face.coded.test(k <= kVisemeBlend ? 0 : 1)) continue;
      int symbol = 0;
      if (!HighLevelToSymbol(k, high[static_cast<size_t>(k)], false, plan_.face_limits.high_level_bound(),
                             options_.fap_quant, face_trial, symbol)
               .ok())
        return false;
    }
  }
  std::array<int32_t, kNumBaps + 1> body_trial = plan_.body_recon;
  std::array<int64_t, kNumBaps + 1> body_levels{};
  if (has_body()) {
    if (choose_body)
      ChoosePredictedLevels(plan_.body, f.body, body_steps_, [this](int bap) { return BodyErrorBound(bap); },
                            plan_.body_recon, plan_.body_limits);
    if (!TryPredictedLevels(plan_.body, f.body, body_steps_, plan_.body_limits, body_trial, body_levels)) return false;
  }
  // A held frame is skipped, so the adaptive models never see its levels.
  if (has_face()) {
    plan_.face_recon = face_trial;
    CommitPredictedLevels(plan_.face, face_levels, choosing_face_levels() && !f.pinned_static);
  }
  if (has_body()) {
    plan_.body_recon = body_trial;
    CommitPredictedLevels(plan_.body, body_levels, choosing_body_levels() && !f.pinned_static);
  }
  return true;
}

bool Encoder::MayHold(const PendingFrame& f) const {
  if (has_face()) {
    const FapMask& mask = plan_.face.coded;
    const FapFrame& input = f.input;
    if (mask.test(0) && input.viseme.def) return false;
    if (mask.test(1) && (input.expression.init_face || input.expression.def)) return false;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!mask.test(static_cast<size_t>(fap - 1))) continue;
      const int64_t d = int64_t{input.value(fap)} - plan_.face_recon.low[static_cast<size_t>(fap)];
      if (d > ErrorBound(fap) || -d > ErrorBound(fap)) return false;
    }
    // High-level values are quantised plainly: held only where that gives a zero difference.
    Reconstruction trial = plan_.face_recon;
    const std::array<int, kNumHighLevel> high = HighLevelValues(input);
    for (int k = 0; k < kNumHighLevel; ++k) {
      if (!mask.test(k <= kVisemeBlend ? 0 : 1)) continue;
      int symbol = 0;
      if (!HighLevelToSymbol(k, high[static_cast<size_t>(k)], false, plan_.face_limits.high_level_bound(),
                             options_.fap_quant, trial, symbol)
               .ok() ||
          trial.high[static_cast<size_t>(k)] != plan_.face_recon.high[static_cast<size_t>(k)])
        return false;
    }
  }
  if (has_body()) {
    bool holds = true;
    plan_.body.ForEachCoded([&](int bap) {
      const int64_t d = int64_t{f.body_input.value(bap)} - plan_.body_recon[static_cast<size_t>(bap)];
      if (d > BodyErrorBound(bap) || -d > BodyErrorBound(bap)) holds = false;
    });
    if (!holds) return false;
  }
  return true;
}

void Encoder::HoldFrame(PendingFrame& f) const {
  if (has_face())
    plan_.face.ForEachCoded([&](int fap) { ValueAt(f.frame, fap) = plan_.face_recon.low[static_cast<size_t>(fap)]; });
  if (has_body())
    plan_.body.ForEachCoded([&](int bap) { ValueAt(f.body, bap) = plan_.body_recon[static_cast<size_t>(bap)]; });
}

// Whole-period level rules per FAP and per BAP (KeepCheapestLevels of channel_plan.h); when a
// choice changes, the period is planned again over the chosen values, so every slot fits its
// own choice's ranges.
bool Encoder::KeepCheapestLevels() {
  const size_t length = plan_.length;
  std::vector<PendingFrame> kept(pending_.begin(), pending_.begin() + static_cast<ptrdiff_t>(length));
  std::vector<bool> held(length);
  for (size_t i = 0; i < length; ++i) held[i] = pending_[i].pinned_static;
  bool changed = false;
  if (has_face() && choosing_face_levels()) {
    const int q = options_.fap_quant;
    auto ranges_for = [&](const ChannelPlan<kNumFaps + 1>& plan) {
      RangeState ranges = state_.ranges;
      ranges.BeginIntraPlane(q);
      ranges.ApplyMinMax(ChooseIntraHeader(plan).minmax, plan.coded, q);
      return ranges;
    };
    changed |= fba::codec::KeepCheapestLevels(
        plan_.face, length, [&](size_t i, int fap) { return int64_t{pending_[i].input.value(fap)}; },
        [&](size_t i, int fap) -> int32_t& { return ValueAt(pending_[i].frame, fap); }, steps_,
        [this](int fap) { return ErrorBound(fap); }, plan_.face_limits, ranges_for, held);
  }
  if (has_body() && choosing_body_levels()) {
    auto ranges_for = [&](const ChannelPlan<kNumBaps + 1>& plan) {
      BodyRanges ranges = body_state_.ranges;
      ranges.ApplyCodes(ChooseBodyHeader(plan).minmax, plan.coded, BapRangeScaler(options_.bap_quant));
      return ranges;
    };
    changed |= fba::codec::KeepCheapestLevels(
        plan_.body, length, [&](size_t i, int bap) { return int64_t{pending_[i].body_input.value(bap)}; },
        [&](size_t i, int bap) -> int32_t& { return ValueAt(pending_[i].body, bap); }, body_steps_,
        [this](int bap) { return BodyErrorBound(bap); }, plan_.body_limits, ranges_for, held);
  }
  if (!changed) return false;
  // Plan the period again over the mixed values: every slot fits its own choice's ranges.
  PeriodPlan planned = plan_;
  plan_ = PeriodPlan{};
  plan_.max_length = length;
  replanning_ = true;
  const Status replanned = ExtendPlan(/*flush_all=*/true);
  replanning_ = false;
  if (replanned.ok() && plan_.length == length) {
    plan_.closed = planned.closed;
    return true;
  }
  plan_ = std::move(planned);  // cannot happen; keep the frame-by-frame choice rather than fail
  std::copy(kept.begin(), kept.end(), pending_.begin());
  return false;
}

IntraFaceHeader Encoder::ChooseIntraHeader(const ChannelPlan<kNumFaps + 1>& plan) const {
  IntraFaceHeader face;
  face.fap_quant = options_.fap_quant;
  face.mask = plan.coded;
  face.mask_type = ChooseMaskTypes(plan.coded, options_.partial_mask_type, options_.explicit_full_groups);
  if (options_.ranges == RangeChoice::kDefaults) return face;  // no sets: D's defaults
  // The interop rule (§5.4): all four sets, every masked FAP.
  face.minmax = RangeCodesOf(plan, RangeScaler(options_.fap_quant), options_.ranges == RangeChoice::kFull);
  return face;
}

IntraBodyHeader Encoder::ChooseBodyHeader(const ChannelPlan<kNumBaps + 1>& plan) const {
  IntraBodyHeader body;
  body.bap_quant = options_.bap_quant;
  body.mask = plan.coded;
  body.mask_type = ChooseBapMaskTypes(plan.coded, options_.explicit_full_groups);
  // fba-bap.md §10 item 3: all four sets for every masked BAP in every intra plane with body
  // data (ranges persist in D, but a plane that relies on that cannot be decoded from itself).
  body.minmax = RangeCodesOf(plan, BapRangeScaler(options_.bap_quant), options_.ranges == RangeChoice::kFull);
  return body;
}

}  // namespace fba::codec
