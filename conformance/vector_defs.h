// The conformance vectors, defined once: the generator (tools/codec_bench/conformance_gen.cpp)
// writes them to conformance/vectors/ with manifest.csv, and tests/codec/conformance_test.cpp
// rebuilds them in memory to check the committed files byte for byte. Every track here is
// built with integer arithmetic and std::mt19937 only, so the vectors are the same on every
// platform. Streams the encoder cannot produce (D-only corner cases, broken streams) are
// written field by field with the library's bit writer, arithmetic coder and header visitor.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "codec/arith.h"
#include "codec/bit_io.h"
#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/syntax.h"
#include "fba/fap_track.h"

namespace fba::conformance {

struct Vector {
  std::string name;    // file name under conformance/vectors/
  std::string covers;  // what it exercises
  std::vector<uint8_t> bytes;
  bool must_fail = false;
  // The BAP step table the stream was made with, and must be decoded with (nothing in a stream
  // says which, fba-bap.md §6.2).
  BqpTable bqp_table = BqpTable::kReference;
};

// The body vectors (body_vector_defs.h, included at the end of this file).
inline void AppendBodyVectors(std::vector<Vector>& out);

inline FapMask MaskOf(std::initializer_list<int> faps) {
  FapMask m;
  for (int f : faps) m.set(static_cast<size_t>(f - 1));
  return m;
}
inline FapMask MaskRange(int first, int last) {
  FapMask m;
  for (int f = first; f <= last; ++f) m.set(static_cast<size_t>(f - 1));
  return m;
}

// A bounded random walk per masked FAP, steps scaled by the FAP's QP; visemes and expressions
// cycle through their ranges.
inline FapTrack WalkTrack(uint32_t seed, int frames, const FapMask& mask, int step = 3, int limit = 400) {
  std::mt19937 rng(seed);
  FapTrack t;
  t.fps = 25;
  FapFrame f;
  f.mask = mask;
  for (int i = 0; i < frames; ++i) {
    f.frame_number = i;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!f.has(fap)) continue;
      const int qp = Fap(fap).qp;
      const int bound = limit * (qp > 8 ? 16 : 1);
      int32_t& v = f.values[static_cast<size_t>(fap - 1)];
      v += (static_cast<int>(rng() % static_cast<uint32_t>(2 * step + 1)) - step) * qp;
      if (v > bound) v = bound;
      if (v < -bound) v = -bound;
    }
    if (f.has(1)) f.viseme = {(i / 3) % 15, (i / 4 + 5) % 15, (i * 5) % 64, i % 2};
    if (f.has(2)) f.expression = {(i / 8) % 7, (i * 3) % 64, (i / 5 + 2) % 7, 63 - (i * 7) % 64, i == 0 ? 1 : 0, i % 4 == 0};
    t.frames.push_back(f);
  }
  return t;
}

// Motion and holds: WalkTrack's values, frozen over [first, last] of each hold, so that the
// encoder's skip_static leaves those frames out (their viseme_def is 0; the first frame of a
// hold keeps its own flag and is coded).
inline FapTrack HoldTrack(uint32_t seed, int frames, const FapMask& mask,
                          std::initializer_list<std::pair<int, int>> holds) {
  FapTrack t = WalkTrack(seed, frames, mask);
  for (const auto& [first, last] : holds)
    for (int i = first + 1; i <= last && i < frames; ++i) {
      const int64_t number = t.frames[static_cast<size_t>(i)].frame_number;
      t.frames[static_cast<size_t>(i)] = t.frames[static_cast<size_t>(first)];
      t.frames[static_cast<size_t>(i)].frame_number = number;
      t.frames[static_cast<size_t>(i)].viseme.def = 0;
    }
  return t;
}

// The short random track of seed 1801 (found by search): its last segment ends with a long
// zero run right before the one-bit stuffing and the end code, the §6.5 read-ahead case.
inline FapTrack ReadAheadTrack(uint32_t seed = 1801, int* quant = nullptr) {
  std::mt19937 rng(seed);
  FapTrack t;
  const int frames = 2 + static_cast<int>(rng() % 4);
  FapMask m;
  const int count = 1 + static_cast<int>(rng() % 3);
  for (int i = 0; i < count; ++i) m.set(2 + rng() % 66);
  if (rng() % 3 == 0) m.set(0);
  for (int i = 0; i < frames; ++i) {
    FapFrame f;
    f.frame_number = i;
    f.mask = m;
    for (int fap = 3; fap <= kNumFaps; ++fap)
      if (f.has(fap)) f.values[static_cast<size_t>(fap - 1)] = static_cast<int>(rng() % 41) - 20;
    if (f.has(1))
      f.viseme = {static_cast<int>(rng() % 15), static_cast<int>(rng() % 15), static_cast<int>(rng() % 64),
                  static_cast<int>(rng() % 2)};
    t.frames.push_back(f);
  }
  const int q = static_cast<int>(rng() % 2);
  if (quant) *quant = q;
  return t;
}

struct EncodeJob {
  FapTrack track;
  codec::EncoderOptions options;
  std::vector<codec::FrameExtras> extras;  // per frame; empty = none
};

inline std::vector<uint8_t> Encode(const EncodeJob& job) {
  auto enc = codec::Encoder::Create(job.options);
  if (!enc.ok()) return {};
  for (size_t i = 0; i < job.track.frames.size(); ++i) {
    const codec::FrameExtras x = i < job.extras.size() ? job.extras[i] : codec::FrameExtras{};
    if (!enc->AddFrame(job.track.frames[i], x).ok()) return {};
  }
  if (!enc->Finish().ok()) return {};
  return enc->TakeBytes();
}

// Writes planes field by field, for streams the encoder will not make.
class RawStream {
 public:
  RawStream() { w_.PutBits(codec::kObjectStartCode, 32); }
  codec::BitWriter& bits() { return w_; }
  void Header(codec::PlaneHeader h) {
    codec::WriteVisitor v(w_);
    (void)codec::VisitPlaneHeader(v, h);
  }
  // One low-level segment; each symbol with its own model.
  void Segment(const std::vector<std::pair<codec::AcModel*, int>>& symbols) {
    codec::ArithCoder coder;
    coder.StartEncoding();
    for (const auto& [model, s] : symbols) coder.EncodeSymbol(w_, *model, s);
    (void)coder.FinishEncoding(w_);
  }
  std::vector<uint8_t> Finish() {
    w_.StuffToByteBoundary();
    w_.PutBits(codec::kEndCode, 32);
    return w_.TakeCompleteBytes();
  }

 private:
  codec::BitWriter w_;
};

inline codec::AcModel Uniform(int n) {
  codec::AcModel m;
  m.Reset(n, false);
  return m;
}

inline codec::PlaneHeader IntraHeader(int quant, const FapMask& mask) {
  codec::PlaneHeader h;
  h.is_intra = true;
  h.face.fap_quant = quant;
  h.face.mask = mask;
  h.face.mask_type = codec::ChooseMaskTypes(mask, codec::kGroupMask, false);
  return h;
}

// D's default-range reload (§5.4), planes of FAPs 3 and 4 at fap_quant 2 then 4:
//  1. intra with all sets: FAP 3 I max code 1 (range [0, 30]), FAP 4 all codes 0 -> 80, 0;
//  2. intra, no sets: FAP 4's I range was 0/0, so D reloads the defaults: FAP 3 +-540,
//     FAP 4 +-300 -> symbols 600, 300 give 480, 0;
//  3. intra at fap_quant 4, no sets: no reload (FAP 4 is +-300 now), the old ranges stay
//     unrescaled -> symbols 600, 301 give 60*16 = 960 and 1*8 = 8.
inline std::vector<uint8_t> DefaultReloadStream() {
  RawStream s;
  const FapMask mask = MaskOf({3, 4});
  codec::PlaneHeader h1 = IntraHeader(2, mask);
  h1.face.minmax.present = {true, true, true, true};
  h1.face.minmax.codes[codec::kIntraMax][3] = 1;
  s.Header(h1);
  codec::AcModel a = Uniform(31), b = Uniform(1);
  s.Segment({{&a, 10}, {&b, 0}});
  s.Header(IntraHeader(2, mask));
  codec::AcModel c = Uniform(1081), d = Uniform(601);
  s.Segment({{&c, 600}, {&d, 300}});
  s.Header(IntraHeader(4, mask));
  s.Segment({{&c, 600}, {&d, 301}});
  return s.Finish();
}

// FAP 47 at fap_quant 31 (step 512 * 31) with P range [0, 60]: every P plane adds 952320, so
// plane 2256 leaves the 32-bit range. No range code can be trusted to keep values sane; the
// decoder must stop cleanly.
inline std::vector<uint8_t> ImpossibleRangeStream() {
  RawStream s;
  codec::PlaneHeader h = IntraHeader(31, MaskOf({47}));
  h.face.minmax.present = {true, true, true, true};
  h.face.minmax.codes[codec::kPredMax][47] = 31;
  s.Header(h);
  codec::AcModel intra = Uniform(1);
  s.Segment({{&intra, 0}});
  codec::AcModel pred;
  pred.Reset(61, true);
  codec::PlaneHeader p;
  for (int i = 0; i < 2300; ++i) {
    s.Header(p);
    s.Segment({{&pred, 60}});
  }
  return s.Finish();
}

// An intra plane whose fba_object_coding_type is 1 (DCT), followed by filler.
inline std::vector<uint8_t> DctStream() {
  codec::BitWriter w;
  w.PutBits(codec::kObjectStartCode, 32);
  w.PutBits(0b1'01'0'0'0, 6);  // is_intra, mask 1, no frame rate, no time code, no skip
  w.PutBits(1, 5);             // fap_quant
  for (int g = 1; g <= kNumGroups; ++g) w.PutBits(g == 2 ? 0b111 : 0b100, 3);  // marker + type
  w.PutBits(0b0'1, 2);  // gender 0, coding_type 1
  w.PutBits(0xA5A5, 16);
  w.StuffToByteBoundary();
  w.PutBits(codec::kEndCode, 32);
  return w.TakeCompleteBytes();
}

inline void FlipBit(std::vector<uint8_t>& bytes, uint64_t bit) {
  bytes[bit / 8] = static_cast<uint8_t>(bytes[bit / 8] ^ (0x80u >> (bit % 8)));
}

inline std::vector<Vector> BuildVectors() {
  using codec::EncoderOptions;
  using codec::FrameExtras;
  using codec::RangeChoice;
  std::vector<Vector> out;
  auto add = [&](std::string name, std::string covers, std::vector<uint8_t> bytes, bool fail = false) {
    out.push_back({std::move(name), std::move(covers), std::move(bytes), fail});
  };
  const FapMask face = MaskRange(3, 18) | MaskRange(19, 26) | MaskRange(31, 38) | MaskRange(48, 50);

  {  // mask types 0 (groups 5, 6, 8-10 absent), 1 (groups 3, 4 partial) and 3 (groups 2, 7 full)
    EncodeJob j{WalkTrack(11, 40, MaskRange(3, 18) | MaskOf({19, 20, 23, 24, 31, 32}) | MaskRange(48, 50)), {}, {}};
    j.options.intra_period = 20;
    add("mask_types_0_1_3.fba", "mask types 0, 1 and 3; quant 1; intra period 20", Encode(j));
  }
  {  // mask type 2 for partial groups, type 1 with every bit set for full groups
    EncodeJob j{WalkTrack(12, 30, MaskRange(3, 18) | MaskOf({39, 41, 43, 44})), {}, {}};
    j.options.partial_mask_type = codec::kGroupMaskInterpolate;
    j.options.explicit_full_groups = true;
    add("mask_types_2_and_full_type_1.fba", "mask type 2; type 1 for a full group", Encode(j));
  }
  for (const int q : {0, 1, 7, 31}) {
    // Lossless codes at most +-1860: a smaller walk for quant 0.
    EncodeJob j{WalkTrack(20 + static_cast<uint32_t>(q), 60, face | MaskRange(51, 68), 3, q == 0 ? 100 : 400), {}, {}};
    j.options.fap_quant = q;
    j.options.intra_period = 25;
    add("quant_" + std::to_string(q) + ".fba", "fap_quant " + std::to_string(q) + "; FAPs 3-68 mostly; intra period 25",
        Encode(j));
  }
  for (const int q : {0, 3}) {
    EncodeJob j{WalkTrack(30 + static_cast<uint32_t>(q), 50, MaskOf({1, 2}) | MaskRange(3, 12)), {}, {}};
    j.options.fap_quant = q;
    j.options.intra_period = 16;
    add("visemes_expressions_q" + std::to_string(q) + ".fba",
        "viseme and expression segments, viseme_def/init_face/expression_def; fap_quant " + std::to_string(q), Encode(j));
  }
  {  // 29.97 frames/s (frequency offset) and a time code 01:02:03
    EncodeJob j{WalkTrack(40, 40, face), {}, {}};
    j.options.fps = 30000.0 / 1001.0;
    j.options.start_time_seconds = 3723;
    add("frame_rate_offset_time_code.fba", "frame rate 30 with frequency_offset (29.97); time code 01:02:03", Encode(j));
  }
  {  // 25 frames/s without offset; plane start codes before every intra plane; time codes each second
    EncodeJob j{WalkTrack(41, 80, face), {}, {}};
    j.options.intra_period = 25;
    j.options.plane_start_codes = true;
    add("start_codes_time_codes.fba", "plane start codes before every intra plane; frame rate 25; time codes at 1 s steps",
        Encode(j));
  }
  {  // skip_frames: 1, 14, 15 (a 15 chunk then 0), 40 (15 + 15 + 10)
    EncodeJob j{WalkTrack(42, 30, face), {}, {}};
    j.options.intra_period = 12;
    j.extras.resize(30);
    j.extras[2].frames_to_skip = 1;
    j.extras[5].frames_to_skip = 14;
    j.extras[9].frames_to_skip = 15;
    j.extras[12].frames_to_skip = 40;  // an intra plane
    j.extras[20].frames_to_skip = 3;
    add("skip_frames.fba", "skip_frames with 1, 14, 15, 40 (chunked) and 3 frames", Encode(j));
  }
  {  // the encoder's own skips (skip_static, on by default): holds of 14, 15 (a 15 chunk then 0)
     // and 39 frames, one across the intra plane at frame 50, one to the end of the stream
    EncodeJob j{HoldTrack(51, 100, face | MaskOf({1}), {{5, 19}, {25, 40}, {44, 83}, {95, 99}}), {}, {}};
    j.options.fap_quant = 2;
    j.options.intra_period = 50;
    add("skip_static.fba",
        "encoder skips static frames (skip_static): holds of 14, 15 and 39 frames, one across an intra plane, one "
        "to the end; fap_quant 2",
        Encode(j));
  }
  {  // mask change mid-stream forces intra planes
    FapTrack a = WalkTrack(43, 20, face);
    const FapTrack b = WalkTrack(44, 20, MaskRange(3, 10) | MaskOf({1}) | MaskRange(61, 68));
    a.frames.insert(a.frames.end(), b.frames.begin(), b.frames.end());
    const FapTrack c = WalkTrack(45, 15, face);
    a.frames.insert(a.frames.end(), c.frames.begin(), c.frames.end());
    EncodeJob j{a, {}, {}};
    add("mask_change.fba", "mask changes at frames 20 and 40 (intra planes forced)", Encode(j));
  }
  {  // every intra symbol at the bottom of a 3721-symbol alphabet: zero runs force stuffing
    FapTrack t;
    for (int i = 0; i < 4; ++i) {
      FapFrame f;
      f.frame_number = i;
      for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) f.set(fap, 1860 - i);
      t.frames.push_back(f);
    }
    EncodeJob j{t, {}, {}};
    j.options.fap_quant = 0;
    j.options.intra_period = 1;
    j.options.ranges = RangeChoice::kFull;
    add("zero_runs_stuffing.fba", "long zero runs in arithmetic-coded data: start-code emulation stuffing", Encode(j));
  }
  {
    EncodeJob j{WalkTrack(46, 40, face), {}, {}};
    j.options.ranges = RangeChoice::kDefaults;
    j.options.fap_quant = 2;
    add("default_ranges.fba", "no min/max sets: D's default ranges", Encode(j));
  }
  add("default_range_reload.fba", "D's reload of default ranges after FAP 4 I range 0/0; no reload otherwise",
      DefaultReloadStream());
  {
    EncodeJob j{WalkTrack(47, 60, face), {}, {}};
    j.options.ranges = RangeChoice::kFull;
    j.options.intra_period = 25;
    add("naive_code31.fba", "range code 31 everywhere (E's API default)", Encode(j));
  }
  {
    EncodeJob j{WalkTrack(48, 20, MaskOf({6, 8, 10, 19, 22, 31, 48})), {}, {}};
    add("left_right_copy.fba", "one side of left/right pairs masked: D's interpolateLR copy", Encode(j));
  }
  {
    int q = 0;
    EncodeJob j{ReadAheadTrack(1801, &q), {}, {}};
    j.options.fap_quant = q;
    j.options.recode_read_ahead = false;  // keep E's bits: the case itself is what this vector tests
    add("read_ahead.fba", "segment end followed by 22+ zeros (§6.5 read-ahead case; D misreads it)", Encode(j));
  }
  {
    EncodeJob j{WalkTrack(49, 30, face), {}, {}};
    j.options.plane_start_codes = true;
    j.options.intra_period = 10;
    std::vector<uint8_t> bytes = Encode(j);
    // Rewrite the start codes to the old values 0x00000101 / 0x00000103.
    bytes[3] = 0x01;
    for (size_t i = 4; i + 3 < bytes.size(); ++i)
      if (bytes[i] == 0 && bytes[i + 1] == 0 && bytes[i + 2] == 1 && bytes[i + 3] == 0xBB) bytes[i + 3] = 0x03;
    add("old_start_codes.fba", "old fba_object_start_code 0x101 and plane start code 0x103", bytes);
  }

  // Streams that must fail, with the error the manifest records.
  EncodeJob base{WalkTrack(50, 20, face), {}, {}};
  base.options.send_frame_rate = false;  // keeps the header layout simple: marker at bit 43
  const std::vector<uint8_t> good = Encode(base);
  {
    // The first cut after 3/5 of the stream that falls inside a plane's own bits.
    std::vector<uint8_t> b;
    for (size_t cut = good.size() * 3 / 5; cut < good.size(); ++cut) {
      b.assign(good.begin(), good.begin() + static_cast<ptrdiff_t>(cut));
      codec::StreamDecoder probe;
      probe.Push(b);
      probe.PushEnd();
      codec::DecodedFrame frame;
      Result<codec::DecodeEvent> ev = codec::DecodeEvent::kFrame;
      while (ev.ok() && *ev == codec::DecodeEvent::kFrame) ev = probe.Next(frame);
      if (!ev.ok() && ev.status().message().find("ends inside") != std::string::npos) break;
    }
    add("fail_truncated.fba", "stream cut in the middle of a plane", b, true);
  }
  {
    std::vector<uint8_t> b = good;
    b[3] = 0xB5;
    add("fail_bad_start_code.fba", "0x000001B5 instead of fba_object_start_code", b, true);
  }
  add("fail_dct.fba", "fba_object_coding_type 1 (DCT)", DctStream(), true);
  {
    std::vector<uint8_t> b = good;
    FlipBit(b, 43);  // the marker before group 1's fap_mask_type
    add("fail_marker.fba", "marker bit 0 before fap_mask_type of group 1", b, true);
  }
  add("fail_impossible_range.fba", "P range codes that drive FAP 47 out of the 32-bit range", ImpossibleRangeStream(),
      true);
  {
    std::vector<uint8_t> b = good;
    FlipBit(b, 32);  // is_intra 1 -> 0
    add("fail_p_before_intra.fba", "a predictive plane first", b, true);
  }
  {
    std::vector<uint8_t> b(good.begin(), good.end() - 4);
    add("fail_no_end_code.fba", "end code missing", b, true);
  }
  {
    // Three zero bytes inside an arithmetic-coded segment: 23+ zeros where the encoder always
    // stuffs a 1 (the first plane from the 6th on where they give the de-stuffing error).
    const codec::DecodeResult ref = codec::DecodeStream(good);
    std::vector<uint8_t> b;
    for (size_t p = 5; p < ref.frames.size(); ++p) {
      const codec::PlaneInfo& info = ref.frames[p].plane;
      b = good;
      const uint64_t at = (info.bit_offset + info.bits * 2 / 3) / 8;
      for (uint64_t k = 0; k < 3; ++k) b[at + k] = 0;
      if (codec::DecodeStream(b).error.message().find("start-code emulation") != std::string::npos) break;
    }
    add("fail_stuffing.fba", "23 zeros inside arithmetic-coded data (stuffing bit 0)", b, true);
  }
  {
    std::vector<uint8_t> b = good;
    FlipBit(b, 34);  // fba_object_mask 01 -> 00
    add("fail_object_mask_0.fba", "fba_object_mask 0: neither FAPs nor BAPs", b, true);
  }
  AppendBodyVectors(out);
  return out;
}

}  // namespace fba::conformance

#include "conformance/body_vector_defs.h"
