// The body (BAP) conformance vectors (fba-bap.md §11), defined once beside the face ones of
// vector_defs.h, which appends them to BuildVectors(). Tracks use integer arithmetic and
// std::mt19937 only; streams the encoder will not make are written with the library's syntax
// visitors and arithmetic coder.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "codec/coding_state.h"
#include "codec/encoder.h"
#include "codec/plane_data.h"
#include "codec/syntax.h"
#include "conformance/vector_defs.h"
#include "fba/bap_track.h"

namespace fba::conformance {

// A bounded random walk per masked BAP in steps of about 2 degrees (1e-5 rad: 3491) for
// rotations and of 40 for translations and extension BAPs, within +-limit (rotations) or
// +-limit / 100.
inline BapTrack BodyWalk(uint32_t seed, int frames, const BapMask& mask, int32_t limit = 150000) {
  std::mt19937 rng(seed);
  BapTrack t;
  t.fps = 25;
  BapFrame f;
  for (int i = 0; i < frames; ++i) {
    f.frame_number = i;
    for (int bap = 1; bap <= kNumBaps; ++bap) {
      if (!mask.test(static_cast<size_t>(bap - 1))) continue;
      const bool rotation = Bap(bap).kind == BapKind::kRotation;
      const int32_t step = rotation ? 3491 : 40;
      const int32_t bound = rotation ? limit : limit / 100;
      int32_t v = f.value(bap) + (static_cast<int32_t>(rng() % 5) - 2) * step + static_cast<int32_t>(rng() % 7) - 3;
      f.set(bap, std::clamp(v, -bound, bound));
    }
    t.frames.push_back(f);
  }
  return t;
}

// BodyWalk's values, frozen over [first, last] of each hold (skip_static leaves them out).
inline BapTrack BodyHolds(uint32_t seed, int frames, const BapMask& mask, std::initializer_list<std::pair<int, int>> holds) {
  BapTrack t = BodyWalk(seed, frames, mask);
  for (const auto& [first, last] : holds)
    for (int i = first + 1; i <= last && i < frames; ++i) {
      const int64_t number = t.frames[static_cast<size_t>(i)].frame_number;
      t.frames[static_cast<size_t>(i)] = t.frames[static_cast<size_t>(first)];
      t.frames[static_cast<size_t>(i)].frame_number = number;
    }
  return t;
}

// Groups 1 (type 3), 2, 6, 19 and 20 (type 1) and the rest absent (type 0).
inline BapMask EveryBapMaskType() { return BapMaskRange(1, 3) | BapMaskOf({4, 14, 32, 38, 42, 181, 184, 186, 190, 208}); }
// VREng's arms and head (hi.bap, bye.bap): groups that interleave in coding order (§11 item 5).
inline BapMask VrengArms() { return BapMaskRange(32, 39) | BapMaskRange(42, 47) | BapMaskRange(69, 71) | BapMaskRange(184, 186); }

struct BodyEncodeJob {
  FapTrack face;  // empty for a body-only stream
  BapTrack body;
  codec::EncoderOptions options;
  std::vector<codec::FrameExtras> extras;  // per frame; empty = none
};

inline std::vector<uint8_t> EncodeBody(BodyEncodeJob job) {
  job.options.object_mask = job.face.frames.empty() ? codec::kObjectMaskBaps : codec::kObjectMaskFaceAndBody;
  auto enc = codec::Encoder::Create(job.options);
  if (!enc.ok()) return {};
  for (size_t i = 0; i < job.body.frames.size(); ++i) {
    const codec::FrameExtras x = i < job.extras.size() ? job.extras[i] : codec::FrameExtras{};
    const Status st = job.face.frames.empty() ? enc->AddBodyFrame(job.body.frames[i], x)
                                              : enc->AddFrames(job.face.frames[i], job.body.frames[i], x);
    if (!st.ok()) return {};
  }
  if (!enc->Finish().ok()) return {};
  return enc->TakeBytes();
}

// Writes a stream plane by plane with the codec's own state, for plane sequences the encoder
// will not make (mixed object masks, missing ranges, mask type 2).
// The start code, the raw bits and Finish() are RawStream's.
class BodyRawStream : public RawStream {
 public:
  // One plane of `object_mask` from `face` and `body` (the parts it carries). Intra planes take
  // the given intra headers (written as they are); P planes code against the parts' states.
  void Plane(bool intra, int object_mask, const FapFrame& face, const codec::IntraFaceHeader& face_header,
             const BapFrame& body, const codec::IntraBodyHeader& body_header) {
    codec::PlaneHeader h;
    h.is_intra = intra;
    h.object_mask = object_mask;
    if (intra && (object_mask & codec::kObjectMaskFaps)) h.face = face_header;
    if (intra && object_mask == codec::kObjectMaskBaps) h.body = body_header;
    codec::WriteVisitor fixed(bits());
    (void)codec::VisitPlaneHeader(fixed, h);
    codec::AcWriteVisitor coded(bits(), nullptr);
    if (object_mask & codec::kObjectMaskFaps) {
      if (intra) face_.ApplyIntraHeader(face_header);
      codec::PlaneSymbols symbols{};  // a value no range holds leaves its symbol 0, not garbage
      (void)codec::FrameToSymbols(face, intra, face_, symbols, "");
      (void)codec::VisitPlaneData(coded, face_.mask, face_.low.active, intra, face_.models, symbols);
    }
    if (object_mask & codec::kObjectMaskBaps) {
      if (intra) {
        if (object_mask & codec::kObjectMaskFaps) {
          codec::IntraBodyHeader written = body_header;
          (void)codec::VisitIntraBodyHeader(fixed, written);
        }
        body_.ApplyIntraHeader(body_header);
      }
      codec::BodySymbols symbols{};  // fail_body_missing_ranges: BAP 40 has no ranges, its symbol stays 0
      (void)codec::BodyFrameToSymbols(body, intra, body_, symbols, "");
      (void)codec::VisitBodyData(coded, body_.active(), intra, body_.models, symbols);
    }
  }
 private:
  codec::CodingState face_;
  codec::BodyCodingState body_;
};

// An intra body header for `mask` with all four sets at code `code`.
inline codec::IntraBodyHeader BodyHeader(int bap_quant, const BapMask& mask, int code = 31) {
  codec::IntraBodyHeader h;
  h.bap_quant = bap_quant;
  h.mask = mask;
  h.mask_type = codec::ChooseBapMaskTypes(mask, false);
  h.minmax.present = {true, true, true, true};
  for (auto& set : h.minmax.codes) set.fill(static_cast<uint8_t>(code));
  return h;
}
inline codec::IntraFaceHeader FaceHeader(int fap_quant, const FapMask& mask) {
  codec::IntraFaceHeader h;
  h.fap_quant = fap_quant;
  h.mask = mask;
  h.mask_type = codec::ChooseMaskTypes(mask, codec::kGroupMask, false);
  h.minmax = codec::MinMaxSets::Widest();
  return h;
}

// fba-bap.md §1.4: masks 3, 1, 2 in one stream. An intra face + body plane, P face-only, P
// body-only (predicted from the face + body plane), an intra face-only plane (which leaves the
// body alone), P face + body, P body-only.
inline std::vector<uint8_t> MixedMaskStream() {
  const FapTrack face = WalkTrack(60, 6, MaskRange(3, 12) | MaskOf({48}));
  const BapTrack body = BodyWalk(61, 6, VrengArms());
  const codec::IntraFaceHeader fh = FaceHeader(1, face.frames[0].mask);
  const codec::IntraBodyHeader bh = BodyHeader(1, body.frames[0].mask);
  BodyRawStream s;
  const int masks[6] = {3, 1, 2, 1, 3, 2};
  const bool intra[6] = {true, false, false, true, false, false};
  for (int i = 0; i < 6; ++i) s.Plane(intra[i], masks[i], face.frames[static_cast<size_t>(i)], fh,
                                      body.frames[static_cast<size_t>(i)], bh);
  return s.Finish();
}

// An intra body plane whose group 3 has mask type 2 (illegal for BAPs, fba-bap.md §2.2).
inline std::vector<uint8_t> BodyMaskType2Stream() {
  codec::BitWriter w;
  w.PutBits(codec::kObjectStartCode, 32);
  w.PutBits(0b1'10'0'0'0, 6);  // is_intra, mask 2, no frame rate, no time code, no skip
  w.PutBits(1, 5);             // bap_quant
  for (int g = 1; g <= kNumBapGroups; ++g) w.PutBits(g == 3 ? 0b110 : 0b100, 3);  // marker + type
  w.PutBits(0xA5A5, 16);
  w.StuffToByteBoundary();
  w.PutBits(codec::kEndCode, 32);
  return w.TakeCompleteBytes();
}

// An intra body plane with coding_type 1 (DCT), followed by filler.
inline std::vector<uint8_t> BodyDctStream() {
  codec::BitWriter w;
  w.PutBits(codec::kObjectStartCode, 32);
  w.PutBits(0b1'10'0'0'0, 6);
  w.PutBits(1, 5);
  for (int g = 1; g <= kNumBapGroups; ++g) w.PutBits(g == 6 ? 0b111 : 0b100, 3);
  w.PutBits(0b0'1, 2);  // gender 0, coding_type 1
  w.PutBits(0xA5A5, 16);
  w.StuffToByteBoundary();
  w.PutBits(codec::kEndCode, 32);
  return w.TakeCompleteBytes();
}

// Two intra body planes: the first sends the ranges of BAPs 32-39 only; the second masks 40 too
// without sending any set, so BAP 40's ranges were never transmitted (fba-bap.md §2.4).
inline std::vector<uint8_t> MissingRangesStream() {
  const BapTrack body = BodyWalk(62, 2, BapMaskRange(32, 40));
  BodyRawStream s;
  BapFrame first = body.frames[0];
  first.clear(40);
  s.Plane(true, codec::kObjectMaskBaps, FapFrame{}, {}, first, BodyHeader(1, first.mask));
  codec::IntraBodyHeader second = BodyHeader(1, body.frames[1].mask);
  second.minmax.present = {};
  s.Plane(true, codec::kObjectMaskBaps, FapFrame{}, {}, body.frames[1], second);
  return s.Finish();
}

inline void AppendBodyVectors(std::vector<Vector>& out) {
  using codec::RangeChoice;
  auto add = [&](std::string name, std::string covers, std::vector<uint8_t> bytes, bool fail = false,
                 BqpTable table = BqpTable::kReference) {
    out.push_back({std::move(name), std::move(covers), std::move(bytes), fail, table});
  };
  {
    BodyEncodeJob j{{}, BodyWalk(70, 40, EveryBapMaskType()), {}, {}};
    j.options.intra_period = 20;
    add("body_mask_types_0_1_3.fba", "body only (object mask 2); bap mask types 0, 1 and 3; intra period 20",
        EncodeBody(j));
  }
  {
    BodyEncodeJob j{{}, BodyWalk(71, 30, BapMaskRange(32, 47) | BapMaskRange(181, 186)), {}, {}};
    j.options.explicit_full_groups = true;
    add("body_full_group_type_1.fba", "body: bap mask type 1 with every bit set for full groups", EncodeBody(j));
  }
  for (const int q : {0, 1, 4, 31}) {
    // bap_quant 0 is unquantised with ranges of +-1860: a small walk of VREng's arms.
    const BapMask mask = q == 0 ? VrengArms() : BapMaskRange(1, 186);
    BodyEncodeJob j{{}, BodyWalk(72 + static_cast<uint32_t>(q), 50, mask, q == 0 ? 1500 : 150000), {}, {}};
    j.options.bap_quant = q;
    j.options.intra_period = 25;
    add("body_quant_" + std::to_string(q) + ".fba",
        "body: bap_quant " + std::to_string(q) + (q == 0 ? "; VREng's arms, within +-1500" : "; all 186 standard BAPs") +
            "; intra period 25",
        EncodeBody(j));
  }
  {
    BodyEncodeJob j{{}, BodyWalk(76, 30, BapMaskRange(187, 296), 90000), {}, {}};
    add("body_extension_baps.fba", "body: the 110 extension BAPs (BQP 1, values within +-900)", EncodeBody(j));
  }
  {
    // Rotations within the standard table's +-119071 (BQP 64).
    BodyEncodeJob j{{}, BodyWalk(77, 40, VrengArms() | BapMaskOf({181, 182, 183, 123, 124}), 110000), {}, {}};
    j.options.bqp_table = BqpTable::kStandard;
    j.options.intra_period = 20;
    add("body_standard_table.fba",
        "body: the disabled 'standard' BQP table (decode with it: manifest column bqp_table); BAPs 123-124 and 181-183",
        EncodeBody(j), false, BqpTable::kStandard);
  }
  {
    BodyEncodeJob j{{}, BodyWalk(78, 40, VrengArms() | BapMaskOf({123, 124, 181, 182, 183})), {}, {}};
    j.options.intra_period = 20;
    add("body_reference_table.fba", "body: the reference decoder's BQP table (181-183 step 2, 123-124 step 512)",
        EncodeBody(j));
  }
  {
    BodyEncodeJob j{{}, BodyWalk(79, 60, VrengArms()), {}, {}};
    j.options.intra_period = 15;
    j.options.plane_start_codes = true;
    j.options.fps = 15;
    j.extras.resize(60);
    j.extras[3].frames_to_skip = 1;
    j.extras[14].frames_to_skip = 15;  // the last plane of a period
    j.extras[30].frames_to_skip = 40;  // an intra plane: 15 + 15 + 10
    add("body_skips_start_codes.fba",
        "body: skip_frames 1, 15, 40; plane start codes before every intra plane; the frame rate (15) in each",
        EncodeBody(j));
  }
  {
    // A mask change, then an empty mask (all groups type 0: the segment is "01") and short P
    // planes at the end, which D would jump before the end code without the encoder's padding
    // (fba-bap.md §1.5).
    BapTrack t = BodyWalk(80, 30, VrengArms());
    for (size_t i = 10; i < 20; ++i) t.frames[i].clear(40);
    for (size_t i = 22; i < 30; ++i) {
      t.frames[i].mask.reset();
      t.frames[i].values.fill(0);
    }
    BodyEncodeJob j{{}, t, {}, {}};
    j.options.skip_static = false;  // the empty planes are what this vector is about: code them
    add("body_mask_change_empty.fba", "body: mask changes (intra planes), an empty mask, short P planes before the end",
        EncodeBody(j));
  }
  {
    // 13 000 P planes of one BAP with code 31 (3721 P symbols): its P model's total reaches
    // 16383 and is halved (§3.2).
    BapTrack t = BodyWalk(81, 13001, BapMaskOf({184}));
    BodyEncodeJob j{{}, t, {}, {}};
    j.options.intra_period = 20000;
    j.options.ranges = RangeChoice::kFull;
    j.options.skip_static = false;  // every frame a P plane: the model must see 13 000 symbols
    add("body_long_p_run.fba", "body: 13000 P planes of BAP 184 at code 31, the P model halved at 16383",
        EncodeBody(j));
  }
  {
    // skip_static on body planes: holds of 14, 15 and 39 frames (one across an intra plane, one
    // to the end) are skipped by the plane before them.
    BodyEncodeJob j{{}, BodyHolds(86, 100, VrengArms(), {{10, 24}, {40, 55}, {60, 99}}), {}, {}};
    j.options.intra_period = 50;
    j.options.bap_quant = 2;
    add("body_skip_static.fba",
        "body: skip_static skips held body frames: holds of 14, 15 and 39 frames, one across an intra plane, one to "
        "the end; bap_quant 2",
        EncodeBody(j));
  }
  {
    // Face + body: a frame is skipped only where both parts hold (frames 31-45); where only
    // the body holds (11-25) every plane is coded.
    FapTrack face = HoldTrack(87, 60, MaskRange(3, 18), {{30, 45}});
    BodyEncodeJob j{face, BodyHolds(88, 60, VrengArms(), {{10, 25}, {30, 45}}), {}, {}};
    j.options.intra_period = 100;
    add("face_body_skip_static.fba",
        "face + body: skip_static skips a frame only where both parts hold (frames 31-45, not 11-25)", EncodeBody(j));
  }
  {
    BodyEncodeJob j{WalkTrack(82, 40, MaskRange(3, 18) | MaskRange(48, 50) | MaskOf({1})), BodyWalk(83, 40, VrengArms()),
                    {}, {}};
    j.options.intra_period = 10;
    add("face_body.fba", "face + body planes (object mask 3): one temporal header, body after the face rewind",
        EncodeBody(j));
  }
  {
    BodyEncodeJob j{WalkTrack(84, 50, MaskRange(19, 38)), BodyWalk(85, 50, EveryBapMaskType()), {}, {}};
    j.options.intra_period = 20;
    j.options.plane_start_codes = true;
    j.options.fap_quant = 4;
    j.options.bap_quant = 4;
    j.extras.resize(50);
    j.extras[5].frames_to_skip = 2;
    add("face_body_start_codes.fba", "face + body: plane start codes, time codes, skip_frames, quants 4", EncodeBody(j));
  }
  add("body_mixed_masks.fba", "object masks 3, 1, 2 in one stream; a body P plane after a face-only intra plane",
      MixedMaskStream());

  // Must fail.
  add("fail_body_mask_type_2.fba", "bap_mask_type 2 (illegal for BAPs)", BodyMaskType2Stream(), true);
  add("fail_body_dct.fba", "body coding_type 1 (DCT)", BodyDctStream(), true);
  add("fail_body_missing_ranges.fba", "a masked BAP whose min/max ranges were never sent", MissingRangesStream(), true);
  const std::vector<uint8_t> good = EncodeBody({{}, BodyWalk(86, 20, VrengArms()), {}, {}});
  {
    // The first cut after half the stream that falls inside a body segment.
    std::vector<uint8_t> b;
    for (size_t cut = good.size() / 2; cut < good.size(); ++cut) {
      b.assign(good.begin(), good.begin() + static_cast<ptrdiff_t>(cut));
      const codec::DecodeResult r = codec::DecodeStream(b);
      if (r.error.message().find("ends inside the arithmetic-coded segment") != std::string::npos) break;
    }
    add("fail_body_truncated.fba", "a body stream cut inside a body segment", b, true);
  }
  {
    std::vector<uint8_t> b = good;
    FlipBit(b, 32);  // is_intra 1 -> 0
    add("fail_body_p_first.fba", "a predictive body plane first", b, true);
  }
  {
    // An intra face-only plane, then a P face + body plane: the body was never intra coded.
    BodyRawStream s;
    const FapTrack face = WalkTrack(87, 2, MaskRange(3, 10));
    s.Plane(true, codec::kObjectMaskFaps, face.frames[0], FaceHeader(1, face.frames[0].mask), {}, {});
    s.bits().PutBits(0b0'11'0, 4);  // is_intra 0, mask 3, no skip: D would use body models it never built
    s.bits().PutBits(0xFFFF, 16);
    add("fail_body_p_before_body_intra.fba", "a P face + body plane after a face-only intra plane", s.Finish(), true);
  }
}

}  // namespace fba::conformance
