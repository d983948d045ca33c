// The fixed-length syntax of an fba_object_plane (fba-bitstream.md §1.2-§1.4), described once.
// Each Visit* function walks one structure with a visitor V that either writes the fields
// (WriteVisitor) or reads them (ReadVisitor), so the encoder and the decoder share one
// description of the bit layout:
//
//   v.Bits(n, field, name)   n-bit unsigned field (written from / read into `field`)
//   v.Flag(field, name)      1-bit boolean
//   v.Marker(name)           marker_bit, always 1
//   v.FailAt(code, bit, msg) a syntax error about the field that starts at `bit`
//   v.position()             the current bit position
//   V::kReading              true for the reader (for derived fields only)
#pragma once

#include <array>
#include <cstdint>
#include <climits>
#include <string>

#include "codec/bit_io.h"
#include "fba/fap_track.h"
#include "fba/status.h"

namespace fba::codec {

// §1.2 temporal header. The frame rate and time code exist only in intra planes.
struct TemporalHeader {
  bool has_frame_rate = false;
  int frame_rate = 0;        // 8 bits
  int rate_sixteenths = 0;   // "seconds", 4 bits: frame rate += seconds / 16
  int frequency_offset = 0;  // 1 bit: frame rate *= 1000 / 1001
  bool has_time_code = false;
  int time_code_hours = 0;    // 5 bits
  int time_code_minutes = 0;  // 6 bits
  int time_code_seconds = 0;  // 6 bits
  bool skip_frames = false;
  int64_t frames_to_skip = 0;  // sum of the 4-bit chunks
  bool operator==(const TemporalHeader&) const = default;
};

// The four optional min/max sets of §1.4, in bitstream order.
enum MinMaxSet : int { kIntraMax = 0, kIntraMin = 1, kPredMax = 2, kPredMin = 3 };
inline constexpr int kNumMinMaxSets = 4;
inline constexpr int kMaxRangeCode = 31;  // 5-bit codes
struct MinMaxSets {
  std::array<bool, kNumMinMaxSets> present{};
  std::array<std::array<uint8_t, kNumFaps + 1>, kNumMinMaxSets> codes{};  // [set][FAP number]
  bool operator==(const MinMaxSets&) const = default;
};

// Mask types (§1.3).
enum MaskType : int { kGroupAbsent = 0, kGroupMask = 1, kGroupMaskInterpolate = 2, kGroupAll = 3 };

// The intra-only face fields (§1.3) up to the coded data.
struct IntraFaceHeader {
  int fap_quant = 0;                           // 5 bits
  std::array<int, kNumGroups + 1> mask_type{};  // [group 1..10]
  FapMask mask;
  int suggested_gender = 0;
  int coding_type = 0;  // 0 predictive, 1 DCT (unsupported)
  MinMaxSets minmax;
  bool operator==(const IntraFaceHeader&) const = default;
};

inline constexpr int kObjectMaskFaps = 1;
inline constexpr int kObjectMaskBaps = 2;

// Everything of a plane before its first arithmetic-coded segment (the optional plane start
// code is handled by the stream reader/writer, since it is found by peeking).
struct PlaneHeader {
  bool is_intra = false;
  int object_mask = kObjectMaskFaps;  // 2 bits
  TemporalHeader temporal;
  IntraFaceHeader face;  // meaningful when is_intra
  bool operator==(const PlaneHeader&) const = default;
};

// The fixed-length fields that follow the high-level segments (§1.6).
struct HighLevelFlags {
  int viseme_def = 0;
  int init_face = 0;
  int expression_def = 0;
  bool operator==(const HighLevelFlags&) const = default;
};

// Frame rate of a temporal header with is_frame_rate: frame_rate + seconds/16, times 1000/1001
// when frequency_offset is set (in floating point, not D's integer arithmetic, §10.5).
double FrameRateOf(const TemporalHeader& h);
// The representable frame rate nearest to `fps` (with or without frequency offset; exact
// values preferred). Fails for fps <= 0 or beyond 255 + 15/16.
Status SetFrameRate(double fps, TemporalHeader& h);

// Upper bound on number_of_frames_to_skip accepted by the reader (a guard against a stream
// of 0xF chunks; about 4.5 days at 30 frames/s).
inline constexpr int64_t kMaxFramesToSkip = int64_t{1} << 24;

// Where a reader is, for error messages: "<source>: bit <n> (plane <p>): <what>".
struct ErrorContext {
  const std::string* source = nullptr;
  int64_t plane = 0;
};
Status ErrorAt(StatusCode code, const ErrorContext& ctx, uint64_t bit, const std::string& what);

// ---------------------------------------------------------------------------------------
// Visitors

class WriteVisitor {
 public:
  static constexpr bool kReading = false;
  explicit WriteVisitor(BitWriter& out) : out_(out) {}
  Status Bits(int count, int& field, const char* name);
  Status Bits(int count, uint8_t& field, const char* name) {
    int v = field;
    return Bits(count, v, name);
  }
  Status Flag(bool& field, const char*) {
    out_.PutBit(field ? 1u : 0u);
    return Status::Ok();
  }
  Status Marker(const char*) {
    out_.PutBit(1);
    return Status::Ok();
  }
  Status Fail(StatusCode code, const std::string& message) const { return {code, "encoder: " + message}; }
  Status FailAt(StatusCode code, uint64_t, const std::string& message) const { return Fail(code, message); }
  uint64_t position() const { return out_.position(); }
  int64_t ResumeSkipChain() { return 0; }
  void NoteSkipChain(int64_t) {}

 private:
  BitWriter& out_;
};

// How far a reader got through a skip_frames chunk chain: where the chain's chunks start, the
// position after the last complete run of 15s, and their sum. Lets a streaming reader that
// ran out of input resume in O(1) instead of rescanning a chain of up to 2^24 / 15 chunks.
struct SkipChainProgress {
  uint64_t chain_start = UINT64_MAX;
  uint64_t resume_at = 0;
  int64_t total = 0;
};

class ReadVisitor {
 public:
  static constexpr bool kReading = true;
  ReadVisitor(BitReader& in, const ErrorContext& ctx, SkipChainProgress* skip = nullptr)
      : in_(in), ctx_(ctx), skip_(skip) {}
  int64_t ResumeSkipChain() {
    if (!skip_) return 0;
    if (skip_->chain_start != in_.position()) {
      *skip_ = {in_.position(), in_.position(), 0};
      return 0;
    }
    in_.Seek(skip_->resume_at);
    return skip_->total;
  }
  void NoteSkipChain(int64_t total) {
    if (!skip_) return;
    skip_->resume_at = in_.position();
    skip_->total = total;
  }
  Status Bits(int count, int& field, const char* name) {
    if (in_.remaining() < static_cast<uint64_t>(count)) [[unlikely]]
      return EndsInside(name);
    field = static_cast<int>(in_.ReadBits(count));
    return Status::Ok();
  }
  Status Bits(int count, uint8_t& field, const char* name) {
    int v = 0;
    FBA_RETURN_IF_ERROR(Bits(count, v, name));
    field = static_cast<uint8_t>(v);
    return Status::Ok();
  }
  Status Flag(bool& field, const char* name) {
    int v = 0;
    FBA_RETURN_IF_ERROR(Bits(1, v, name));
    field = v != 0;
    return Status::Ok();
  }
  Status Marker(const char* name) {
    const uint64_t at = in_.position();
    int v = 0;
    FBA_RETURN_IF_ERROR(Bits(1, v, name));
    if (v != 1) return ErrorAt(StatusCode::kBitstreamError, ctx_, at, std::string(name) + " is 0, expected 1");
    return Status::Ok();
  }
  Status Fail(StatusCode code, const std::string& message) const {
    return ErrorAt(code, ctx_, in_.position(), message);
  }
  Status FailAt(StatusCode code, uint64_t bit, const std::string& message) const {
    return ErrorAt(code, ctx_, bit, message);
  }
  uint64_t position() const { return in_.position(); }

 private:
  // Out of line, so that Bits stays small enough to inline into every structure's reader.
  [[gnu::cold, gnu::noinline]] Status EndsInside(const char* name) const;
  BitReader& in_;
  const ErrorContext& ctx_;
  SkipChainProgress* skip_;
};

// ---------------------------------------------------------------------------------------
// Structure descriptions

template <class V>
Status VisitTemporalHeader(V& v, bool is_intra, TemporalHeader& h) {
  if (is_intra) {
    FBA_RETURN_IF_ERROR(v.Flag(h.has_frame_rate, "is_frame_rate"));
    if (h.has_frame_rate) {
      FBA_RETURN_IF_ERROR(v.Bits(8, h.frame_rate, "frame_rate"));
      FBA_RETURN_IF_ERROR(v.Bits(4, h.rate_sixteenths, "seconds (frame rate fraction)"));
      FBA_RETURN_IF_ERROR(v.Bits(1, h.frequency_offset, "frequency_offset"));
    }
    FBA_RETURN_IF_ERROR(v.Flag(h.has_time_code, "is_time_code"));
    if (h.has_time_code) {
      FBA_RETURN_IF_ERROR(v.Bits(5, h.time_code_hours, "time_code_hours"));
      FBA_RETURN_IF_ERROR(v.Bits(6, h.time_code_minutes, "time_code_minutes"));
      FBA_RETURN_IF_ERROR(v.Marker("time code marker_bit"));
      FBA_RETURN_IF_ERROR(v.Bits(6, h.time_code_seconds, "time_code_seconds"));
    }
  }
  FBA_RETURN_IF_ERROR(v.Flag(h.skip_frames, "skip_frames"));
  if (h.skip_frames) {
    // Chunks of 4 bits, summed; another follows while a chunk is 15. The writer splits
    // frames_to_skip the same way (15, 15, ..., remainder < 15).
    // A reader that ran out of input inside a long chain resumes after the chunks it has
    // already summed (see SkipChainProgress) instead of rescanning them.
    int64_t remaining = V::kReading ? 0 : h.frames_to_skip;
    int64_t total = v.ResumeSkipChain();
    for (;;) {
      int chunk = V::kReading ? 0 : static_cast<int>(remaining < 15 ? remaining : 15);
      FBA_RETURN_IF_ERROR(v.Bits(4, chunk, "number_of_frames_to_skip"));
      total += chunk;
      remaining -= chunk;
      if (total > kMaxFramesToSkip)
        return v.Fail(StatusCode::kBitstreamError, "number_of_frames_to_skip exceeds " +
                                                       std::to_string(kMaxFramesToSkip));
      if (chunk < 15) break;
      v.NoteSkipChain(total);
    }
    h.frames_to_skip = total;
  } else {
    h.frames_to_skip = 0;
  }
  return Status::Ok();
}

// Marker, mask type and (types 1 and 2) the group's mask bits, for groups 1..10.
template <class V>
Status VisitFapMasks(V& v, IntraFaceHeader& h) {
  for (const FapGroupInfo& g : AllFapGroups()) {
    FBA_RETURN_IF_ERROR(v.Marker("marker_bit before fap_mask_type"));
    int& type = h.mask_type[static_cast<size_t>(g.number)];
    FBA_RETURN_IF_ERROR(v.Bits(2, type, "fap_mask_type"));
    for (int fap = g.first_fap; fap <= g.last_fap; ++fap) {
      const size_t bit = static_cast<size_t>(fap - 1);
      if (type == kGroupMask || type == kGroupMaskInterpolate) {
        bool on = h.mask.test(bit);
        FBA_RETURN_IF_ERROR(v.Flag(on, "fap_group_mask"));
        h.mask.set(bit, on);
      } else {
        h.mask.set(bit, type == kGroupAll);
      }
    }
  }
  return Status::Ok();
}

// is_*_new_* flags, then each present set: FAPs 3..68, a marker before every 4th FAP counted
// within the group (j reset at each group's first FAP), a 5-bit code for each masked FAP.
template <class V>
Status VisitMinMax(V& v, const FapMask& mask, MinMaxSets& s) {
  static constexpr const char* kFlagNames[kNumMinMaxSets] = {"is_i_new_max", "is_i_new_min", "is_p_new_max",
                                                             "is_p_new_min"};
  for (int k = 0; k < kNumMinMaxSets; ++k) FBA_RETURN_IF_ERROR(v.Flag(s.present[static_cast<size_t>(k)], kFlagNames[k]));
  for (int k = 0; k < kNumMinMaxSets; ++k) {
    if (!s.present[static_cast<size_t>(k)]) continue;
    for (int group = 2; group <= kNumGroups; ++group) {
      const FapGroupInfo& g = FapGroup(group);
      for (int fap = g.first_fap, j = 0; fap <= g.last_fap; ++fap, ++j) {
        if (j % 4 == 0) FBA_RETURN_IF_ERROR(v.Marker("min/max marker_bit"));
        if (mask.test(static_cast<size_t>(fap - 1)))
          FBA_RETURN_IF_ERROR(v.Bits(5, s.codes[static_cast<size_t>(k)][static_cast<size_t>(fap)], "min/max code"));
      }
    }
  }
  return Status::Ok();
}

template <class V>
Status VisitIntraFaceHeader(V& v, IntraFaceHeader& h) {
  FBA_RETURN_IF_ERROR(v.Bits(5, h.fap_quant, "fap_quant"));
  FBA_RETURN_IF_ERROR(VisitFapMasks(v, h));
  FBA_RETURN_IF_ERROR(v.Bits(1, h.suggested_gender, "fba_suggested_gender"));
  const uint64_t coding_type_at = v.position();
  FBA_RETURN_IF_ERROR(v.Bits(1, h.coding_type, "fba_object_coding_type"));
  if (h.coding_type != 0)
    return v.FailAt(StatusCode::kUnsupported, coding_type_at,
                  "fba_object_coding_type 1 (DCT/segment coding) is not supported; only predictive coding is");
  return VisitMinMax(v, h.mask, h.minmax);
}

template <class V>
Status VisitPlaneHeader(V& v, PlaneHeader& h) {
  FBA_RETURN_IF_ERROR(v.Flag(h.is_intra, "is_intra"));
  const uint64_t mask_at = v.position();
  FBA_RETURN_IF_ERROR(v.Bits(2, h.object_mask, "fba_object_mask"));
  if (h.object_mask & kObjectMaskBaps)
    return v.FailAt(StatusCode::kUnsupported, mask_at,
                    "fba_object_mask " + std::to_string(h.object_mask) +
                        " carries body (BAP) data, which is not supported");
  if (h.object_mask == 0)
    return v.FailAt(StatusCode::kBitstreamError, mask_at, "fba_object_mask 0: a plane with neither FAPs nor BAPs");
  FBA_RETURN_IF_ERROR(VisitTemporalHeader(v, h.is_intra, h.temporal));
  if (h.is_intra) FBA_RETURN_IF_ERROR(VisitIntraFaceHeader(v, h.face));
  return Status::Ok();
}

// Derives the mask types the encoder sends for `mask`: 0 for an empty group, 3 for a full one
// (or 1 when `explicit_full_groups`), else `partial_type` (1 or 2).
std::array<int, kNumGroups + 1> ChooseMaskTypes(const FapMask& mask, int partial_type, bool explicit_full_groups);

}  // namespace fba::codec
