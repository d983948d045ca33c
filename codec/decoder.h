// FBA stream decoder: bytes in, frames out, in constant memory (fba-bitstream.md for faces,
// fba-bap.md for bodies; D defines the bitstream). Push any chunks of bytes, then pull frames
// with Next(); a plane is decoded only once enough input is buffered for its worst case, so
// feeding one byte at a time gives the same frames as feeding the whole stream. Face planes
// (object mask 1), body planes (2) and face + body planes (3) may mix in one stream; each part
// keeps its own state (fba-bap.md §1.4).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "codec/arith.h"
#include "codec/coding_state.h"
#include "codec/syntax.h"
#include "fba/bap_track.h"
#include "fba/fap_track.h"
#include "fba/status.h"

namespace fba::codec {

// How decoded planes become the FapTrack a .fap file holds (DecodeResult::track, fba decode).
// The defaults make a track that Xface, Greta and VREng play as D decodes it.
struct TrackOutputOptions {
  // A frame for every frame slot, the slots skip_frames skips included: a skipped slot repeats
  // the held values (D's output does not change there, its def/init_face flags are 0), so the
  // frames are numbered 0, 1, 2, ... and play at the stream's rate. false: only the coded
  // planes, numbered by their frame slots (gaps where the stream skips frames).
  bool fill_skipped = true;
  // Once the stream has given a FAP a value (coded, or by D's left/right copy), the FAP stays in
  // the written mask with D's held value until the track ends, so players that zero a FAP
  // outside the mask (Xface, Greta) show the face D shows. false: each frame's coded mask plus
  // its left/right copies only, zeros elsewhere (FrameForOutput).
  bool hold_explicit = true;
};

struct DecoderOptions {
  std::string source_name = "<stream>";  // prefix of every error and warning
  bool lr_copy = true;                   // D's left/right mirroring after each plane (§5.5)
  bool resync = false;                   // on an error, skip to the next plane start code
  ArithCoder::Rewind rewind = ArithCoder::Rewind::kRecommended;  // §6.5 rule (kReferenceD = D)
  // The BAP step table the stream was made with. Nothing in a stream says which (fba-bap.md
  // §6.2): a stream made with the other decodes without error but 102 BAPs come out scaled.
  BqpTable bqp_table = BqpTable::kReference;
  TrackOutputOptions output = {};        // how DecodeStream builds DecodeResult::track and body_track
};

// Warnings a decoder keeps; later ones are counted (dropped_warnings()) and one more line says
// that they were left out. Memory must not grow with a hostile stream.
inline constexpr size_t kMaxKeptWarnings = 200;

// D's default frame rate when a stream sends none (§1.2).
inline constexpr double kDefaultStreamFrameRate = 30.0;

struct PlaneInfo {
  int64_t plane = 0;          // 0-based plane number
  int64_t frame_index = 0;    // frame slot, counting skipped frames (the plane's skips follow it)
  double time_seconds = 0;    // from the frame rate, skips and time codes
  bool intra = false;
  bool start_code = false;    // preceded by a plane start code
  uint64_t bit_offset = 0;    // first bit of the plane (of its start-code stuffing, if any)
  uint64_t bits = 0;
  int object_mask = kObjectMaskFaps;  // 1 face, 2 body, 3 both
  int fap_quant = 0;          // face part (0 in a body-only plane)
  int active_faps = 0;        // coded FAPs, high-level ones included
  int bap_quant = 0;          // body part (0 in a face-only plane)
  int active_baps = 0;        // coded BAPs
  uint64_t body_bit_offset = 0;  // first bit of the body part (its intra header, or its segment)
  int64_t frames_skipped = 0;  // frame slots skipped after this plane (number_of_frames_to_skip)
  double frame_rate = 0;      // in effect for this plane
  bool defaults_reloaded = false;  // D reloaded its default ranges here (§5.4)
  TemporalHeader temporal;
};

struct DecodedFrame {
  // Whether the stream has carried face (body) data up to this plane: D's output object of a
  // part that never had data means nothing (fba-bap.md §3.6), so a track starts at its first plane.
  bool has_face = false;
  bool has_body = false;
  // The body part: the coded mask (that of the last intra plane with body data) and its
  // values; 0 outside the mask, as every BapFrame (D holds those BAPs' last values: a consumer
  // that wants them holds them). The frame number is the frame slot, as for faces.
  BapFrame body;
  // D's output: mask = the coded mask; values held outside the mask, L/R copies; viseme_blend
  // and the expression intensities as D reconstructs them, which can exceed 63 (64 at
  // fap_quant 2, 65 at 5, 66 at 6) in streams other than ours. FrameForOutput caps them.
  FapFrame frame;
  FapMask mirrored;  // FAPs outside the mask that received a left/right copy
  PlaneInfo plane;
};

// One plane's frame with only what the plane itself gives: the coded mask plus the mirrored
// FAPs, values outside that mask zero (the reference encoder's reconstruction file keeps the
// coded mask the same way); weights capped to 0..63, as a .fap file needs them.
FapFrame FrameForOutput(const DecodedFrame& decoded);

// Skipped slots are filled only while the track stays within this many frames (11.6 hours at
// 25 frames/s, about 350 MB of frames): a few bits of skip_frames stand for 15 frames each,
// so a hostile stream could otherwise ask for billions.
inline constexpr int64_t kMaxFilledTrackFrames = int64_t{1} << 20;

// Turns decoded planes, in order, into the frames of a .fap track (TrackOutputOptions).
class TrackBuilder {
 public:
  explicit TrackBuilder(TrackOutputOptions options = {}) : options_(options) {}
  // Appends the frames of one plane: with fill_skipped, first the slots skipped since the last
  // frame appended (repeating it), then the plane's own frame. Fails, appending nothing, when
  // filling would take the track past kMaxFilledTrackFrames; `source_name` starts the message.
  Status Add(const DecodedFrame& decoded, std::vector<FapFrame>& frames, const std::string& source_name);
  // With fill_skipped, appends the slots skipped after the last plane, up to `frame_slots`
  // (StreamDecoder::frame_slots() at the end of the stream); the same limit applies.
  Status Finish(int64_t frame_slots, std::vector<FapFrame>& frames, const std::string& source_name);

 private:
  Status Repeat(int64_t until_slot, std::vector<FapFrame>& frames, const std::string& source_name);
  TrackOutputOptions options_;
  FapMask written_;        // hold_explicit: every FAP the stream has given a value so far
  FapFrame last_;          // the last frame appended
  int64_t next_slot_ = -1;  // slot of the next frame to append; -1 before the first plane
};

// The body counterpart: decoded body parts, in order, into the frames of a .bap track. Only
// fill_skipped applies (a skipped slot repeats the last frame); a body frame already keeps the
// coded mask of the last intra plane, which is what D holds.
class BodyTrackBuilder {
 public:
  explicit BodyTrackBuilder(TrackOutputOptions options = {}) : fill_skipped_(options.fill_skipped) {}
  Status Add(const DecodedFrame& decoded, std::vector<BapFrame>& frames, const std::string& source_name);
  Status Finish(int64_t frame_slots, std::vector<BapFrame>& frames, const std::string& source_name);

 private:
  Status Repeat(int64_t until_slot, std::vector<BapFrame>& frames, const std::string& source_name);
  bool fill_skipped_ = true;
  int64_t next_slot_ = -1;
};

enum class DecodeEvent { kFrame, kNeedMoreData, kEndOfStream };

class StreamDecoder {
 public:
  explicit StreamDecoder(DecoderOptions options = {});

  void Push(std::span<const uint8_t> bytes);
  void Push(std::string_view bytes) {
    Push(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
  }
  void PushEnd() { eof_ = true; }

  // kFrame fills `out`; kNeedMoreData asks for Push (or PushEnd); kEndOfStream after the end
  // code. An error is final (returned again on every later call) unless resync is on, in which
  // case it becomes a warning and decoding goes on at the next plane start code.
  Result<DecodeEvent> Next(DecodedFrame& out);

  const std::vector<std::string>& warnings() const { return warnings_; }
  double frame_rate() const { return fps_; }
  // Frame slots so far: every decoded plane's, and the slots its skip_frames skip.
  int64_t frame_slots() const { return next_frame_index_; }
  bool stream_has_frame_rate() const { return saw_frame_rate_; }
  uint64_t bit_position() const { return pos_; }
  size_t buffered_bytes() const { return buf_.size(); }
  int64_t resync_count() const { return resyncs_; }
  int64_t dropped_warnings() const { return dropped_warnings_; }
  bool end_code_seen() const { return end_code_seen_; }

 private:
  enum class State { kObjectStart, kPlanes, kResync, kDone, kFailed };
  Result<DecodeEvent> DecodeObjectStart();
  Result<DecodeEvent> DecodePlane(DecodedFrame& out);
  Result<DecodeEvent> Resync();
  Result<DecodeEvent> Fail(Status status, uint64_t plane_start_bit);
  void Warn(std::string message);
  BitReader Reader() const;
  void Compact();
  void ApplyTiming(const PlaneHeader& h, PlaneInfo& info);
  void FinishFrame(const PlaneSymbols& symbols, DecodedFrame& out);
  void FinishBodyFrame(DecodedFrame& out) const;
  Status DecodeBodyPart(BitReader& r, AcReadVisitor& coded, const ErrorContext& ctx, PlaneHeader& header,
                        PlaneInfo& info);

  DecoderOptions options_;
  std::vector<uint8_t> buf_;
  uint64_t buf_start_byte_ = 0;  // stream offset of buf_[0]
  uint64_t pos_ = 0;             // absolute bit position of the next plane
  uint64_t need_bits_ = 0;       // do not retry before this many bits are buffered past pos_
  SkipChainProgress skip_progress_;  // a long skip chain read so far, for the retry
  bool eof_ = false;
  State state_ = State::kObjectStart;
  Status failure_;
  bool first_plane_ = true;
  bool at_start_code_ = false;  // after a resync: pos_ is the first byte of a plane start code
  uint64_t resync_from_byte_ = 0;
  uint64_t next_untried_byte_ = 0;  // resync never resumes at a start code before this byte
  uint64_t last_code_byte_ = 0;     // byte offset of the last plane start code decoded through
  int64_t resyncs_ = 0;
  bool end_code_seen_ = false;
  int64_t planes_ = 0;
  std::vector<std::string> warnings_;
  int64_t dropped_warnings_ = 0;

  CodingState state_coding_;
  BodyCodingState body_coding_;
  BodySymbols body_symbols_;
  bool face_seen_ = false;
  bool body_seen_ = false;
  bool warned_body_rate_ = false;
  VisemeParams held_viseme_;  // D's output of FAPs 1 and 2, held while they are outside the mask
  ExpressionParams held_expression_;
  PlaneSymbols symbols_;

  // Timing: time = anchor_time_ + (index - anchor_index_) / fps_.
  double fps_ = kDefaultStreamFrameRate;
  bool saw_frame_rate_ = false;
  double anchor_time_ = 0;
  int64_t anchor_index_ = 0;
  int64_t next_frame_index_ = 0;
};

struct DecodeResult {
  // BodyTrackBuilder over every frame from the first plane with body data on
  // (DecodedFrame::body); fps = that plane's rate. The stream carries no unit: angle_unit is
  // 1e-5 rad (ISO, [memory]) unless the caller knows better (fba decode --bap-angle-unit).
  BapTrack body_track;
  FapTrack track;  // TrackBuilder over every frame (options.output); fps = the first plane's rate (30 if none)
  std::vector<DecodedFrame> frames;
  std::vector<std::string> warnings;
  Status error;     // ok, or why decoding stopped (the frames before it are kept)
  bool end_code = false;
  uint64_t total_bits = 0;
};

// Decodes a whole stream held in memory.
DecodeResult DecodeStream(std::span<const uint8_t> bytes, const DecoderOptions& options = {});
inline DecodeResult DecodeStream(std::string_view bytes, const DecoderOptions& options = {}) {
  return DecodeStream(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()),
                      options);
}

}  // namespace fba::codec
