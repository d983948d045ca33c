#include "codec/decoder.h"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <utility>

#include "codec/bit_io.h"
#include "codec/plane_data.h"

namespace fba::codec {
namespace {

std::string Hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}

// Bits needed after an object start code before D's first-plane peek can be answered.
constexpr uint64_t kPeekBits = 8 + 32;
// How far back from a failing plane a resync looks for a start code it may have run past.
constexpr uint64_t kResyncBacktrackBytes = 2048;

// The viseme and expression numbers a P plane accumulates (previous + coded difference) must
// stay valid numbers: no encoder can code any other, so a stream that leaves them is corrupt.
std::optional<std::string> SelectOutOfRange(const CodingState& st) {
  for (const int k : {kVisemeSelect1, kVisemeSelect2, kExpressionSelect1, kExpressionSelect2}) {
    const bool viseme = k <= kVisemeBlend;
    if (!st.mask.test(viseme ? 0 : 1)) continue;
    const int count = viseme ? kNumVisemes : kNumExpressions;
    const int value = st.recon.high[static_cast<size_t>(k)];
    if (value < 0 || value >= count)
      return std::string(HighLevelName(k)) + " = " + std::to_string(value) + " is outside 0.." +
             std::to_string(count - 1);
  }
  return std::nullopt;
}

// Blend and intensities as a .fap file holds them, within 0..63. D's reconstruction may lie
// beyond (the top level at fap_quant 2 is 32, reconstructed 64; 65 at 5, 66 at 6) and so does
// DecodedFrame, which is D's output; a .fap reader refuses anything outside 0..63, so the cap
// applies only where a frame leaves for a .fap file (FrameForOutput, TrackBuilder).
int OutputWeight(int reconstructed) { return std::clamp(reconstructed, 0, kMaxHighLevelWeight); }

VisemeParams ForFapFile(VisemeParams v) {
  v.blend = OutputWeight(v.blend);
  return v;
}
ExpressionParams ForFapFile(ExpressionParams e) {
  e.intensity1 = OutputWeight(e.intensity1);
  e.intensity2 = OutputWeight(e.intensity2);
  return e;
}

}  // namespace

FapFrame FrameForOutput(const DecodedFrame& decoded) {
  FapFrame out;
  out.frame_number = decoded.frame.frame_number;
  out.mask = decoded.frame.mask | decoded.mirrored;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
    if (out.has(fap)) out.values[static_cast<size_t>(fap - 1)] = decoded.frame.value(fap);
  if (out.has(1)) out.viseme = ForFapFile(decoded.frame.viseme);
  if (out.has(2)) out.expression = ForFapFile(decoded.frame.expression);
  return out;
}

namespace {

// Whether filling the slots from `next_slot` up to `until_slot` keeps a track of `frames` frames
// within kMaxFilledTrackFrames.
Status CheckFill(int64_t next_slot, int64_t until_slot, size_t frames, const std::string& source_name) {
  if (until_slot - next_slot > kMaxFilledTrackFrames - static_cast<int64_t>(frames))
    return OutOfRange(source_name + ": filling the " + std::to_string(until_slot - next_slot) +
                      " frames skipped from frame slot " + std::to_string(next_slot) + " would take the track past " +
                      std::to_string(kMaxFilledTrackFrames) + " frames; keep the gaps instead (fba decode --keep-gaps)");
  return Status::Ok();
}

}  // namespace

Status TrackBuilder::Repeat(int64_t until_slot, std::vector<FapFrame>& frames, const std::string& source_name) {
  if (until_slot <= next_slot_) return Status::Ok();
  FBA_RETURN_IF_ERROR(CheckFill(next_slot_, until_slot, frames.size(), source_name));
  // A skipped slot shows the held values; the flags belong to the plane that sent them.
  FapFrame held = last_;
  held.viseme.def = 0;
  held.expression.init_face = 0;
  held.expression.def = 0;
  for (; next_slot_ < until_slot; ++next_slot_) {
    held.frame_number = next_slot_;
    frames.push_back(held);
  }
  return Status::Ok();
}

Status TrackBuilder::Add(const DecodedFrame& decoded, std::vector<FapFrame>& frames, const std::string& source_name) {
  const int64_t slot = decoded.plane.frame_index;
  if (options_.fill_skipped && next_slot_ >= 0) FBA_RETURN_IF_ERROR(Repeat(slot, frames, source_name));
  FapFrame out = FrameForOutput(decoded);
  if (options_.hold_explicit) {
    // D holds every FAP it has output; keep them in the mask with those values. FAPs 1 and 2
    // hold their weights and selects, not the one-plane flags.
    const FapMask given = out.mask;
    written_ |= given;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
      if (written_.test(static_cast<size_t>(fap - 1)) && !given.test(static_cast<size_t>(fap - 1)))
        out.values[static_cast<size_t>(fap - 1)] = decoded.frame.value(fap);
    if (written_.test(0) && !given.test(0)) {
      out.viseme = ForFapFile(decoded.frame.viseme);
      out.viseme.def = 0;
    }
    if (written_.test(1) && !given.test(1)) {
      out.expression = ForFapFile(decoded.frame.expression);
      out.expression.init_face = 0;
      out.expression.def = 0;
    }
    out.mask = written_;
  }
  frames.push_back(out);
  last_ = out;
  next_slot_ = slot + 1;
  return Status::Ok();
}

Status TrackBuilder::Finish(int64_t frame_slots, std::vector<FapFrame>& frames, const std::string& source_name) {
  if (!options_.fill_skipped || next_slot_ < 0) return Status::Ok();
  return Repeat(frame_slots, frames, source_name);
}

Status BodyTrackBuilder::Add(const DecodedFrame& decoded, std::vector<BapFrame>& frames,
                             const std::string& source_name) {
  const int64_t slot = decoded.plane.frame_index;
  if (fill_skipped_ && next_slot_ >= 0) FBA_RETURN_IF_ERROR(Repeat(slot, frames, source_name));
  frames.push_back(decoded.body);
  next_slot_ = slot + 1;
  return Status::Ok();
}

Status BodyTrackBuilder::Finish(int64_t frame_slots, std::vector<BapFrame>& frames, const std::string& source_name) {
  if (!fill_skipped_ || next_slot_ < 0) return Status::Ok();
  return Repeat(frame_slots, frames, source_name);
}

Status BodyTrackBuilder::Repeat(int64_t until_slot, std::vector<BapFrame>& frames, const std::string& source_name) {
  if (until_slot <= next_slot_) return Status::Ok();
  FBA_RETURN_IF_ERROR(CheckFill(next_slot_, until_slot, frames.size(), source_name));
  BapFrame held = frames.back();  // a skipped slot shows the held values
  for (; next_slot_ < until_slot; ++next_slot_) {
    held.frame_number = next_slot_;
    frames.push_back(held);
  }
  return Status::Ok();
}

StreamDecoder::StreamDecoder(DecoderOptions options)
    : options_(std::move(options)), body_coding_(options_.bqp_table) {}

void StreamDecoder::Push(std::span<const uint8_t> bytes) { buf_.insert(buf_.end(), bytes.begin(), bytes.end()); }

BitReader StreamDecoder::Reader() const {
  BitReader r(buf_, buf_start_byte_ * 8);
  return r;
}

void StreamDecoder::Compact() {
  // Nothing before the next plane is ever read again (rewinds stay inside a plane), except
  // that a resync searches back to the last start code (kResyncBacktrackBytes at most).
  uint64_t keep_from = pos_ / 8;
  if (options_.resync) {
    const uint64_t floor = keep_from > kResyncBacktrackBytes ? keep_from - kResyncBacktrackBytes : 0;
    keep_from = std::max(std::min(keep_from, last_code_byte_), floor);
  }
  keep_from = std::max(keep_from, buf_start_byte_);  // already gone (a resync trimmed it)
  const uint64_t drop = keep_from - buf_start_byte_;
  if (drop < 4096 && drop * 2 < buf_.size()) return;
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<ptrdiff_t>(drop));
  buf_start_byte_ = keep_from;
}

void StreamDecoder::Warn(std::string message) {
  // Every plane of a hostile stream can warn (a resync, an old start code, a frame rate of 0):
  // the first warnings say what is wrong, the others are only counted, so memory does not grow
  // with the stream.
  if (warnings_.size() < kMaxKeptWarnings) {
    warnings_.push_back(std::move(message));
  } else if (dropped_warnings_++ == 0) {
    warnings_.push_back(options_.source_name + ": more warnings follow; only the first " +
                        std::to_string(kMaxKeptWarnings) + " are kept");
  }
}

Result<DecodeEvent> StreamDecoder::Fail(Status status, uint64_t plane_start_bit) {
  if (options_.resync && state_ != State::kObjectStart) {
    ++resyncs_;
    Warn(status.message() + "; resynchronising at the next plane start code");
    state_ = State::kResync;
    // Search from just after the last plane start code decoded through: a corrupt plane can
    // decode without a detectable error and run past the start codes that followed it. At most
    // kResyncBacktrackBytes back, and never again from a start code already tried (no loops).
    const uint64_t failed_byte = plane_start_bit / 8;
    const uint64_t floor = failed_byte > kResyncBacktrackBytes ? failed_byte - kResyncBacktrackBytes : 0;
    resync_from_byte_ = std::max({last_code_byte_ + 1, floor, next_untried_byte_, uint64_t{4}});
    state_coding_.have_intra = false;  // only an intra plane can restart decoding
    body_coding_.have_intra = false;
    at_start_code_ = false;
    return status;  // Next() sees State::kResync and carries on
  }
  failure_ = std::move(status);
  state_ = State::kFailed;
  return failure_;
}

Result<DecodeEvent> StreamDecoder::Next(DecodedFrame& out) {
  for (;;) {
    switch (state_) {
      case State::kObjectStart: {
        auto ev = DecodeObjectStart();
        if (!ev.ok() || *ev != DecodeEvent::kFrame) return ev;
        continue;  // start code read; go on to the first plane
      }
      case State::kPlanes: {
        auto ev = DecodePlane(out);
        if (!ev.ok() && state_ == State::kResync) continue;
        return ev;
      }
      case State::kResync: {
        auto ev = Resync();
        if (!ev.ok() || *ev != DecodeEvent::kFrame) return ev;
        continue;
      }
      case State::kDone:
        return DecodeEvent::kEndOfStream;
      case State::kFailed:
        return failure_;
    }
  }
}

Result<DecodeEvent> StreamDecoder::DecodeObjectStart() {
  if (buf_.size() < 4) {
    if (!eof_) return DecodeEvent::kNeedMoreData;
    return Fail(Truncated(options_.source_name + ": bit 0: stream ends before the 32-bit fba_object_start_code (" +
                          std::to_string(buf_.size()) + " bytes)"),
                0);
  }
  BitReader r = Reader();
  const uint32_t code = r.ReadBits(32);
  if (!IsObjectStartCode(code))
    return Fail(BitstreamError(options_.source_name + ": bit 0: bad start code " + Hex32(code) +
                               ", expected fba_object_start_code 0x000001BA (or the old 0x00000101)"),
                0);
  if (code != kObjectStartCode)
    Warn(options_.source_name + ": old fba_object_start_code " + Hex32(code) + " accepted");
  pos_ = 32;
  state_ = State::kPlanes;
  return DecodeEvent::kFrame;
}

Result<DecodeEvent> StreamDecoder::Resync() {
  for (;;) {
    const uint64_t from = resync_from_byte_ < buf_start_byte_ ? 0 : resync_from_byte_ - buf_start_byte_;
    const auto hit = FindStartCodePrefix(buf_, static_cast<size_t>(from));
    if (!hit) {
      if (eof_) {
        Warn(options_.source_name + ": no plane start code after the error; stream ends");
        state_ = State::kDone;
        return DecodeEvent::kEndOfStream;
      }
      // Keep the last 4 bytes: a prefix may straddle the next chunk, and the byte before a
      // start code holds its stuffing.
      const uint64_t keep = buf_.size() > 4 ? buf_.size() - 4 : 0;
      buf_.erase(buf_.begin(), buf_.begin() + static_cast<ptrdiff_t>(keep));
      buf_start_byte_ += keep;
      resync_from_byte_ = buf_start_byte_;
      return DecodeEvent::kNeedMoreData;
    }
    const uint64_t byte = buf_start_byte_ + *hit;
    const uint32_t code = (uint32_t{buf_[*hit]} << 24) | (uint32_t{buf_[*hit + 1]} << 16) |
                          (uint32_t{buf_[*hit + 2]} << 8) | buf_[*hit + 3];
    if (code == kEndCode) {
      pos_ = (byte + 4) * 8;
      state_ = State::kDone;
      end_code_seen_ = true;
      return DecodeEvent::kEndOfStream;
    }
    if (IsPlaneStartCode(code)) {
      next_untried_byte_ = byte + 1;
      pos_ = byte * 8;
      Compact();
      at_start_code_ = true;
      first_plane_ = false;
      state_ = State::kPlanes;
      need_bits_ = 0;
      return DecodeEvent::kFrame;
    }
    resync_from_byte_ = byte + 1;  // some other start code: keep looking
  }
}

Result<DecodeEvent> StreamDecoder::DecodePlane(DecodedFrame& out) {
  BitReader r = Reader();
  r.Seek(pos_);
  if (!eof_ && r.remaining() < need_bits_) return DecodeEvent::kNeedMoreData;
  uint64_t plane_start = pos_;
  if (at_start_code_) {
    // Found by resync: the plane begins with its next_start_code stuffing ('0' then '1's up to
    // the code), as a plane found in sequence does.
    const uint64_t byte = pos_ / 8;
    if (byte > buf_start_byte_) {
      const uint8_t before = buf_[byte - 1 - buf_start_byte_];
      const int ones = __builtin_ctz(~uint32_t{before});
      if (ones < 8) plane_start = pos_ - 1 - static_cast<uint64_t>(ones);
    }
  }
  ErrorContext ctx{&options_.source_name, planes_};

  // After each plane D looks for the end code at the next byte boundary (§1.2); at the start
  // of each plane it looks for a plane start code at the same place.
  const std::optional<uint32_t> peek = at_start_code_ ? std::nullopt : r.PeekNextBytealigned();
  if (!first_plane_ && !at_start_code_) {
    if (!peek) {
      if (!eof_) {
        need_bits_ = kPeekBits;
        return DecodeEvent::kNeedMoreData;
      }
      return Fail(ErrorAt(StatusCode::kTruncated, ctx, r.end_position(),
                          "stream ends after " + std::to_string(planes_) +
                              " planes without the end code 0x000001B1 (truncated?)"),
                  plane_start);
    }
    if (*peek == kEndCode) {
      if (!r.StuffingIsCanonical())
        Warn(ErrorAt(StatusCode::kOk, ctx, pos_, "stuffing before the end code is not '0' + '1's").message());
      r.SkipToByteBoundaryD();
      r.ReadBits(32);
      pos_ = r.position();
      state_ = State::kDone;
      end_code_seen_ = true;
      return DecodeEvent::kEndOfStream;
    }
  }

  // Optional plane start code.
  bool start_code = false;
  uint64_t code_byte = 0;
  std::string old_code_warning;  // reported once the plane is past every wait for input
  if (at_start_code_) {
    if (r.remaining() < 32 && !eof_) {
      need_bits_ = 32;
      return DecodeEvent::kNeedMoreData;
    }
    code_byte = pos_ / 8;
    const uint32_t code = r.ReadBits(32);
    start_code = true;
    if (code != kPlaneStartCode)
      old_code_warning = ErrorAt(StatusCode::kOk, ctx, plane_start, "old plane start code " + Hex32(code) + " accepted")
                             .message();
  } else {
    if (!peek && !eof_) {
      need_bits_ = kPeekBits;
      return DecodeEvent::kNeedMoreData;
    }
    if (peek && IsPlaneStartCode(*peek)) {
      r.SkipToByteBoundaryD();
      code_byte = r.position() / 8;
      r.ReadBits(32);
      start_code = true;
      if (*peek != kPlaneStartCode)
        old_code_warning =
            ErrorAt(StatusCode::kOk, ctx, plane_start, "old plane start code " + Hex32(*peek) + " accepted").message();
    }
  }

  // Header: parsed without touching the decoder state, so running out of buffered input here
  // just means waiting for more.
  PlaneHeader header;
  ReadVisitor fixed(r, ctx, &skip_progress_);
  if (Status st = VisitPlaneHeader(fixed, header); !st.ok()) {
    if (st.code() == StatusCode::kTruncated && !eof_) {
      need_bits_ = r.end_position() - plane_start + 64;
      return DecodeEvent::kNeedMoreData;
    }
    return Fail(std::move(st), plane_start);
  }
  const bool face_part = header.has_face(), body_part = header.has_body();
  if (!header.is_intra && face_part && !state_coding_.have_intra)
    return Fail(ErrorAt(StatusCode::kBitstreamError, ctx, plane_start,
                        "predictive plane before any intra plane (nothing to predict from)"),
                plane_start);
  if (!header.is_intra && body_part && !body_coding_.have_intra)
    return Fail(ErrorAt(StatusCode::kBitstreamError, ctx, plane_start,
                        "predictive plane with body data before any intra plane with body data (nothing to predict "
                        "from)"),
                plane_start);

  // Wait for the worst case of the plane's coded data: the face part's, then the body part's
  // (in a face + body intra plane its intra header comes after the face data, so its mask is
  // not known yet: every BAP).
  uint64_t bound = 0;
  if (face_part) {
    const FapMask& mask = header.is_intra ? header.face.mask : state_coding_.mask;
    size_t low_count = state_coding_.low.active.size();
    if (header.is_intra) {
      low_count = 0;
      for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) low_count += mask.test(static_cast<size_t>(fap - 1));
    }
    bound += PlaneDataReadBound(mask, low_count);
  }
  if (body_part) {
    if (!header.is_intra) bound += BodyDataReadBound(body_coding_.active().size());
    else if (!face_part) bound += BodyDataReadBound(header.body.mask.count());
    else bound += kMaxIntraBodyHeaderBits + BodyDataReadBound(kNumBaps);
  }
  if (!eof_ && r.remaining() < bound) {
    need_bits_ = r.position() - plane_start + bound;
    return DecodeEvent::kNeedMoreData;
  }
  need_bits_ = 0;
  skip_progress_ = {};
  at_start_code_ = false;
  if (!old_code_warning.empty()) Warn(old_code_warning);

  // From here on the state changes; any failure is final for this plane.
  PlaneInfo info;
  info.plane = planes_;
  info.intra = header.is_intra;
  info.start_code = start_code;
  info.bit_offset = plane_start;
  info.temporal = header.temporal;
  info.object_mask = header.object_mask;
  AcReadVisitor coded(r, ctx, options_.rewind);
  if (face_part) {
    if (header.is_intra) info.defaults_reloaded = state_coding_.ApplyIntraHeader(header.face);
    info.fap_quant = state_coding_.fap_quant;
    info.active_faps = state_coding_.active_count();
    if (Status st = VisitPlaneData(coded, state_coding_.mask, state_coding_.low.active, header.is_intra,
                                   state_coding_.models, symbols_);
        !st.ok())
      return Fail(std::move(st), plane_start);
  }
  if (body_part) {
    if (Status st = DecodeBodyPart(r, coded, ctx, header, info); !st.ok()) return Fail(std::move(st), plane_start);
  }
  // Every check before the face's low-level values: once in, they are also the held output.
  if (face_part) {
    if (Status st = HighLevelSymbolsToRecon(symbols_, header.is_intra, state_coding_); !st.ok())
      return Fail(ErrorAt(st.code(), ctx, plane_start, st.message()), plane_start);
    if (const auto bad = SelectOutOfRange(state_coding_))
      return Fail(ErrorAt(StatusCode::kBitstreamError, ctx, plane_start, *bad), plane_start);
    if (Status st = LowLevelSymbolsToRecon(symbols_, header.is_intra, state_coding_); !st.ok())
      return Fail(ErrorAt(st.code(), ctx, plane_start, st.message()), plane_start);
  }
  if (body_part) {
    if (Status st = BodySymbolsToRecon(body_symbols_, header.is_intra, body_coding_); !st.ok())
      return Fail(ErrorAt(st.code(), ctx, plane_start, st.message()), plane_start);
  }
  face_seen_ = face_seen_ || face_part;
  body_seen_ = body_seen_ || body_part;

  pos_ = r.position();
  info.bits = pos_ - plane_start;
  if (start_code) last_code_byte_ = code_byte;
  ApplyTiming(header, info);
  out.plane = info;
  FinishFrame(symbols_, out);
  first_plane_ = false;
  ++planes_;
  Compact();
  return DecodeEvent::kFrame;
}

void StreamDecoder::ApplyTiming(const PlaneHeader& h, PlaneInfo& info) {
  // D applies a plane's number_of_frames_to_skip after the plane: the frames it skips follow
  // the plane that carries the count (codec/README.md, "Bitstream facts", 4).
  const int64_t index = next_frame_index_;
  if (h.is_intra && h.temporal.has_frame_rate) {
    // D takes a body-only plane's frame_rate alone, without seconds/16 and the 1000/1001
    // offset (fba-bap.md §1.2).
    const bool body_only = !h.has_face();
    const double rate = body_only ? static_cast<double>(h.temporal.frame_rate) : FrameRateOf(h.temporal);
    if (body_only && (h.temporal.rate_sixteenths != 0 || h.temporal.frequency_offset != 0) && !warned_body_rate_) {
      warned_body_rate_ = true;
      Warn(options_.source_name + ": plane " + std::to_string(info.plane) +
           ": the fraction of a body-only plane's frame rate is ignored, as by the reference decoder (" +
           std::to_string(h.temporal.frame_rate) + " fps)");
    }
    if (rate > 0) {
      if (rate != fps_) {
        anchor_time_ += static_cast<double>(index - anchor_index_) / fps_;
        anchor_index_ = index;
        fps_ = rate;
      }
      saw_frame_rate_ = true;
    } else {
      Warn(options_.source_name + ": plane " + std::to_string(info.plane) + ": frame rate 0 ignored");
    }
  }
  if (h.is_intra && h.temporal.has_time_code) {
    anchor_time_ = h.temporal.time_code_hours * 3600.0 + h.temporal.time_code_minutes * 60.0 +
                   h.temporal.time_code_seconds;
    anchor_index_ = index;
  }
  info.frame_index = index;
  info.frames_skipped = h.temporal.frames_to_skip;
  info.frame_rate = fps_;
  info.time_seconds = anchor_time_ + static_cast<double>(index - anchor_index_) / fps_;
  next_frame_index_ = index + 1 + h.temporal.frames_to_skip;
}

void StreamDecoder::FinishFrame(const PlaneSymbols& symbols, DecodedFrame& out) {
  CodingState& st = state_coding_;
  // D's output: coded FAPs take their reconstruction, the others hold their last value, and
  // a pair with one side coded copies it to the other (§5.5). The reconstruction doubles as
  // the held value: a FAP outside the mask is never predicted from until an intra plane codes
  // it again, and intra levels are not predicted. So the copy lands there too, and the output
  // is the reconstruction of FAPs 3..68 as one block.
  out.mirrored.reset();
  if (options_.lr_copy) {
    for (const auto& [from, to] : st.mirror_copies) {
      st.recon.low[to] = st.recon.low[from];
      out.mirrored.set(to - 1u);
    }
  }
  if ((out.plane.object_mask & kObjectMaskFaps) == 0) {
    // A body-only plane holds the face; the def and init flags belong to the plane that sent them.
    held_viseme_.def = 0;
    held_expression_.init_face = 0;
    held_expression_.def = 0;
  } else {
    if (st.mask.test(0))
      held_viseme_ = {st.recon.high[kVisemeSelect1], st.recon.high[kVisemeSelect2],
                      st.recon.high[kVisemeBlend], symbols.flags.viseme_def};
    if (st.mask.test(1))
      held_expression_ = {st.recon.high[kExpressionSelect1], st.recon.high[kExpressionIntensity1],
                          st.recon.high[kExpressionSelect2], st.recon.high[kExpressionIntensity2],
                          symbols.flags.init_face, symbols.flags.expression_def};
  }
  FapFrame& frame = out.frame;
  frame.frame_number = out.plane.frame_index;
  frame.mask = st.mask;
  frame.values[0] = frame.values[1] = 0;  // FAPs 1 and 2 are the high-level ones
  std::copy(st.recon.low.begin() + kFirstLowLevelFap, st.recon.low.end(), frame.values.begin() + kFirstLowLevelFap - 1);
  frame.viseme = held_viseme_;
  frame.expression = held_expression_;
  out.has_face = face_seen_;
  out.has_body = body_seen_;
  FinishBodyFrame(out);
}

Status StreamDecoder::DecodeBodyPart(BitReader& r, AcReadVisitor& coded, const ErrorContext& ctx, PlaneHeader& header,
                                     PlaneInfo& info) {
  info.body_bit_offset = r.position();
  if (header.is_intra) {
    if (header.has_face()) {  // after the face data (fba-bap.md §1.3)
      ReadVisitor fixed(r, ctx);
      FBA_RETURN_IF_ERROR(VisitIntraBodyHeader(fixed, header.body));
    }
    if (const int bap = body_coding_.FirstBapWithoutRanges(header.body); bap != 0)
      return ErrorAt(StatusCode::kBitstreamError, ctx, info.body_bit_offset,
                     "BAP " + std::to_string(bap) + " (" + std::string(Bap(bap).name) +
                         ") is masked but not all four of its min/max ranges were ever sent (the reference decoder "
                         "has no default BAP ranges)");
    body_coding_.ApplyIntraHeader(header.body);
  }
  info.bap_quant = body_coding_.bap_quant;
  info.active_baps = static_cast<int>(body_coding_.active().size());
  return VisitBodyData(coded, body_coding_.active(), header.is_intra, body_coding_.models, body_symbols_);
}

void StreamDecoder::FinishBodyFrame(DecodedFrame& out) const {
  BapFrame& body = out.body;
  body.frame_number = out.plane.frame_index;
  body.mask = body_coding_.mask;
  body.values.fill(0);
  if (!body_seen_) {
    body.mask.reset();
    return;
  }
  // The coded BAPs' reconstructions, run by run (a run is consecutive BAP numbers).
  for (const MaskRun& run : body_coding_.tables.runs)
    std::copy_n(body_coding_.recon.begin() + run.first_slot, run.length, body.values.begin() + (run.first_slot - 1));
}

DecodeResult DecodeStream(std::span<const uint8_t> bytes, const DecoderOptions& options) {
  DecodeResult result;
  StreamDecoder decoder(options);
  decoder.Push(bytes);
  decoder.PushEnd();
  DecodedFrame frame;
  TrackBuilder builder(options.output);
  BodyTrackBuilder body_builder(options.output);
  for (;;) {
    auto ev = decoder.Next(frame);
    if (!ev.ok()) {
      result.error = ev.status();
      break;
    }
    if (*ev == DecodeEvent::kEndOfStream) {
      result.end_code = decoder.end_code_seen();
      result.error = builder.Finish(decoder.frame_slots(), result.track.frames, options.source_name);
      if (result.error.ok())
        result.error = body_builder.Finish(decoder.frame_slots(), result.body_track.frames, options.source_name);
      break;
    }
    if (*ev == DecodeEvent::kFrame) {
      if (frame.has_face) {
        if (result.track.frames.empty()) result.track.fps = frame.plane.frame_rate;
        if (Status st = builder.Add(frame, result.track.frames, options.source_name); !st.ok()) {
          result.error = std::move(st);
          break;
        }
      }
      if (frame.has_body) {
        if (result.body_track.frames.empty()) result.body_track.fps = frame.plane.frame_rate;
        if (Status st = body_builder.Add(frame, result.body_track.frames, options.source_name); !st.ok()) {
          result.error = std::move(st);
          break;
        }
      }
      result.frames.push_back(frame);
    }
  }
  result.warnings = decoder.warnings();
  result.total_bits = decoder.bit_position();
  return result;
}

}  // namespace fba::codec
