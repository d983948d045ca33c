// The fixed-length syntax of an fba_object_plane (fba-bitstream.md §1.2-§1.4 for the face,
// fba-bap.md §1-§2 for the body), described once. Each Visit* function walks one structure with
// a visitor V that either writes the fields (WriteVisitor) or reads them (ReadVisitor), so the
// encoder and the decoder share one description of the bit layout. The face's and the body's
// intra headers have the same shape (quant, group masks, gender, coding type, min/max sets) and
// are walked by the same functions over a PartSyntax that says how each part spells them.
//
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

#include <span>

#include "codec/bit_io.h"
#include "fba/bap_track.h"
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

// The four optional min/max sets of §1.4 (fba-bap.md §2.4), in bitstream order.
enum MinMaxSet : int { kIntraMax = 0, kIntraMin = 1, kPredMax = 2, kPredMin = 3 };
inline constexpr int kNumMinMaxSets = 4;
inline constexpr int kMaxRangeCode = 31;  // 5-bit codes
// The sets of one part, codes by parameter number (slot): FAP 3..68 or BAP 1..296.
template <size_t kSlots>
struct RangeCodeSets {
  std::array<bool, kNumMinMaxSets> present{};
  std::array<std::array<uint8_t, kSlots>, kNumMinMaxSets> codes{};  // [set][parameter number]
  bool operator==(const RangeCodeSets&) const = default;
  // Every set present at code 31: the widest ranges a 5-bit code reaches (the encoder's limits
  // while it plans an intra plane).
  static RangeCodeSets Widest() {
    RangeCodeSets sets;
    sets.present.fill(true);
    for (auto& set : sets.codes) set.fill(kMaxRangeCode);
    return sets;
  }
};
using MinMaxSets = RangeCodeSets<kNumFaps + 1>;
using BapMinMaxSets = RangeCodeSets<kNumBaps + 1>;

// Mask types (§1.3; for BAPs type 2 is illegal, fba-bap.md §2.2).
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

// The intra-only body fields (fba-bap.md §2.1) up to the body AC segment.
struct IntraBodyHeader {
  int bap_quant = 0;                               // 5 bits
  std::array<int, kNumBapGroups + 1> mask_type{};  // [group 1..24]: 0, 1 or 3
  BapMask mask;
  int suggested_gender = 0;  // stored and ignored (D); our encoder writes 0
  int coding_type = 0;       // 0 predictive, 1 DCT (unsupported)
  BapMinMaxSets minmax;
  bool operator==(const IntraBodyHeader&) const = default;
};

inline constexpr int kObjectMaskFaps = 1;
inline constexpr int kObjectMaskBaps = 2;
inline constexpr int kObjectMaskFaceAndBody = kObjectMaskFaps | kObjectMaskBaps;

// Everything of a plane before its first arithmetic-coded segment (the optional plane start
// code is handled by the stream reader/writer, since it is found by peeking): is_intra, the
// object mask, the one temporal header, and in an intra plane the intra header of the plane's
// first part: the face's when the mask has face data, else the body's. In a face + body plane
// (mask 3) the body's intra header follows the face data (fba-bap.md §1.3), so it is visited
// there, with VisitIntraBodyHeader.
struct PlaneHeader {
  bool is_intra = false;
  int object_mask = kObjectMaskFaps;  // 2 bits
  TemporalHeader temporal;
  IntraFaceHeader face;  // meaningful when is_intra and the mask has face data
  IntraBodyHeader body;  // meaningful when is_intra and the mask is body only (2)
  bool has_face() const { return (object_mask & kObjectMaskFaps) != 0; }
  bool has_body() const { return (object_mask & kObjectMaskBaps) != 0; }
  bool operator==(const PlaneHeader&) const = default;
};

// How one part spells its intra header: field names (for messages), its groups with their
// members in coding order (the mask bits), which of them the min/max walk visits (the face's
// group 1, the high-level FAPs, has no ranges), and whether mask type 2 is legal.
struct PartSyntax {
  const char* quant_name;           // "fap_quant", "bap_quant"
  const char* marker_name;          // the marker before each mask type
  const char* mask_type_name;
  const char* group_mask_name;
  const char* gender_name;
  const char* coding_type_name;
  const char* dct_message;          // why coding_type 1 is refused
  std::span<const std::span<const uint16_t>> groups;  // groups 1..n, members in coding order
  size_t first_range_group;         // 0-based index of the first group with min/max codes
  bool mask_type_2_legal;
};
const PartSyntax& FaceSyntax();
const PartSyntax& BodySyntax();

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

// Marker, mask type and (types 1 and 2) the group's mask bits, for every group of the part
// (types[1..n]). A type the part does not allow (2 for the body) fails at the type's bit.
template <class V, class Mask>
Status VisitGroupMasks(V& v, const PartSyntax& syntax, std::span<int> types, Mask& mask) {
  for (size_t g = 0; g < syntax.groups.size(); ++g) {
    FBA_RETURN_IF_ERROR(v.Marker(syntax.marker_name));
    int& type = types[g + 1];
    const uint64_t type_at = v.position();
    FBA_RETURN_IF_ERROR(v.Bits(2, type, syntax.mask_type_name));
    if (type == kGroupMaskInterpolate && !syntax.mask_type_2_legal)
      return v.FailAt(StatusCode::kBitstreamError, type_at,
                      std::string(syntax.mask_type_name) + " 2 in group " + std::to_string(g + 1) +
                          " is illegal (the reference decoder exits); expected 0, 1 or 3");
    for (const uint16_t slot : syntax.groups[g]) {
      const size_t bit = static_cast<size_t>(slot - 1);
      if (type == kGroupMask || type == kGroupMaskInterpolate) {
        bool on = mask.test(bit);
        FBA_RETURN_IF_ERROR(v.Flag(on, syntax.group_mask_name));
        mask.set(bit, on);
      } else {
        mask.set(bit, type == kGroupAll);
      }
    }
  }
  return Status::Ok();
}

// is_*_new_* flags, then each present set: the part's range groups in order, a marker before
// every 4th member counted within the group (positions 0, 4, 8, ...), a 5-bit code for each
// masked member (face §1.4: FAPs 3..68; body fba-bap.md §2.4: BAPs in coding order).
template <class V, class Mask, size_t kSlots>
Status VisitRangeCodeSets(V& v, const PartSyntax& syntax, const Mask& mask, RangeCodeSets<kSlots>& s) {
  static constexpr const char* kFlagNames[kNumMinMaxSets] = {"is_i_new_max", "is_i_new_min", "is_p_new_max",
                                                             "is_p_new_min"};
  for (int k = 0; k < kNumMinMaxSets; ++k) FBA_RETURN_IF_ERROR(v.Flag(s.present[static_cast<size_t>(k)], kFlagNames[k]));
  for (int k = 0; k < kNumMinMaxSets; ++k) {
    if (!s.present[static_cast<size_t>(k)]) continue;
    for (size_t g = syntax.first_range_group; g < syntax.groups.size(); ++g) {
      size_t j = 0;
      for (const uint16_t slot : syntax.groups[g]) {
        if (j++ % 4 == 0) FBA_RETURN_IF_ERROR(v.Marker("min/max marker_bit"));
        if (mask.test(static_cast<size_t>(slot - 1)))
          FBA_RETURN_IF_ERROR(v.Bits(5, s.codes[static_cast<size_t>(k)][slot], "min/max code"));
      }
    }
  }
  return Status::Ok();
}

template <class V>
Status VisitMinMax(V& v, const FapMask& mask, MinMaxSets& s) {
  return VisitRangeCodeSets(v, FaceSyntax(), mask, s);
}

// quant, group masks, gender, coding type (1 refused), min/max: the shape both parts share.
template <class V, class Mask, size_t kSlots>
Status VisitIntraPartHeader(V& v, const PartSyntax& syntax, int& quant, std::span<int> types, Mask& mask,
                            int& gender, int& coding_type, RangeCodeSets<kSlots>& minmax) {
  FBA_RETURN_IF_ERROR(v.Bits(5, quant, syntax.quant_name));
  FBA_RETURN_IF_ERROR(VisitGroupMasks(v, syntax, types, mask));
  FBA_RETURN_IF_ERROR(v.Bits(1, gender, syntax.gender_name));
  const uint64_t coding_type_at = v.position();
  FBA_RETURN_IF_ERROR(v.Bits(1, coding_type, syntax.coding_type_name));
  if (coding_type != 0) return v.FailAt(StatusCode::kUnsupported, coding_type_at, syntax.dct_message);
  return VisitRangeCodeSets(v, syntax, mask, minmax);
}

template <class V>
Status VisitIntraFaceHeader(V& v, IntraFaceHeader& h) {
  return VisitIntraPartHeader(v, FaceSyntax(), h.fap_quant, std::span<int>(h.mask_type), h.mask, h.suggested_gender,
                              h.coding_type, h.minmax);
}

template <class V>
Status VisitIntraBodyHeader(V& v, IntraBodyHeader& h) {
  return VisitIntraPartHeader(v, BodySyntax(), h.bap_quant, std::span<int>(h.mask_type), h.mask, h.suggested_gender,
                              h.coding_type, h.minmax);
}

template <class V>
Status VisitPlaneHeader(V& v, PlaneHeader& h) {
  FBA_RETURN_IF_ERROR(v.Flag(h.is_intra, "is_intra"));
  const uint64_t mask_at = v.position();
  FBA_RETURN_IF_ERROR(v.Bits(2, h.object_mask, "fba_object_mask"));
  if (h.object_mask == 0)
    return v.FailAt(StatusCode::kBitstreamError, mask_at, "fba_object_mask 0: a plane with neither FAPs nor BAPs");
  // One temporal header for the plane, the face's when it has face data (fba-bap.md §1.3).
  FBA_RETURN_IF_ERROR(VisitTemporalHeader(v, h.is_intra, h.temporal));
  if (!h.is_intra) return Status::Ok();
  if (h.has_face()) return VisitIntraFaceHeader(v, h.face);
  return VisitIntraBodyHeader(v, h.body);
}

// Upper bound on the bits of an intra body header (fba-bap.md §2.1: every group type 1, all
// four sets with every BAP masked), for the streaming decoder's wait before a face + body plane.
inline constexpr uint64_t kMaxIntraBodyHeaderBits =
    5 + kNumBapGroups * 3 + kNumBaps + 2 + 4 + kNumMinMaxSets * (kBapMinMaxMarkersPerSet + 5 * kNumBaps);

// Derives the mask types the encoder sends for `mask`: 0 for an empty group, 3 for a full one
// (or 1 when `explicit_full_groups`), else `partial_type` (1 or 2; the body allows only 1).
std::array<int, kNumGroups + 1> ChooseMaskTypes(const FapMask& mask, int partial_type, bool explicit_full_groups);
std::array<int, kNumBapGroups + 1> ChooseBapMaskTypes(const BapMask& mask, bool explicit_full_groups);

}  // namespace fba::codec
