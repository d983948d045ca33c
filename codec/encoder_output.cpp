// The encoder's back half: writing a planned intra period plane by plane (face part, then body
// part), and the checks on what the reference decoder D will do with the bits: its
// byte-aligned peeks (start-code emulation, planes short enough to be jumped, fba-bap.md §1.5)
// and its read-ahead at segment ends (fba-bitstream.md §6.5, fba-bap.md §2.5).
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "codec/encoder.h"

namespace fba::codec {
namespace {

// Where D's nextbits_bytealigned() looks from position x: the next byte boundary, or one whole
// byte further when x is already aligned (§1.2).
uint64_t PeekWindow(uint64_t x) { return (x % 8 == 0) ? x + 8 : (x + 7) / 8 * 8; }

// Bits of a plane inside D's peek window below which the window cannot hold a start code
// (see MayPoseAsStartCode).
constexpr uint64_t kSafePeekBits = 21;

// §6.5 exact test: D's zero counter continues from the segment's trailing zeros into the 14 raw
// bits that follow; reaching 22 before one of them is the read-ahead case. bit(i) is the i-th
// bit after the segment end.
template <class BitAfter>
bool ReadAheadCase(int trailing_zeros, BitAfter&& bit) {
  int run = trailing_zeros;
  for (int i = 0; i < kDecoderRewindBits; ++i) {
    if (run == kStuffingZeroRun) return true;
    run = bit(i) ? 0 : run + 1;
  }
  return false;
}

// The body-only frame rate (fba-bap.md §1.2: D reads frame_rate alone for body-only planes).
int WholeFrameRate(double fps) { return static_cast<int>(std::clamp(std::lround(fps), 1L, 255L)); }

}  // namespace

// With skip_static the period is written the cheapest of several ways, each measured by
// writing it and rolling the output back: the plan as made, skipping the frames it leaves
// static; the same plan with every frame coded (so skipping never costs bits); where levels are
// chosen, the period planned again holding every frame that may keep its values (level 0
// admissible everywhere), which the skip then removes; and with --max-error, both plans again
// as the plain quantiser makes them (so the error-bounded mode, whose freedom the holds spend
// differently, never costs more than the plain one).
Status Encoder::EncodePeriod(bool last_of_stream, bool& rewritten) {
  rewritten = false;
  const size_t length = plan_.length;
  bool skip = false;
  if (options_.skip_static) {
    struct Candidate {
      PeriodPlan plan;
      std::vector<PendingFrame> frames;
      bool skip = true;
      uint64_t bits = UINT64_MAX;
    };
    std::vector<std::vector<SegmentEnd>> ends;
    std::vector<size_t> plane_frames;
    auto snapshot = [&](bool skip_frames) {
      Candidate c{plan_, {pending_.begin(), pending_.begin() + static_cast<ptrdiff_t>(length)}, skip_frames};
      const Mark mark = MarkOutput();
      if (WritePeriod(last_of_stream, skip_frames, ends, plane_frames).ok()) c.bits = out_.position() - mark.bits;
      RollBack(mark);
      return c;
    };
    std::vector<Candidate> candidates;
    candidates.push_back(snapshot(true));
    candidates.push_back(snapshot(false));
    auto replan = [&](bool hold, bool plain) {
      const PeriodPlan planned = plan_;
      const std::vector<PendingFrame> frames(pending_.begin(), pending_.begin() + static_cast<ptrdiff_t>(length));
      plan_ = PeriodPlan{};
      plan_.max_length = length;
      hold_frames_ = hold;
      plain_plan_ = plain;
      const Status replanned = ExtendPlan(/*flush_all=*/true);
      // Holding nothing, the plan is the one already measured (its decisions are the same).
      const bool any_held = std::any_of(pending_.begin(), pending_.begin() + static_cast<ptrdiff_t>(plan_.length),
                                        [](const PendingFrame& f) { return f.pinned_static; });
      if (replanned.ok() && plan_.length == length && (any_held || plain)) {
        KeepCheapestLevels();
        plan_.closed = planned.closed;
        if (plan_.length == length) candidates.push_back(snapshot(true));
      }
      hold_frames_ = plain_plan_ = false;
      plan_ = planned;
      std::copy(frames.begin(), frames.end(), pending_.begin());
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
    plan_ = best->plan;
    std::copy(best->frames.begin(), best->frames.end(), pending_.begin());
    skip = best->skip;
  }
  // A period with P planes can be written again, with a P plane made intra, if D would misread
  // one of its segment ends.
  std::optional<Mark> mark;
  if (options_.recode_read_ahead && length > 1) mark = MarkOutput();
  const size_t first_plane = planes_.size();
  std::vector<std::vector<SegmentEnd>> period_ends;
  std::vector<size_t> plane_frames;
  FBA_RETURN_IF_ERROR(WritePeriod(last_of_stream, skip, period_ends, plane_frames));
  if (mark) {
    const int64_t recode = FirstReadAheadPlane(first_plane, period_ends, last_of_stream);
    if (recode > 0) {
      RollBack(*mark);
      pending_[plane_frames[static_cast<size_t>(recode)]].extras.force_intra = true;
      ++read_ahead_recodes_;
      rewritten = true;
      return Status::Ok();
    }
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<ptrdiff_t>(length));
  plan_ = PeriodPlan{};
  return Status::Ok();
}

bool Encoder::FrameIsStatic(const PendingFrame& f) const {
  return (!has_face() || PredictedFrameIsStatic(f.frame, state_)) &&
         (!has_body() || PredictedBodyFrameIsStatic(f.body, body_state_));
}

Status Encoder::WritePeriod(bool last_of_stream, bool skip_static, std::vector<std::vector<SegmentEnd>>& period_ends,
                            std::vector<size_t>& plane_frames) {
  const size_t length = plan_.length;
  const IntraFaceHeader face = has_face() ? ChooseIntraHeader(plan_.face) : IntraFaceHeader{};
  const IntraBodyHeader body = has_body() ? ChooseBodyHeader(plan_.body) : IntraBodyHeader{};
  period_ends.clear();
  plane_frames.clear();
  std::vector<SegmentEnd> ends;
  for (size_t i = 0; i < length;) {
    const PendingFrame& f = pending_[i];
    const bool intra = i == 0;
    // The frames after it that would leave every coded value as it leaves them are not coded:
    // its skip_frames skips them (D's semantics, the skipped frames follow the plane) and the
    // decoder holds its values through them, exactly what coding them would give. Whether a
    // frame is static is known only once this plane's values are in the state: it is tested on
    // a copy of the plane's coding.
    int64_t skip = f.extras.frames_to_skip;
    size_t next = i + 1;
    CodingState saved = state_;
    BodyCodingState saved_body = body_state_;
    if (skip_static && next < length) {
      BitWriter probe;
      std::vector<SegmentEnd> probe_ends;
      FBA_RETURN_IF_ERROR(EncodePlane(f, intra, face, body, skip, probe, probe_ends));
      while (next < length && FrameIsStatic(pending_[next]) &&
             skip + 1 + pending_[next].extras.frames_to_skip <= kMaxFramesToSkip)
        skip += 1 + pending_[next++].extras.frames_to_skip;
      state_ = saved;
      body_state_ = saved_body;
    }
    // The plane just before a start code (or before the end code) must reach past D's peek
    // window; otherwise D's peek at its start finds that code and skips it (fba-bap.md §1.5).
    const bool guard = !intra && next == length && (last_of_stream || options_.plane_start_codes);
    BitWriter plane;
    ends.clear();
    FBA_RETURN_IF_ERROR(EncodePlane(f, intra, face, body, skip, plane, ends));
    if (guard && PeekWindow(out_.position()) == PeekWindow(out_.position() + plane.position())) {
      // Such a plane has at most 7 bits, so no skip_frames yet: skip_frames with one chunk of
      // 0 frames (5 bits, no change of timing) carries it past the window (11 bits or more).
      state_ = std::move(saved);
      body_state_ = std::move(saved_body);
      plane = BitWriter{};
      ends.clear();
      FBA_RETURN_IF_ERROR(EncodePlane(f, false, face, body, skip, plane, ends, /*empty_skip=*/true));
      ++padded_planes_;
    }
    AppendPlane(plane, ends, f, intra, intra && options_.plane_start_codes, skip);
    const uint64_t body_at = out_.position() - plane.position();  // after any start code
    period_ends.emplace_back();
    for (const SegmentEnd& e : ends) period_ends.back().push_back({body_at + e.bit, e.trailing_zeros});
    plane_frames.push_back(i);
    skipped_static_ += static_cast<int64_t>(next - i - 1);
    i = next;
  }
  return Status::Ok();
}

int64_t Encoder::FirstReadAheadPlane(size_t first_plane, const std::vector<std::vector<SegmentEnd>>& ends,
                                     bool last_of_stream) const {
  // What follows the period: the stuffing and the end code, the stuffing and a plane start
  // code, or the next intra plane, whose first bit (is_intra) is 1 (after a 1, the 13 bits left
  // cannot complete a run of 22).
  const uint64_t end = out_.position();
  BitWriter follower;
  if (last_of_stream || options_.plane_start_codes) {
    const uint64_t stuffing = end % 8 == 0 ? 8 : 8 - end % 8;
    follower.PutBit(0);
    for (uint64_t i = 1; i < stuffing; ++i) follower.PutBit(1);
    follower.PutBits(last_of_stream ? kEndCode : kPlaneStartCode, 32);
  } else {
    follower.PutBit(1);
    follower.PutBits(0, 16);
  }
  for (size_t i = 1; i < ends.size() && first_plane + i < planes_.size(); ++i) {
    for (const SegmentEnd& e : ends[i]) {
      const auto bit = [&](int k) {
        const uint64_t at = e.bit + static_cast<uint64_t>(k);
        return at < end ? out_.BitAt(at) : follower.BitAt(at - end);
      };
      if (ReadAheadCase(e.trailing_zeros, bit)) return static_cast<int64_t>(i);
    }
  }
  return -1;
}

Encoder::Mark Encoder::MarkOutput() const {
  Mark m;
  m.bits = out_.position();
  m.planes = planes_.size();
  m.open_checks = open_checks_;
  m.warnings = warnings_.size();
  m.next_frame_index = next_frame_index_;
  m.first_plane = first_plane_;
  m.last_plane_had_start_code = last_plane_had_start_code_;
  m.last_plane_start = last_plane_start_;
  m.read_ahead_cases = read_ahead_cases_;
  m.emulation_start_codes = emulation_start_codes_;
  m.padded_planes = padded_planes_;
  m.skipped_static = skipped_static_;
  m.face = state_;
  m.body = body_state_;
  return m;
}

void Encoder::RollBack(const Mark& m) {
  out_.Truncate(m.bits);
  planes_.resize(m.planes);
  warnings_.resize(m.warnings);
  // The checks open at the mark (those the period closed included: they are checked again
  // against what is written next).
  open_checks_ = m.open_checks;
  next_frame_index_ = m.next_frame_index;
  first_plane_ = m.first_plane;
  last_plane_had_start_code_ = m.last_plane_had_start_code;
  last_plane_start_ = m.last_plane_start;
  read_ahead_cases_ = m.read_ahead_cases;
  emulation_start_codes_ = m.emulation_start_codes;
  padded_planes_ = m.padded_planes;
  skipped_static_ = m.skipped_static;
  state_ = m.face;
  body_state_ = m.body;
}

Status Encoder::EncodePlane(const PendingFrame& f, bool intra, const IntraFaceHeader& face, const IntraBodyHeader& body,
                            int64_t frames_to_skip, BitWriter& plane, std::vector<SegmentEnd>& ends,
                            bool empty_skip) {
  PlaneHeader h;
  h.is_intra = intra;
  h.object_mask = options_.object_mask;
  h.temporal.skip_frames = frames_to_skip > 0 || empty_skip;
  h.temporal.frames_to_skip = frames_to_skip;
  const int64_t frame_index = next_frame_index_;
  if (intra) {
    // With face data: random-access points (plane start codes) and the first plane carry the
    // frame rate; an intra plane forced mid-stream (mask change, range) keeps the rate D already
    // has. Body only: every intra plane carries it, a whole number (fba-bap.md §1.2, §10 item 7).
    const bool access_point = first_plane_ || options_.plane_start_codes;
    if (options_.send_frame_rate && has_face() && access_point)
      FBA_RETURN_IF_ERROR(SetFrameRate(options_.fps, h.temporal));
    if (options_.send_frame_rate && !has_face()) {
      h.temporal.has_frame_rate = true;
      h.temporal.frame_rate = WholeFrameRate(options_.fps);
    }
    const double t = options_.start_time_seconds + static_cast<double>(frame_index) / options_.fps;
    const double whole = std::round(t);
    // Time codes only where they tell a decoder something: at access points whose time is a
    // whole second, and at a first plane that does not start at 00:00:00 (body only: that
    // first plane alone).
    const bool on_second = std::fabs(t - whole) < 1e-6;
    const bool wanted = first_plane_ ? t >= 1.0 - 1e-6 || (options_.plane_start_codes && has_face())
                                     : access_point && on_second && has_face();
    if (options_.send_time_codes && wanted && whole >= 0 && whole < 32.0 * 3600.0) {
      const int64_t secs = first_plane_ ? static_cast<int64_t>(std::floor(t + 1e-6)) : static_cast<int64_t>(whole);
      h.temporal.has_time_code = true;
      h.temporal.time_code_hours = static_cast<int>(secs / 3600);
      h.temporal.time_code_minutes = static_cast<int>(secs / 60 % 60);
      h.temporal.time_code_seconds = static_cast<int>(secs % 60);
    }
    if (has_face()) h.face = face;
    else h.body = body;
  }
  WriteVisitor fixed(plane);
  FBA_RETURN_IF_ERROR(VisitPlaneHeader(fixed, h));
  AcWriteVisitor coded(plane, &ends);
  if (has_face()) {
    if (intra) state_.ApplyIntraHeader(h.face);
    PlaneSymbols symbols;
    FBA_RETURN_IF_ERROR(FrameToSymbols(f.frame, intra, state_, symbols, FrameLabel(f)));
    FBA_RETURN_IF_ERROR(VisitPlaneData(coded, state_.mask, state_.low.active, intra, state_.models, symbols));
  }
  if (has_body()) {
    if (intra) {
      if (has_face()) {  // the body's intra header follows the face data (fba-bap.md §1.3)
        IntraBodyHeader written = body;
        FBA_RETURN_IF_ERROR(VisitIntraBodyHeader(fixed, written));
      }
      body_state_.ApplyIntraHeader(body);
    }
    BodySymbols symbols;
    FBA_RETURN_IF_ERROR(BodyFrameToSymbols(f.body, intra, body_state_, symbols, FrameLabel(f)));
    FBA_RETURN_IF_ERROR(VisitBodyData(coded, body_state_.active(), intra, body_state_.models, symbols));
  }
  return Status::Ok();
}

bool Encoder::MayPoseAsStartCode(const BitWriter& plane, uint64_t at) const {
  const uint64_t window = PeekWindow(at) - at;  // offset of D's peek inside this plane
  if (plane.position() <= window) return false;  // the window lies past this plane: checked with the next
  const uint64_t known = std::min<uint64_t>(32, plane.position() - window);
  // What follows a plane puts a 1 within its first 3 bits (a plane starts is_intra, then the
  // object mask 01, 10 or 11; stuffing of 2+ bits is 01..1 or, when aligned, 0x7F) or, after a
  // 1-bit stuffing, 23 zeros of a start or end code. Every code has its first 1 at bit 23, so
  // the peek can only match if this plane supplies at least 21 of its bits.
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
    // At the very end the window may reach past the last bit: those bits do not exist.
    bool beyond = false;
    const bool hit = ReadAheadCase(c.trailing_zeros, [&](int i) {
      const uint64_t at = c.bit + static_cast<uint64_t>(i);
      if (at >= end) beyond = true;
      return beyond ? 1u : out_.BitAt(at);
    });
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

namespace {

template <class AddAll>
Result<EncodedStream> EncodeWith(const EncoderOptions& options, AddAll&& add_all) {
  FBA_ASSIGN_OR_RETURN(Encoder enc, Encoder::Create(options));
  FBA_RETURN_IF_ERROR(add_all(enc));
  FBA_RETURN_IF_ERROR(enc.Finish());
  EncodedStream out;
  out.bytes = enc.TakeBytes();
  out.planes = enc.planes();
  out.warnings = enc.warnings();
  return out;
}

}  // namespace

Result<EncodedStream> EncodeTrack(const FapTrack& track, EncoderOptions options, bool use_track_fps) {
  if (use_track_fps && track.fps > 0) options.fps = track.fps;
  options.object_mask = kObjectMaskFaps;
  return EncodeWith(options, [&](Encoder& enc) {
    for (const FapFrame& frame : track.frames) FBA_RETURN_IF_ERROR(enc.AddFrame(frame));
    return Status::Ok();
  });
}

Result<EncodedStream> EncodeBodyTrack(const BapTrack& track, EncoderOptions options, bool use_track_fps) {
  if (use_track_fps && track.fps > 0) options.fps = track.fps;
  options.object_mask = kObjectMaskBaps;
  return EncodeWith(options, [&](Encoder& enc) {
    for (const BapFrame& frame : track.frames) FBA_RETURN_IF_ERROR(enc.AddBodyFrame(frame));
    return Status::Ok();
  });
}

Result<EncodedStream> EncodeTracks(const FapTrack& face, const BapTrack& body, EncoderOptions options,
                                   bool use_track_fps) {
  if (face.frames.size() != body.frames.size())
    return InvalidArgument(options.source_name + ": a face + body stream needs as many body frames as face frames (" +
                           std::to_string(face.frames.size()) + " face, " + std::to_string(body.frames.size()) +
                           " body)");
  if (use_track_fps && face.fps > 0) options.fps = face.fps;
  options.object_mask = kObjectMaskFaceAndBody;
  return EncodeWith(options, [&](Encoder& enc) {
    for (size_t i = 0; i < face.frames.size(); ++i) FBA_RETURN_IF_ERROR(enc.AddFrames(face.frames[i], body.frames[i]));
    return Status::Ok();
  });
}

}  // namespace fba::codec
