// Every real .bap file of the corpus (../shared/corpus/bap) through the body codec: encoded and
// decoded within floor(step / 2) of every value with identical masks, or, where a value cannot
// be represented at all, refused with an error naming the BAP, the frame and the value
// (fba-bap.md §3.5, §11 items 7, 16-18). Skips cleanly without the corpus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/bap_file.h"
#include "fba/fap_file.h"
#include "test_support.h"

namespace fba::codec {
namespace {

std::vector<std::string> CorpusBapFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(fba::testing::CorpusDir() / "bap"))
    if (e.path().extension() == ".bap") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

BapTrack ReadOrDie(const std::string& path) {
  auto r = ReadBapFile(path);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? r->track : BapTrack{};
}

// The largest |value| of a BAP kind over the track.
int32_t Largest(const BapTrack& t, BapKind kind) {
  int32_t m = 0;
  for (const BapFrame& f : t.frames)
    for (int bap = 1; bap <= kNumBaps; ++bap)
      if (f.has(bap) && Bap(bap).kind == kind) m = std::max(m, std::abs(f.value(bap)));
  return m;
}

TEST(BapCorpusCodec, EveryFileRoundTripsWithinHalfAStep) {
  FBA_REQUIRE_SHARED();
  const std::vector<std::string> files = CorpusBapFiles();
  ASSERT_EQ(files.size(), 11u);
  for (const std::string& path : files) {
    const BapTrack in = ReadOrDie(path);
    for (const int q : {1, 4, 31}) {
      for (const int period : {25, 1000}) {
        SCOPED_TRACE(path + " q" + std::to_string(q) + " period " + std::to_string(period));
        EncoderOptions opt;
        opt.bap_quant = q;
        opt.intra_period = period;
        opt.source_name = path;
        auto enc = EncodeBodyTrack(in, opt);
        ASSERT_TRUE(enc.ok()) << enc.status().message();
        const DecodeResult r = DecodeStream(enc->bytes);
        ASSERT_TRUE(r.error.ok()) << r.error.message();
        ASSERT_EQ(r.body_track.frames.size(), in.frames.size());
        // And D's own rewind reads every stream we write (the read-ahead case is recoded).
        DecoderOptions as_d;
        as_d.rewind = ArithCoder::Rewind::kReferenceD;
        EXPECT_EQ(DecodeStream(enc->bytes, as_d).body_track.frames, r.body_track.frames);
        for (size_t i = 0; i < in.frames.size(); ++i) {
          ASSERT_EQ(r.body_track.frames[i].mask, in.frames[i].mask) << "frame " << i;
          for (int bap = 1; bap <= kNumBaps; ++bap) {
            if (!in.frames[i].has(bap)) continue;
            ASSERT_LE(std::abs(r.body_track.frames[i].value(bap) - in.frames[i].value(bap)),
                      BapStep(bap, q, BqpTable::kReference) / 2)
                << "frame " << i << " BAP " << bap;
          }
        }
      }
    }
  }
}

TEST(BapCorpusCodec, UnrepresentableValuesAreRefusedByName) {
  FBA_REQUIRE_SHARED();
  for (const std::string& path : CorpusBapFiles()) {
    const BapTrack in = ReadOrDie(path);
    // bap_quant 0 holds +-1860 only: every file has larger rotations.
    EncoderOptions lossless;
    lossless.bap_quant = 0;
    lossless.source_name = "x.bap";
    auto refused = EncodeBodyTrack(in, lossless);
    ASSERT_FALSE(refused.ok()) << path;
    EXPECT_EQ(refused.status().code(), StatusCode::kOutOfRange);
    EXPECT_EQ(refused.status().message().rfind("x.bap: frame ", 0), 0u) << refused.status().message();
    EXPECT_NE(refused.status().message().find(": BAP "), std::string::npos) << refused.status().message();
    // The standard table holds about +-119071 for its BQP-64 BAPs (fba-bap.md §3.5): clap.bap and
    // Greta's elbows go beyond; VREng's 3.2 files (half turns, |v| <= 100000) stay within.
    EncoderOptions standard;
    standard.bqp_table = BqpTable::kStandard;
    auto with_standard = EncodeBodyTrack(in, standard);
    const bool expect_ok = Largest(in, BapKind::kRotation) <= 100000;
    EXPECT_EQ(with_standard.ok(), expect_ok) << path << ": "
                                             << (with_standard.ok() ? "" : with_standard.status().message());
  }
}

TEST(BapCorpusCodec, TheReadAheadCaseOfSalutation1IsRecodedIntra) {
  // fba-bap.md §2.5, §11 item 18: Salutation_1.bap at bap_quant 31, codes 31, one intra plane:
  // P plane 132's body segment ends in 22 zeros and D stops there; coded intra, D reads all 163.
  FBA_REQUIRE_SHARED();
  const BapTrack in = ReadOrDie((fba::testing::CorpusDir() / "bap" / "greta" / "Salutation_1.bap").string());
  ASSERT_EQ(in.frames.size(), 163u);
  DecoderOptions as_d;
  as_d.rewind = ArithCoder::Rewind::kReferenceD;
  for (const bool recode : {false, true}) {
    SCOPED_TRACE(recode ? "recoded" : "E's bits");
    EncoderOptions opt;
    opt.object_mask = kObjectMaskBaps;
    opt.bap_quant = 31;
    opt.ranges = RangeChoice::kFull;
    opt.recode_read_ahead = recode;
    opt.skip_static = false;  // plane 132 codes frame 132, as in the spec's case
    auto enc = Encoder::Create(opt);
    ASSERT_TRUE(enc.ok());
    for (const BapFrame& f : in.frames) ASSERT_TRUE(enc->AddBodyFrame(f).ok());
    ASSERT_TRUE(enc->Finish().ok());
    const std::vector<uint8_t> bytes = enc->TakeBytes();
    EXPECT_EQ(enc->read_ahead_recodes(), recode ? 1 : 0);
    EXPECT_EQ(enc->read_ahead_cases(), recode ? 0 : 1);
    EXPECT_EQ(enc->planes()[132].intra, recode);
    const DecodeResult d = DecodeStream(bytes, as_d);
    EXPECT_EQ(d.body_track.frames.size(), recode ? 163u : 132u);
    EXPECT_EQ(d.error.ok(), recode) << d.error.message();
    const DecodeResult ours = DecodeStream(bytes);  // the recommended rule reads both as meant
    ASSERT_TRUE(ours.error.ok()) << ours.error.message();
    EXPECT_EQ(ours.body_track.frames.size(), 163u);
  }
}

TEST(BapCorpusCodec, FaceAndBodyStreamOfAnXfaceFapAndAVrengBap) {
  FBA_REQUIRE_SHARED();
  auto face = ReadFapFile((fba::testing::CorpusDir() / "fap" / "xface" / "anger.fap").string());
  ASSERT_TRUE(face.ok()) << face.status().message();
  BapTrack body = ReadOrDie((fba::testing::CorpusDir() / "bap" / "vreng" / "bye.bap").string());
  // Frame-aligned: as many body frames as face frames (bye has more: cut).
  ASSERT_GE(body.frames.size(), face->track.frames.size());
  body.frames.resize(face->track.frames.size());
  auto enc = EncodeTracks(face->track, body, {});
  ASSERT_TRUE(enc.ok()) << enc.status().message();
  const DecodeResult r = DecodeStream(enc->bytes);
  ASSERT_TRUE(r.error.ok()) << r.error.message();
  ASSERT_EQ(r.track.frames.size(), face->track.frames.size());
  ASSERT_EQ(r.body_track.frames.size(), body.frames.size());
  for (size_t i = 0; i < body.frames.size(); ++i) ASSERT_EQ(r.body_track.frames[i].mask, body.frames[i].mask);
}

}  // namespace
}  // namespace fba::codec
