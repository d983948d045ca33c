// fba encode / decode / info with body data: body-only streams from a .bap, face + body streams
// from a .fap and --bap, the body part out with --bap-out in any dialect, the step table option,
// and the one-line errors of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "fba/bap_file.h"
#include "fba/bap_table.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "codec/body_test_util.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;

std::string Q(const std::string& s) { return "'" + s + "'"; }

// Arms and head of a VREng-like body in 1e-5 rad, with the root's translations.
BapTrack SampleBody(int frames = 40, double fps = 25) {
  BapTrack t;
  t.fps = fps;
  for (int i = 0; i < frames; ++i) {
    BapFrame f;
    f.frame_number = i;
    for (int bap = 32; bap <= 39; ++bap) f.set(bap, (i * bap * 311) % 90000 - 45000);
    f.set(184, i * 1200 - 20000);
    f.set(181, (i * 7) % 300 - 150);  // BQP 2 in the reference table: within its +-3720
    t.frames.push_back(f);
  }
  return t;
}

FapTrack SampleFace(int frames = 40) {
  FapTrack t;
  t.fps = 25;
  for (int i = 0; i < frames; ++i) {
    FapFrame f;
    f.frame_number = i;
    for (int fap = 3; fap <= 12; ++fap) f.set(fap, (i * fap * 5) % 200 - 100);
    t.frames.push_back(f);
  }
  return t;
}

BapTrack ReadBapOrDie(const std::string& path) {
  auto r = ReadBapFile(path);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? r->track : BapTrack{};
}

TEST(CliBodyCodec, BodyOnlyRoundTripWithinHalfAStep) {
  testing::TempDir tmp;
  const BapTrack body = SampleBody();
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.bap"), WriteBapText(body)->text).ok());
  for (const int q : {1, 4}) {
    SCOPED_TRACE(q);
    const auto enc =
        RunCli("encode " + Q(tmp.file("in.bap")) + " -o " + Q(tmp.file("s.fba")) + " --bap-quant " + std::to_string(q));
    ASSERT_EQ(enc.exit_code, 0) << enc.err;
    const auto dec = RunCli("decode " + Q(tmp.file("s.fba")) + " -o " + Q(tmp.file("out.bap")));
    ASSERT_EQ(dec.exit_code, 0) << dec.err;
    const BapTrack back = ReadBapOrDie(tmp.file("out.bap"));
    EXPECT_EQ(back.fps, 25.0);
    codec::ExpectWithinStep(body, back, q, BqpTable::kReference);
  }
  // A body-only stream has no face: asking for a .fap alone fails and writes nothing.
  const auto face_only = RunCli("decode " + Q(tmp.file("s.fba")) + " -o " + Q(tmp.file("out.fap")));
  EXPECT_EQ(face_only.exit_code, 1);
  EXPECT_NE(face_only.err.find("no face data"), std::string::npos) << face_only.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out.fap")));
}

TEST(CliBodyCodec, FaceAndBodyInOneStreamDecodeToBothTracks) {
  testing::TempDir tmp;
  const FapTrack face = SampleFace();
  const BapTrack body = SampleBody();
  ASSERT_TRUE(WriteFileAtomic(tmp.file("face.fap"), WriteFapText(face)).ok());
  ASSERT_TRUE(WriteFileAtomic(tmp.file("body.bap"), WriteBapText(body)->text).ok());
  const auto enc = RunCli("encode " + Q(tmp.file("face.fap")) + " --bap " + Q(tmp.file("body.bap")) + " -o " +
                          Q(tmp.file("both.fba")) + " --quant 0");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  EXPECT_EQ(enc.err, "");  // same rate, same length: nothing to say
  const auto info = RunCli("info " + Q(tmp.file("both.fba")));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("face + body planes"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("BAP step table: reference"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("mask bquant  baps"), std::string::npos) << info.out;
  // Plane 0: intra, object mask 3, bap_quant 1, 10 BAPs.
  EXPECT_NE(info.out.find("    3      1    10"), std::string::npos) << info.out;

  const auto dec = RunCli("decode " + Q(tmp.file("both.fba")) + " -o " + Q(tmp.file("f.fap")) + " --bap-out " +
                          Q(tmp.file("b.bap")));
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  auto f = ReadFapFile(tmp.file("f.fap"));
  ASSERT_TRUE(f.ok()) << f.status().message();
  ASSERT_EQ(f->track.frames.size(), face.frames.size());
  for (size_t i = 0; i < face.frames.size(); ++i)  // lossless; FAP 13 gets D's copy of FAP 12
    for (int fap = 3; fap <= 12; ++fap) ASSERT_EQ(f->track.frames[i].value(fap), face.frames[i].value(fap)) << i;
  codec::ExpectWithinStep(body, ReadBapOrDie(tmp.file("b.bap")), 1, BqpTable::kReference);

  // Without --bap-out the body part is not lost silently.
  const auto no_body = RunCli("decode " + Q(tmp.file("both.fba")) + " -o " + Q(tmp.file("f2.fap")));
  ASSERT_EQ(no_body.exit_code, 0) << no_body.err;
  EXPECT_NE(no_body.err.find("--bap-out"), std::string::npos) << no_body.err;
}

TEST(CliBodyCodec, ABodyAtAnotherRateIsResampledWithAWarning) {
  testing::TempDir tmp;
  const FapTrack face = SampleFace(50);        // 25 fps, 2 s
  const BapTrack body = SampleBody(15, 15.0);  // 15 fps, 1 s
  ASSERT_TRUE(WriteFileAtomic(tmp.file("face.fap"), WriteFapText(face)).ok());
  ASSERT_TRUE(WriteFileAtomic(tmp.file("body.bap"), WriteBapText(body)->text).ok());
  const auto enc = RunCli("encode " + Q(tmp.file("face.fap")) + " --bap " + Q(tmp.file("body.bap")) + " -o " +
                          Q(tmp.file("both.fba")));
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  EXPECT_NE(enc.err.find("resampled from 15 to 25 frames/s"), std::string::npos) << enc.err;
  EXPECT_NE(enc.err.find("15 -> 25 frames"), std::string::npos) << enc.err;
  EXPECT_NE(enc.err.find("the body holds its last frame"), std::string::npos) << enc.err;
  const auto dec = RunCli("decode " + Q(tmp.file("both.fba")) + " -o " + Q(tmp.file("f.fap")) + " --bap-out " +
                          Q(tmp.file("b.bap")));
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  const BapTrack back = ReadBapOrDie(tmp.file("b.bap"));
  ASSERT_EQ(back.frames.size(), 50u);
  EXPECT_EQ(back.fps, 25.0);
  // Frame 10 of 25 fps is 0.4 s: body frame 6 of 15 fps; the last frames hold body frame 14.
  EXPECT_LE(std::llabs(int64_t{back.frames[10].value(184)} - body.frames[6].value(184)), 85);
  EXPECT_LE(std::llabs(int64_t{back.frames[49].value(184)} - body.frames[14].value(184)), 85);
}

TEST(CliBodyCodec, DialectsAndTheStepTable) {
  testing::TempDir tmp;
  const BapTrack body = SampleBody();
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.bap"), WriteBapText(body)->text).ok());
  ASSERT_EQ(RunCli("encode " + Q(tmp.file("in.bap")) + " -o " + Q(tmp.file("std.fba")) + " --bqp-table standard")
                .exit_code,
            0);
  // Decoded with the table it was made with: within half a step of that table.
  auto dec = RunCli("decode " + Q(tmp.file("std.fba")) + " -o " + Q(tmp.file("g.bap")) +
                    " --bqp-table standard --bap-dialect greta");
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  auto greta = ReadBapFile(tmp.file("g.bap"));
  ASSERT_TRUE(greta.ok()) << greta.status().message();
  EXPECT_EQ(greta->layout.version, "2.1");
  EXPECT_EQ(greta->layout.mask_entries, 295);
  codec::ExpectWithinStep(body, greta->track, 1, BqpTable::kStandard);
  // With the other table the stream still parses, but BAP 184 (64 -> 170) comes out scaled.
  dec = RunCli("decode " + Q(tmp.file("std.fba")) + " -o " + Q(tmp.file("r.bap")));
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  const BapTrack scaled = ReadBapOrDie(tmp.file("r.bap"));
  ASSERT_EQ(scaled.frames.size(), body.frames.size());
  EXPECT_NE(scaled.frames[0].value(184), greta->track.frames[0].value(184));
  // VREng's dialect converts 1e-5 rad to its half turns: 100000 = 180 degrees.
  ASSERT_EQ(RunCli("encode " + Q(tmp.file("in.bap")) + " -o " + Q(tmp.file("ref.fba"))).exit_code, 0);
  dec = RunCli("decode " + Q(tmp.file("ref.fba")) + " -o " + Q(tmp.file("v.bap")) + " --bap-dialect vreng");
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  auto vreng = ReadBapFile(tmp.file("v.bap"));
  ASSERT_TRUE(vreng.ok()) << vreng.status().message();
  EXPECT_EQ(vreng->layout.version, "3.2");
  EXPECT_EQ(vreng->track.angle_unit, BapAngleUnit::kHalfTurn1e5);
  EXPECT_NEAR(BapRadians(vreng->track, vreng->track.frames[5], 184),
              BapRadians(body, body.frames[5], 184), 0.0017 / 2 + 2e-5);
}

TEST(CliBodyCodec, BadInputFailsWithOneLineNamingTheBitOffset) {
  testing::TempDir tmp;
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.bap"), WriteBapText(SampleBody())->text).ok());
  ASSERT_EQ(RunCli("encode " + Q(tmp.file("in.bap")) + " -o " + Q(tmp.file("s.fba"))).exit_code, 0);
  auto bytes = ReadWholeFile(tmp.file("s.fba"));
  ASSERT_TRUE(bytes.ok());
  ASSERT_TRUE(WriteFileAtomic(tmp.file("cut.fba"), bytes->substr(0, bytes->size() / 2)).ok());
  const auto cut = RunCli("decode " + Q(tmp.file("cut.fba")) + " -o " + Q(tmp.file("cut.bap")));
  EXPECT_EQ(cut.exit_code, 1);
  EXPECT_EQ(cut.err.rfind("fba: " + tmp.file("cut.fba") + ": bit ", 0), 0u) << cut.err;
  EXPECT_EQ(std::count(cut.err.begin(), cut.err.end(), '\n'), 1) << cut.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("cut.bap")));

  // A value no range code holds: bap_quant 0 carries +-1860 only.
  const auto refused = RunCli("encode " + Q(tmp.file("in.bap")) + " -o " + Q(tmp.file("q0.fba")) + " --bap-quant 0");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find(": frame 0: BAP 32 (l_shoulder_flexion) value"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("q0.fba")));

  // --bap with a .bap as the face input, and a broken .bap: one line each.
  const auto twice = RunCli("encode " + Q(tmp.file("in.bap")) + " --bap " + Q(tmp.file("in.bap")) + " -o x.fba");
  EXPECT_EQ(twice.exit_code, 1);
  EXPECT_NE(twice.err.find("--bap needs a .fap input"), std::string::npos) << twice.err;
  ASSERT_TRUE(WriteFileAtomic(tmp.file("bad.bap"), "3.1 x 25 1\n1 1\n").ok());
  const auto bad = RunCli("encode " + Q(tmp.file("bad.bap")) + " -o " + Q(tmp.file("bad.fba")));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("bad.bap:2"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

// The case through the CLI (every corpus file goes through the codec in
// tests/codec/bap_corpus_codec_test.cpp): an Xface .fap with a VREng .bap at another rate.
TEST(CliBodyCodec, XfaceFapWithVrengBapDecodesToBothTracks) {
  FBA_REQUIRE_SHARED();
  testing::TempDir tmp;
  const std::string fap = (fba::testing::CorpusDir() / "fap" / "xface" / "anger.fap").string();
  const std::string bap = (fba::testing::CorpusDir() / "bap" / "vreng" / "hi.bap").string();
  const auto enc = RunCli("encode " + Q(fap) + " --bap " + Q(bap) + " -o " + Q(tmp.file("both.fba")));
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  EXPECT_NE(enc.err.find("resampled from 15 to 25"), std::string::npos) << enc.err;
  EXPECT_NE(enc.err.find("--bap-angle-unit halfturn"), std::string::npos) << enc.err;  // VREng 3.2's unit
  const auto dec = RunCli("decode " + Q(tmp.file("both.fba")) + " -o " + Q(tmp.file("f.fap")) + " --bap-out " +
                          Q(tmp.file("b.bap")) + " --bap-angle-unit halfturn --bap-dialect vreng");
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  auto face_in = ReadFapFile(fap);
  auto face_out = ReadFapFile(tmp.file("f.fap"));
  ASSERT_TRUE(face_in.ok() && face_out.ok());
  EXPECT_EQ(face_out->track.frames.size(), face_in->track.frames.size());
  auto body_in = ReadBapFile(bap);
  ASSERT_TRUE(body_in.ok());
  const BapTrack body_out = ReadBapOrDie(tmp.file("b.bap"));
  ASSERT_EQ(body_out.frames.size(), face_in->track.frames.size());
  EXPECT_EQ(body_out.angle_unit, BapAngleUnit::kHalfTurn1e5);  // unconverted: the values as VREng wrote them
  // Frame 25 (1 s) is body frame 15 of 15 fps.
  EXPECT_EQ(body_out.frames[25].mask, body_in->track.frames[15].mask);
  for (int bap = 1; bap <= kNumBaps; ++bap) {
    if (body_out.frames[25].has(bap)) {
      EXPECT_LE(std::llabs(int64_t{body_out.frames[25].value(bap)} - body_in->track.frames[15].value(bap)),
                BapStep(bap, 1, BqpTable::kReference) / 2)
          << bap;
    }
  }
}

}  // namespace
}  // namespace fba
