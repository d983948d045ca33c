// The committed conformance vectors (conformance/vectors/*.fba, conformance/manifest.csv):
// every stream's md5, its decoded .fap md5 or its exact error, and the definitions in
// conformance/vector_defs.h still producing the committed bytes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "codec/decoder.h"
#include "codec_test_util.h"
#include "conformance/md5.h"
#include "conformance/vector_defs.h"
#include "csv_table.h"
#include "fba/bap_file.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "test_support.h"

namespace fba::codec {
namespace {

struct ManifestRow {
  std::string file, expect, stream_md5, fap_md5, error, covers, bap_md5;
  size_t frames = 0, body_frames = 0;
  BqpTable bqp_table = BqpTable::kReference;
};

std::vector<ManifestRow> ReadManifest() {
  std::ifstream in(fba::testing::SourceDir() / "conformance" / "manifest.csv");
  std::vector<ManifestRow> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;  // notes on why hashes changed
    if (std::exchange(header, false)) {
      EXPECT_EQ(line, "file,expect,stream_md5,decoded_fap_md5,frames,error,covers,decoded_bap_md5,body_frames,bqp_table");
      continue;
    }
    const std::vector<std::string> f = fba::testing::SplitCsvLine(line);
    if (f.size() != 10 || !BqpTableByName(f[9])) {
      ADD_FAILURE() << "bad manifest line: " << line;
      continue;
    }
    rows.push_back({f[0], f[1], f[2], f[3], f[5], f[6], f[7], static_cast<size_t>(std::stoul(f[4])),
                    static_cast<size_t>(std::stoul(f[8])), *BqpTableByName(f[9])});
  }
  return rows;
}

std::string ReadVector(const std::string& name) {
  auto bytes = ReadWholeFile((fba::testing::SourceDir() / "conformance" / "vectors" / name).string());
  EXPECT_TRUE(bytes.ok()) << bytes.status().message();
  return bytes.ok() ? *bytes : std::string();
}

TEST(Conformance, EveryVectorMatchesTheManifest) {
  const std::vector<ManifestRow> rows = ReadManifest();
  ASSERT_GE(rows.size(), 25u);
  for (const ManifestRow& row : rows) {
    SCOPED_TRACE(row.file);
    const std::string stream = ReadVector(row.file);
    EXPECT_EQ(conformance::Md5Hex(stream), row.stream_md5);
    DecoderOptions opt;
    opt.source_name = row.file;
    opt.bqp_table = row.bqp_table;
    const DecodeResult r = DecodeStream(stream, opt);
    EXPECT_EQ(r.track.frames.size(), row.frames);
    EXPECT_EQ(r.body_track.frames.size(), row.body_frames);
    if (row.expect == "ok") {
      ASSERT_TRUE(r.error.ok()) << r.error.message();
      EXPECT_TRUE(r.end_code);
      EXPECT_EQ(conformance::Md5Hex(WriteFapText(r.track)), row.fap_md5);
      if (!r.body_track.frames.empty()) {
        auto text = WriteBapText(r.body_track);
        ASSERT_TRUE(text.ok()) << text.status().message();
        EXPECT_EQ(conformance::Md5Hex(text->text), row.bap_md5);
      }
    } else {
      ASSERT_EQ(row.expect, "fail");
      EXPECT_FALSE(r.error.ok());
      EXPECT_EQ(r.error.message(), row.error);
    }
  }
}

TEST(Conformance, DefinitionsReproduceTheCommittedVectors) {
  std::map<std::string, bool> listed;
  for (const ManifestRow& row : ReadManifest()) listed[row.file] = true;
  const std::vector<conformance::Vector> vectors = conformance::BuildVectors();
  EXPECT_EQ(vectors.size(), listed.size());
  for (const conformance::Vector& v : vectors) {
    SCOPED_TRACE(v.name);
    EXPECT_TRUE(listed.count(v.name)) << "not in the manifest; rerun fba_conformance_gen";
    const std::string committed = ReadVector(v.name);
    EXPECT_TRUE(committed == std::string(v.bytes.begin(), v.bytes.end()))
        << "encoder output changed; if intended, regenerate with fba_conformance_gen conformance/";
  }
}

TEST(Conformance, StreamingByteByByteMatchesWholeBuffer) {
  for (const ManifestRow& row : ReadManifest()) {
    SCOPED_TRACE(row.file);
    const std::string stream = ReadVector(row.file);
    DecoderOptions opt;
    opt.source_name = row.file;
    opt.bqp_table = row.bqp_table;
    const DecodeResult whole = DecodeStream(stream, opt);
    StreamDecoder dec(opt);
    TrackBuilder builder;
    BodyTrackBuilder body_builder;
    std::vector<FapFrame> frames;
    std::vector<BapFrame> body;
    size_t fed = 0;
    DecodedFrame f;
    Status error;
    for (;;) {
      auto ev = dec.Next(f);
      if (!ev.ok()) {
        error = ev.status();
        break;
      }
      if (*ev == DecodeEvent::kEndOfStream) {
        ASSERT_TRUE(builder.Finish(dec.frame_slots(), frames, row.file).ok());
        ASSERT_TRUE(body_builder.Finish(dec.frame_slots(), body, row.file).ok());
        break;
      }
      if (*ev == DecodeEvent::kFrame && f.has_face) {
        ASSERT_TRUE(builder.Add(f, frames, row.file).ok());
      }
      if (*ev == DecodeEvent::kFrame && f.has_body) {
        ASSERT_TRUE(body_builder.Add(f, body, row.file).ok());
      }
      if (*ev == DecodeEvent::kNeedMoreData) {
        if (fed < stream.size()) dec.Push(std::string_view(stream).substr(fed++, 1));
        else dec.PushEnd();
      }
    }
    EXPECT_EQ(frames, whole.track.frames);
    EXPECT_EQ(body, whole.body_track.frames);
    EXPECT_EQ(error.message(), whole.error.message());
  }
}

// D applies a plane's number_of_frames_to_skip after that plane (issue 18): the vector skips
// 1, 14, 15, 40 and 3 frames after planes 2, 5, 9, 12 and 20. Slots worked out by hand from
// that rule; the decoded track fills the skipped slots with the held values.
TEST(Conformance, SkipFramesVectorDecodesToDsFrameSlots) {
  const std::string stream = ReadVector("skip_frames.fba");
  const DecodeResult r = DecodeStream(stream);
  ASSERT_TRUE(r.error.ok()) << r.error.message();
  ASSERT_EQ(r.frames.size(), 30u);
  std::vector<int64_t> want;
  for (int64_t p = 0; p <= 2; ++p) want.push_back(p);    // 0 1 2, then 1 skipped
  for (int64_t p = 3; p <= 5; ++p) want.push_back(p + 1);  // 4 5 6, then 14 skipped
  for (int64_t p = 6; p <= 9; ++p) want.push_back(p + 15);   // 21..24, then 15
  for (int64_t p = 10; p <= 12; ++p) want.push_back(p + 30);  // 40..42, then 40
  for (int64_t p = 13; p <= 20; ++p) want.push_back(p + 70);  // 83..90, then 3
  for (int64_t p = 21; p <= 29; ++p) want.push_back(p + 73);  // 94..102
  for (size_t i = 0; i < 30; ++i) EXPECT_EQ(r.frames[i].plane.frame_index, want[i]) << "plane " << i;
  EXPECT_EQ(r.frames[2].plane.frames_skipped, 1);
  ASSERT_EQ(r.track.frames.size(), 103u);
  for (size_t i = 0; i < 30; ++i) {
    const FapFrame& plane = r.track.frames[static_cast<size_t>(want[i])];
    EXPECT_EQ(plane.values, r.frames[i].frame.values) << "plane " << i;
    // The slots its skips cover hold its values.
    const int64_t next = i + 1 < 30 ? want[i + 1] : 103;
    for (int64_t slot = want[i] + 1; slot < next; ++slot) {
      EXPECT_EQ(r.track.frames[static_cast<size_t>(slot)].values, plane.values) << "slot " << slot;
      EXPECT_EQ(r.track.frames[static_cast<size_t>(slot)].frame_number, slot);
    }
  }
}

// The encoder's own skips (skip_static): the holds of the vector's track come back as skip
// counts on the plane before them (D's semantics) and as held frames in the decoded track.
TEST(Conformance, SkipStaticVectorSkipsTheHolds) {
  const DecodeResult r = DecodeStream(ReadVector("skip_static.fba"));
  ASSERT_TRUE(r.error.ok()) << r.error.message();
  std::vector<std::pair<int64_t, int64_t>> skips;  // (frame slot, frames skipped after it)
  for (const DecodedFrame& f : r.frames)
    if (f.plane.frames_skipped > 0) skips.emplace_back(f.plane.frame_index, f.plane.frames_skipped);
  // Holds [5, 19], [25, 40], [44, 83] (cut by the intra plane at 50) and [95, 99].
  EXPECT_EQ(skips, (std::vector<std::pair<int64_t, int64_t>>{{5, 14}, {25, 15}, {44, 5}, {50, 33}, {95, 4}}));
  const FapFrame* held = nullptr;
  ASSERT_EQ(r.track.frames.size(), 100u);
  for (const auto& [slot, count] : skips) {
    held = &r.track.frames[static_cast<size_t>(slot)];
    for (int64_t k = 1; k <= count; ++k) {
      const FapFrame& f = r.track.frames[static_cast<size_t>(slot + k)];
      EXPECT_EQ(f.values, held->values) << "slot " << slot + k;
      EXPECT_EQ(f.frame_number, slot + k);
    }
  }
  // Within the quantiser's bound of the track it was made from, every frame.
  using conformance::MaskRange;
  const FapTrack in = conformance::HoldTrack(
      51, 100, MaskRange(3, 18) | MaskRange(19, 26) | MaskRange(31, 38) | MaskRange(48, 50) | conformance::MaskOf({1}),
      {{5, 19}, {25, 40}, {44, 83}, {95, 99}});
  for (size_t i = 0; i < 100; ++i)
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
      if (in.frames[i].has(fap)) {
        EXPECT_LE(std::abs(r.track.frames[i].value(fap) - in.frames[i].value(fap)), Fap(fap).qp * 2 / 2)
            << "frame " << i << " FAP " << fap;
      }
}

// §5.4 checked against values worked out by hand (see DefaultReloadStream).
TEST(Conformance, DefaultRangeReloadRule) {
  const DecodeResult r = DecodeStream(ReadVector("default_range_reload.fba"));
  ASSERT_TRUE(r.error.ok()) << r.error.message();
  ASSERT_EQ(r.frames.size(), 3u);
  EXPECT_EQ(r.frames[0].frame.value(3), 80);
  EXPECT_EQ(r.frames[0].frame.value(4), 0);
  EXPECT_FALSE(r.frames[0].plane.defaults_reloaded == false);  // the first plane always loads them
  EXPECT_EQ(r.frames[1].frame.value(3), 480);
  EXPECT_EQ(r.frames[1].frame.value(4), 0);
  EXPECT_TRUE(r.frames[1].plane.defaults_reloaded);
  EXPECT_EQ(r.frames[2].frame.value(3), 960);
  EXPECT_EQ(r.frames[2].frame.value(4), 8);
  EXPECT_FALSE(r.frames[2].plane.defaults_reloaded);
}

TEST(Conformance, ZeroRunVectorIsStuffed) {
  const std::string s = ReadVector("zero_runs_stuffing.fba");
  BitReader in(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size()));
  int run = 0, runs_of_22 = 0, longest = 0;
  const uint64_t before_end_code = (s.size() - 5) * 8;  // the start and end codes have 23 zeros
  in.Seek(32);
  while (in.position() < before_end_code) {
    const uint32_t bit = in.ReadBit();
    if (bit && run == 22) ++runs_of_22;
    run = bit ? 0 : run + 1;
    longest = std::max(longest, run);
  }
  EXPECT_EQ(longest, 22);
  EXPECT_GE(runs_of_22, 10);
}

TEST(Conformance, ReadAheadVectorNeedsTheRecommendedRule) {
  int quant = 0;
  const FapTrack track = conformance::ReadAheadTrack(1801, &quant);
  EncoderOptions opt;
  opt.fap_quant = quant;
  opt.recode_read_ahead = false;
  auto enc = EncodeTrack(track, opt);
  ASSERT_TRUE(enc.ok());
  ASSERT_FALSE(enc->warnings.empty());
  EXPECT_NE(enc->warnings[0].find("read-ahead"), std::string::npos) << enc->warnings[0];
  // By default the encoder codes that last plane intra instead: D then reads every frame.
  opt.recode_read_ahead = true;
  auto recoded = EncodeTrack(track, opt);
  ASSERT_TRUE(recoded.ok());
  EXPECT_TRUE(recoded->warnings.empty()) << recoded->warnings[0];
  EXPECT_TRUE(recoded->planes.back().intra);
  DecoderOptions as_d;
  as_d.rewind = ArithCoder::Rewind::kReferenceD;
  const DecodeResult d_reads = DecodeStream(recoded->bytes, as_d);
  ASSERT_TRUE(d_reads.error.ok()) << d_reads.error.message();
  EXPECT_EQ(d_reads.track.frames.size(), track.frames.size());

  const std::string stream = ReadVector("read_ahead.fba");
  const DecodeResult ours = DecodeStream(stream, {.lr_copy = false});
  ASSERT_TRUE(ours.error.ok()) << ours.error.message();
  ASSERT_EQ(quant, 0);  // lossless, so the decoded values are the input
  testing::ExpectSameFaps(track, ours.track);
  DecoderOptions d;
  d.rewind = ArithCoder::Rewind::kReferenceD;
  const DecodeResult reference = DecodeStream(stream, d);
  EXPECT_FALSE(reference.error.ok());
  EXPECT_LT(reference.track.frames.size(), track.frames.size());
}

TEST(Conformance, OldStartCodesAreAccepted) {
  const DecodeResult r = DecodeStream(ReadVector("old_start_codes.fba"));
  ASSERT_TRUE(r.error.ok()) << r.error.message();
  EXPECT_EQ(r.frames.size(), 30u);
  EXPECT_TRUE(r.frames[10].plane.start_code);
  bool warned = false;
  for (const std::string& w : r.warnings) warned |= w.find("0x00000103") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace fba::codec
