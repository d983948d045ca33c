// fba encode / decode / info end to end, on a generated track and on the corpus.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;

std::string Q(const std::string& s) { return "'" + s + "'"; }

// A small track: lips and head move, one frame in three has the other lip corner.
FapTrack SampleTrack() {
  FapTrack t;
  t.fps = 25;
  for (int i = 0; i < 60; ++i) {
    FapFrame f;
    f.frame_number = i;
    for (int fap = 3; fap <= 18; ++fap) f.set(fap, (i * fap * 7) % 300 - 150);
    f.set(48, (i * 170) % 1700 - 850);
    f.set(49, -(i * 340) % 1700);
    t.frames.push_back(f);
  }
  return t;
}

void ExpectSameValues(const FapTrack& a, const FapTrack& b) {
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t i = 0; i < a.frames.size(); ++i) {
    ASSERT_EQ(a.frames[i].mask, b.frames[i].mask) << i;
    ASSERT_EQ(a.frames[i].values, b.frames[i].values) << i;
  }
}

TEST(CliCodec, EncodeDecodeLosslessRoundTrip) {
  testing::TempDir tmp;
  const FapTrack track = SampleTrack();
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.fap"), WriteFapText(track)).ok());
  const auto enc = RunCli("encode " + Q(tmp.file("in.fap")) + " -o " + Q(tmp.file("s.fba")) + " --quant 0");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  const auto dec = RunCli("decode " + Q(tmp.file("s.fba")) + " -o " + Q(tmp.file("out.fap")));
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  auto back = ReadFapFile(tmp.file("out.fap"));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->track.fps, 25.0);
  ExpectSameValues(track, back->track);
}

TEST(CliCodec, PipesThroughStandardInputAndOutput) {
  testing::TempDir tmp;
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.fap"), WriteFapText(SampleTrack())).ok());
  const auto enc = RunCli("encode - -o - --quant 2 --intra-period 10 --start-codes", tmp.file("in.fap"));
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  ASSERT_GT(enc.out.size(), 8u);
  EXPECT_EQ(enc.out.substr(0, 4), std::string("\x00\x00\x01\xBA", 4));
  ASSERT_TRUE(WriteFileAtomic(tmp.file("s.fba"), enc.out).ok());
  const auto dec = RunCli("decode - -o -", tmp.file("s.fba"));
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  auto back = ReadFapText(dec.out);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->track.frames.size(), 60u);
}

TEST(CliCodec, InfoListsPlanesAndTotals) {
  testing::TempDir tmp;
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.fap"), WriteFapText(SampleTrack())).ok());
  ASSERT_EQ(RunCli("encode " + Q(tmp.file("in.fap")) + " -o " + Q(tmp.file("s.fba")) + " --intra-period 20").exit_code, 0);
  const auto info = RunCli("info " + Q(tmp.file("s.fba")));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("total: 60 frames (3 intra, 57 P)"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("bits/frame"), std::string::npos);
  EXPECT_NE(info.out.find("kbit/s at 25.000 frames/s"), std::string::npos);
}

TEST(CliCodec, CorruptStreamIsAOneLineErrorAndWritesNothing) {
  testing::TempDir tmp;
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.fap"), WriteFapText(SampleTrack())).ok());
  ASSERT_EQ(RunCli("encode " + Q(tmp.file("in.fap")) + " -o " + Q(tmp.file("s.fba"))).exit_code, 0);
  auto bytes = ReadWholeFile(tmp.file("s.fba"));
  ASSERT_TRUE(bytes.ok());
  ASSERT_TRUE(WriteFileAtomic(tmp.file("cut.fba"), bytes->substr(0, bytes->size() / 2)).ok());
  const auto dec = RunCli("decode " + Q(tmp.file("cut.fba")) + " -o " + Q(tmp.file("out.fap")));
  EXPECT_EQ(dec.exit_code, 1);
  EXPECT_EQ(dec.err.rfind("fba: " + tmp.file("cut.fba") + ": bit ", 0), 0u) << dec.err;
  EXPECT_NE(dec.err.find("(plane "), std::string::npos) << dec.err;
  EXPECT_EQ(std::count(dec.err.begin(), dec.err.end(), '\n'), 1);
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out.fap")));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(tmp.path()), {}), 3);  // no temp file left
}

TEST(CliCodec, ValueBeyondTheLosslessRangesIsAClearError) {
  testing::TempDir tmp;
  FapTrack t = SampleTrack();
  t.frames[0].set(48, 5000);
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.fap"), WriteFapText(t)).ok());
  const auto enc = RunCli("encode " + Q(tmp.file("in.fap")) + " -o " + Q(tmp.file("s.fba")) + " --quant 0");
  EXPECT_EQ(enc.exit_code, 1);
  EXPECT_NE(enc.err.find("frame 0: FAP 48 (head_pitch) value 5000"), std::string::npos) << enc.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("s.fba")));
}

TEST(CliCodec, BadOptionsAreRejected) {
  testing::TempDir tmp;
  ASSERT_TRUE(WriteFileAtomic(tmp.file("in.fap"), WriteFapText(SampleTrack())).ok());
  EXPECT_NE(RunCli("encode " + Q(tmp.file("in.fap")) + " -o x.fba --quant 32").exit_code, 0);
  EXPECT_NE(RunCli("encode " + Q(tmp.file("in.fap")) + " -o x.fba --ranges wide").exit_code, 0);
  const auto missing = RunCli("decode " + Q(tmp.file("nope.fba")) + " -o " + Q(tmp.file("o.fap")));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nope.fba"), std::string::npos);
}

TEST(CliCodec, CorpusRoundTrips) {
  FBA_REQUIRE_SHARED();
  testing::TempDir tmp;
  for (const char* name : {"anger.fap", "beg.fap", "hate.fap"}) {
    SCOPED_TRACE(name);
    const std::string in = (testing::CorpusDir() / "fap" / "xface" / name).string();
    for (const char* quant : {"0", "4"}) {
      const auto enc = RunCli("encode " + Q(in) + " -o " + Q(tmp.file("s.fba")) + " --quant " + quant);
      if (std::string(quant) == "0" && enc.exit_code != 0) {
        // Head rotations beyond +-1860 cannot be sent lossless: a clear error, no output.
        EXPECT_NE(enc.err.find("outside the range [-1860, 1860]"), std::string::npos) << enc.err;
        continue;
      }
      ASSERT_EQ(enc.exit_code, 0) << enc.err;
      const auto dec = RunCli("decode " + Q(tmp.file("s.fba")) + " -o " + Q(tmp.file("out.fap")));
      ASSERT_EQ(dec.exit_code, 0) << dec.err;
      const auto info = RunCli("info " + Q(tmp.file("s.fba")));
      EXPECT_EQ(info.exit_code, 0) << info.err;
      auto a = ReadFapFile(in);
      auto b = ReadFapFile(tmp.file("out.fap"));
      ASSERT_TRUE(a.ok() && b.ok());
      ASSERT_EQ(a->track.frames.size(), b->track.frames.size());
      if (std::string(quant) == "0") ExpectSameValues(a->track, b->track);
    }
  }
}

}  // namespace
}  // namespace fba
