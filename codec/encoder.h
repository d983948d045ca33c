// FBA stream encoder (predictive mode), frame at a time: face planes (FAPs), body planes (BAPs,
// fba-bap.md) or face + body planes, one part's frames or both parts' frame-aligned pairs.
// Frames are buffered for one intra period so the encoder can send the smallest range codes
// that hold every value of the period (the alphabet sizes drive the bitrate); output bytes can
// be taken as they are produced.
#pragma once

#include <cstdint>
#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "codec/bit_io.h"
#include "codec/channel_plan.h"
#include "codec/coding_state.h"
#include "codec/level_choice.h"
#include "codec/plane_data.h"
#include "codec/syntax.h"
#include "fba/bap_track.h"
#include "fba/fap_track.h"
#include "fba/status.h"

namespace fba::codec {

// How the min/max sets of an intra plane are chosen.
enum class RangeChoice : uint8_t {
  kTight,     // smallest codes holding the period's intra levels and closed-loop P levels
  kFull,      // code 31 everywhere (E's API default; the "naive" stream)
  kDefaults,  // send no min/max sets; code within D's default ranges (§5.4), tracked exactly.
              // Faces only: D has no default BAP ranges (fba-bap.md §2.4).
};

struct EncoderOptions {
  // What every plane carries: kObjectMaskFaps (face planes, AddFrame), kObjectMaskBaps (body
  // planes, AddBodyFrame) or kObjectMaskFaceAndBody (both in one plane, AddFrames). One object
  // mask for the whole stream (fba-bap.md §10 item 8).
  int object_mask = kObjectMaskFaps;
  int fap_quant = 1;            // 0..31; 0 = lossless
  int bap_quant = 1;            // 0..31; 0 = unquantised (values within +-1860 only, fba-bap.md §3.3)
  // The BAP step table (fba-bap.md §6). Nothing in the stream says which: a decoder must use the
  // same one. The reference decoder's by default.
  BqpTable bqp_table = BqpTable::kReference;
  int intra_period = 1000;      // at most this many frames (the intra plane included) per intra period
  bool plane_start_codes = false;  // a plane start code before every intra plane (random access)
  RangeChoice ranges = RangeChoice::kTight;
  double fps = 25.0;            // sent in every intra plane with face data that is an access point,
                                // and in every intra plane of a body-only stream (as an integer)
  bool send_frame_rate = true;
  // A time code in every intra plane whose frame time (start_time + index / fps) is a whole
  // second; the first plane always gets one. Streams with face data only: a body-only stream
  // sends no time code (fba-bap.md §10 item 7).
  bool send_time_codes = true;
  double start_time_seconds = 0;
  // Syntax variants, for conformance coverage: type 2 instead of 1 for partial face groups; type
  // 1 with all bits set instead of type 3 for full groups (face and body).
  int partial_mask_type = kGroupMask;
  bool explicit_full_groups = false;
  // Leave out the right FAP of a left/right pair whose values are equal through an intra
  // period; D's left/right copy (§5.5) restores it. Roughly a third fewer coded FAPs on
  // symmetric tracks, but a decoder without that copy (or a .fap writer that keeps only the
  // coded mask, like E's) loses those FAPs. Off by default.
  bool mirror_pairs = false;
  // Error-bounded mode (codec/README.md): when > 0, any level whose reconstruction lies within
  // this many FAP units of a low-level value may be coded, and the cheapest under the adaptive
  // model is. Each decoded value stays within max(max_error, floor(QP_i * fap_quant / 2)) of
  // the input. 0 = the plain quantiser. The stream is standard; any decoder reads it. FAPs only.
  int max_error = 0;
  // Where a P plane's segment end would trip D's read-ahead (fba-bitstream.md §6.5), code that
  // plane intra instead (fba-bap.md §2.5, §10 item 9: verified with D); a warning remains only
  // where an intra plane has the case. false keeps the plane and only warns (E's bits).
  bool recode_read_ahead = true;
  // A P frame that would leave every coded value as the frame before it left them (every level
  // 0, face and body: values within the quantiser's bound, or --max-error, of the held ones;
  // def/init_face flags 0) is not coded: the plane before it skips it (skip_frames), and the
  // decoder holds the same values coding it would give. Costs 4 bits per 15 skipped frames
  // instead of a plane each. On by default: measured never to cost bits (codec/README.md,
  // "Static frames"). In a face + body stream a frame is skipped only when both parts are static.
  bool skip_static = true;
  std::string source_name = "<track>";  // prefix of errors ("anger.fap: frame 12: ...")
};

// Per-frame extras of the frame-at-a-time API.
struct FrameExtras {
  // Frame slots skipped after this frame (skip_frames, §1.2; D's semantics: the frames a
  // plane's count skips follow that plane). A decoder holds this frame's values through them.
  int64_t frames_to_skip = 0;
  bool force_intra = false;
};

struct EncodedPlane {
  int64_t frame = 0;        // input frame number (0-based count of AddFrame calls)
  int64_t frame_index = 0;  // frame slot including skipped frames
  int64_t frames_skipped = 0;  // slots skipped after it (FrameExtras and static frames)
  bool intra = false;
  bool start_code = false;
  uint64_t bit_offset = 0;
  uint64_t bits = 0;
};

class Encoder {
 public:
  static Result<Encoder> Create(const EncoderOptions& options);

  // Queues a frame: a face frame (object mask 1), a body frame (2), or both (3). Complete
  // intra periods are encoded as soon as they are known; an error (a value no range code can
  // represent, ...) names the FAP or BAP, frame and value.
  Status AddFrame(const FapFrame& frame, const FrameExtras& extras = {});
  Status AddBodyFrame(const BapFrame& body, const FrameExtras& extras = {});
  Status AddFrames(const FapFrame& face, const BapFrame& body, const FrameExtras& extras = {});
  // Encodes what is buffered, then the stuffing and the end code. No frames after it.
  Status Finish();

  // Complete bytes produced so far. Bytes still needed for a pending check stay behind.
  std::vector<uint8_t> TakeBytes();

  const std::vector<std::string>& warnings() const { return warnings_; }
  const std::vector<EncodedPlane>& planes() const { return planes_; }
  uint64_t bits_written() const { return out_.position(); }
  // Segment ends that D would misread (§6.5 read-ahead case); each also gives a warning.
  int read_ahead_cases() const { return read_ahead_cases_; }
  // P planes coded intra instead because their segment end would be misread (recode_read_ahead).
  int read_ahead_recodes() const { return read_ahead_recodes_; }
  // Plane start codes added so the next plane's bits cannot pose as a start or end code at
  // D's byte-aligned peek (a guard; never seen in practice).
  int emulation_start_codes() const { return emulation_start_codes_; }
  // Last P planes (before the end code or a start code) given an empty skip_frames field
  // because a plane that short would let D's peek skip it.
  int padded_planes() const { return padded_planes_; }
  // Frames not coded because skip_static found them static (each one a skipped frame slot).
  int64_t static_frames_skipped() const { return skipped_static_; }
  const EncoderOptions& options() const { return options_; }

 private:
  struct PendingFrame {
    FapFrame frame;  // what is coded: the values of the chosen levels (the input at quant 0)
    BapFrame body;
    FrameExtras extras;
    int64_t number = 0;
    FapFrame input;  // as given; every planning of the frame starts from it
    BapFrame body_input;
    bool pinned_static = false;  // planned to hold every value (skip_static skips it)
  };
  // The open intra period: how many pending frames it holds, whether it is complete, and per
  // part the level extremes the tight range choice needs (closed-loop, so they match the coding).
  struct PeriodPlan {
    size_t length = 0;
    size_t max_length = SIZE_MAX;
    bool closed = false;
    // Face: the frames' mask less the FAPs mirror_pairs leaves to D's copy; the ranges a frame
    // must fit for the period to go on; the reconstruction (low and high level).
    ChannelPlan<kNumFaps + 1> face{kFirstLowLevelFap};
    RangeState face_limits;
    Reconstruction face_recon;
    // Body: the frames' mask, the limits (code 31 for the masked BAPs), the reconstruction.
    ChannelPlan<kNumBaps + 1> body;
    BodyRanges body_limits;
    std::array<int32_t, kNumBaps + 1> body_recon{};
  };
  // Where the output stood before a period, to write the period again (recode_read_ahead).
  struct Mark {
    uint64_t bits = 0;
    size_t planes = 0, warnings = 0;
    std::vector<SegmentEnd> open_checks;
    int64_t next_frame_index = 0;
    bool first_plane = true, last_plane_had_start_code = false;
    uint64_t last_plane_start = 32;
    int read_ahead_cases = 0, emulation_start_codes = 0, padded_planes = 0;
    int64_t skipped_static = 0;
    CodingState face;
    BodyCodingState body;
  };
  explicit Encoder(const EncoderOptions& options) : options_(options), body_state_(options.bqp_table) {}
  bool has_face() const { return (options_.object_mask & kObjectMaskFaps) != 0; }
  bool has_body() const { return (options_.object_mask & kObjectMaskBaps) != 0; }
  // Levels are chosen, not just rounded, whenever a value has more than one admissible level:
  // always with max_error, and at a quantiser > 0 where a value lies half a step from two
  // levels (the step QP_i * fap_quant is even at every even quantiser; BQP * scale mostly).
  bool choosing_face_levels() const { return options_.max_error > 0 || options_.fap_quant > 0; }
  bool choosing_body_levels() const { return options_.bap_quant > 0; }
  int64_t ErrorBound(int fap) const {
    return std::max<int64_t>(plain_plan_ ? 0 : options_.max_error, steps_[static_cast<size_t>(fap)] / 2);
  }
  int64_t BodyErrorBound(int bap) const { return body_steps_[static_cast<size_t>(bap)] / 2; }
  Status AddPending(const FapFrame* face, const BapFrame* body, const FrameExtras& extras);
  Status EncodeBuffered(bool flush_all);
  Status ExtendPlan(bool flush_all);
  Status PlanFaceIntra(PendingFrame& f, bool choose);
  Status PlanBodyIntra(PendingFrame& f, bool choose);
  bool PredictedFrameFits(PendingFrame& f, bool choose_face, bool choose_body);
  // Whether the open period's next P frame may hold every coded value (the level-0 value is
  // admissible for each FAP and BAP; high-level differences 0; no def/init_face flag), and
  // holding it.
  bool MayHold(const PendingFrame& f) const;
  void HoldFrame(PendingFrame& f) const;
  bool choosing_levels() const {
    return (has_face() && choosing_face_levels()) || (has_body() && choosing_body_levels());
  }
  bool KeepCheapestLevels();
  FapMask CodedMask(const FapFrame& frame) const;
  Status EncodePeriod(bool last_of_stream, bool& rewritten);
  // Writes the planned period, skipping static frames when `skip_static`; the segment ends of
  // each plane (absolute positions) and the pending frame each plane codes go to the vectors.
  Status WritePeriod(bool last_of_stream, bool skip_static, std::vector<std::vector<SegmentEnd>>& period_ends,
                     std::vector<size_t>& plane_frames);
  bool FrameIsStatic(const PendingFrame& f) const;
  IntraFaceHeader ChooseIntraHeader(const ChannelPlan<kNumFaps + 1>& plan) const;
  IntraBodyHeader ChooseBodyHeader(const ChannelPlan<kNumBaps + 1>& plan) const;
  Status EncodePlane(const PendingFrame& f, bool intra, const IntraFaceHeader& face, const IntraBodyHeader& body,
                     int64_t frames_to_skip, BitWriter& plane, std::vector<SegmentEnd>& ends, bool empty_skip = false);
  void AppendPlane(const BitWriter& plane, std::vector<SegmentEnd>& ends, const PendingFrame& f, bool intra,
                   bool want_start_code, int64_t frames_to_skip);
  bool MayPoseAsStartCode(const BitWriter& plane, uint64_t at) const;
  Mark MarkOutput() const;
  void RollBack(const Mark& mark);
  // The first P plane of the period just written (planes_ from `first_plane`) whose segment
  // end D's read-ahead would misread, or -1.
  int64_t FirstReadAheadPlane(size_t first_plane, const std::vector<std::vector<SegmentEnd>>& ends,
                              bool last_of_stream) const;
  void CheckReadAhead(bool final);
  std::string FrameLabel(const PendingFrame& f) const;

  EncoderOptions options_;
  std::array<int64_t, kNumFaps + 1> steps_{};       // QP_i * fap_quant
  std::array<int64_t, kNumBaps + 1> body_steps_{};  // BQP * bap_pred_scale[bap_quant]
  BitWriter out_;
  CodingState state_;
  BodyCodingState body_state_;
  std::vector<PendingFrame> pending_;
  PeriodPlan plan_;
  int64_t frames_added_ = 0;
  int64_t next_frame_index_ = 0;  // frame slot of the next plane
  bool finished_ = false;
  bool replanning_ = false;  // planning values whose levels are already chosen: keep them
  bool hold_frames_ = false;  // planning holds every P frame that may keep its values (MayHold)
  bool plain_plan_ = false;   // planning as with max_error 0 (a candidate of EncodePeriod)
  bool first_plane_ = true;
  uint64_t last_plane_start_ = 32;
  bool last_plane_had_start_code_ = false;
  std::vector<SegmentEnd> open_checks_;  // segment ends whose 14 following bits are not all written
  std::vector<EncodedPlane> planes_;
  std::vector<std::string> warnings_;
  int read_ahead_cases_ = 0;
  int read_ahead_recodes_ = 0;
  int emulation_start_codes_ = 0;
  int padded_planes_ = 0;
  int64_t skipped_static_ = 0;
};

struct EncodedStream {
  std::vector<uint8_t> bytes;
  std::vector<EncodedPlane> planes;
  std::vector<std::string> warnings;
};

// Encodes a whole track; options.fps is replaced by the track's fps when `use_track_fps`.
// EncodeTrack: a face stream. EncodeBodyTrack: a body-only stream. EncodeTracks: face + body
// planes, frame i of each in plane i (the tracks must have as many frames; see
// AlignBodyToFace, codec/track_align.h).
Result<EncodedStream> EncodeTrack(const FapTrack& track, EncoderOptions options, bool use_track_fps = true);
Result<EncodedStream> EncodeBodyTrack(const BapTrack& track, EncoderOptions options, bool use_track_fps = true);
Result<EncodedStream> EncodeTracks(const FapTrack& face, const BapTrack& body, EncoderOptions options,
                                   bool use_track_fps = true);

}  // namespace fba::codec
