// The CLI on bad input (GitHub issue 7): missing files, folders, empty files, garbage, text
// posing as a stream, bad flag values, unwritable outputs and damaged streams. Every failure is
// one line on stderr naming the file (or the flag), a non-zero exit below 128 (no signal), no
// output file and no temporary file left behind; an existing output is never touched.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "test_support.h"

namespace fba {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::RunCli;

std::string Q(const std::string& s) { return "'" + s + "'"; }

FapTrack MovingTrack(int frames) {
  FapTrack t;
  t.fps = 10;
  for (int i = 0; i < frames; ++i) {
    FapFrame f;
    f.frame_number = i;
    for (int fap = 3; fap <= 20; ++fap) f.set(fap, (i * fap * 11) % 240 - 120);
    f.set(48, (i * 130) % 1300 - 650);
    t.frames.push_back(f);
  }
  return t;
}

std::set<std::string> Listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// A failed command: exit 1 or 2 (never a signal), exactly one line on stderr starting with
// "fba: " and containing `needle`.
void ExpectOneLineFailure(const CommandResult& r, const std::string& needle) {
  EXPECT_GT(r.exit_code, 0);
  EXPECT_LT(r.exit_code, 128) << "killed by a signal";
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("fba: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.err;
}

// One good track and its stream (plane start codes, intra period 10) for all tests, encoded
// once; each test gets its own folders for inputs and outputs.
class CliRobustness : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = new testing::TempDir;
    ASSERT_TRUE(WriteFileAtomic(shared_->file("good.fap"), WriteFapText(MovingTrack(40))).ok());
    ASSERT_EQ(RunCli("encode " + Q(shared_->file("good.fap")) + " -o " + Q(shared_->file("good.fba")) +
                     " --start-codes --intra-period 10")
                  .exit_code,
              0);
  }
  static void TearDownTestSuite() {
    delete shared_;
    shared_ = nullptr;
  }
  void SetUp() override {
    for (const char* name : {"good.fap", "good.fba"}) fs::copy_file(shared_->file(name), In(name));
    fs::create_directory(tmp_.path() / "out");
  }
  std::string In(const std::string& name) const { return tmp_.file(name); }
  std::string Out(const std::string& name) const { return (tmp_.path() / "out" / name).string(); }
  // After a failure: nothing at all was written into the output folder.
  void ExpectOutputFolderEmpty() const { EXPECT_TRUE(Listing(tmp_.path() / "out").empty()); }

  static testing::TempDir* shared_;
  testing::TempDir tmp_;
};
testing::TempDir* CliRobustness::shared_ = nullptr;

TEST_F(CliRobustness, MissingInputNamesThePath) {
  const std::string missing = In("no-such-file");
  ExpectOneLineFailure(RunCli("encode " + Q(missing + ".fap") + " -o " + Q(Out("x.fba"))), missing + ".fap");
  ExpectOneLineFailure(RunCli("decode " + Q(missing + ".fba") + " -o " + Q(Out("x.fap"))), missing + ".fba");
  ExpectOneLineFailure(RunCli("synth " + Q(missing + ".timeline") + " -o " + Q(Out("x.fap"))), missing + ".timeline");
  ExpectOutputFolderEmpty();
}

TEST_F(CliRobustness, DirectoryInsteadOfFile) {
  const std::string dir = In("a-folder.fap");
  fs::create_directory(dir);
  ExpectOneLineFailure(RunCli("encode " + Q(dir) + " -o " + Q(Out("x.fba"))), dir);
  ExpectOneLineFailure(RunCli("decode " + Q(dir) + " -o " + Q(Out("x.fap"))), dir);
  // A folder as the output file.
  ExpectOneLineFailure(RunCli("encode " + Q(In("good.fap")) + " -o " + Q(tmp_.path().string() + "/out")), "out");
  ExpectOutputFolderEmpty();
}

TEST_F(CliRobustness, EmptyFiles) {
  ASSERT_TRUE(WriteFileAtomic(In("empty.fap"), "").ok());
  ASSERT_TRUE(WriteFileAtomic(In("empty.fba"), "").ok());
  ExpectOneLineFailure(RunCli("encode " + Q(In("empty.fap")) + " -o " + Q(Out("x.fba"))), In("empty.fap") + ":1: ");
  ExpectOneLineFailure(RunCli("decode " + Q(In("empty.fba")) + " -o " + Q(Out("x.fap"))),
                       In("empty.fba") + ": bit 0: stream ends before the 32-bit fba_object_start_code (0 bytes)");
  ExpectOutputFolderEmpty();
}

TEST_F(CliRobustness, BinaryGarbageAsFapAndTextAsFba) {
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 7919 + 13) % 256);
  ASSERT_TRUE(WriteFileAtomic(In("garbage.fap"), garbage).ok());
  ExpectOneLineFailure(RunCli("encode " + Q(In("garbage.fap")) + " -o " + Q(Out("x.fba"))), In("garbage.fap") + ":");
  // Garbage and a .fap text read as streams: a bad start code at bit 0 (resync or not: it
  // never applies before the object start code).
  ASSERT_TRUE(WriteFileAtomic(In("text.fba"), WriteFapText(MovingTrack(3))).ok());
  for (const char* flags : {"", " --resync"})
    ExpectOneLineFailure(RunCli("decode " + Q(In("text.fba")) + " -o " + Q(Out("x.fap")) + flags),
                         In("text.fba") + ": bit 0: bad start code 0x322E3120");
  ASSERT_TRUE(WriteFileAtomic(In("garbage.fba"), garbage).ok());
  ExpectOneLineFailure(RunCli("decode " + Q(In("garbage.fba")) + " -o " + Q(Out("x.fap")) + " --resync"),
                       In("garbage.fba") + ": bit 0: bad start code");
  // A .fba handed to encode is binary text for the .fap reader.
  ExpectOneLineFailure(RunCli("encode " + Q(In("good.fba")) + " -o " + Q(Out("x.fba"))), In("good.fba") + ":1: ");
  ExpectOutputFolderEmpty();
}

TEST_F(CliRobustness, WrongFlagsAndOutOfRangeValues) {
  const std::string enc = "encode " + Q(In("good.fap")) + " -o " + Q(Out("x.fba"));
  ExpectOneLineFailure(RunCli(enc + " --quant 99"), "--quant");
  ExpectOneLineFailure(RunCli(enc + " --quant abc"), "--quant");
  ExpectOneLineFailure(RunCli(enc + " --intra-period 0"), "--intra-period");
  ExpectOneLineFailure(RunCli(enc + " --ranges wide"), "--ranges");
  ExpectOneLineFailure(RunCli(enc + " --frobnicate"), "--frobnicate");
  ExpectOneLineFailure(RunCli("decode " + Q(In("good.fba"))), "--output");
  ExpectOutputFolderEmpty();
}

TEST_F(CliRobustness, OutputIntoAMissingFolder) {
  const std::string nowhere = tmp_.path().string() + "/missing/deeper/";
  ExpectOneLineFailure(RunCli("encode " + Q(In("good.fap")) + " -o " + Q(nowhere + "x.fba")), nowhere + "x.fba");
  ExpectOneLineFailure(RunCli("decode " + Q(In("good.fba")) + " -o " + Q(nowhere + "x.fap")), nowhere + "x.fap");
  ExpectOneLineFailure(RunCli("synth --emotion joy -o " + Q(nowhere + "x.fap")), nowhere + "x.fap");
  EXPECT_FALSE(fs::exists(tmp_.path() / "missing"));
}

TEST_F(CliRobustness, FailureLeavesAnExistingOutputUntouched) {
  const std::string previous = "previous contents\n";
  ASSERT_TRUE(WriteFileAtomic(Out("kept.fap"), previous).ok());
  ASSERT_TRUE(WriteFileAtomic(Out("kept.fba"), previous).ok());
  ASSERT_TRUE(WriteFileAtomic(In("empty.fba"), "").ok());
  ExpectOneLineFailure(RunCli("decode " + Q(In("empty.fba")) + " -o " + Q(Out("kept.fap"))), In("empty.fba"));
  ExpectOneLineFailure(RunCli("encode " + Q(In("empty.fba")) + " -o " + Q(Out("kept.fba"))), In("empty.fba"));
  EXPECT_EQ(ReadWholeFile(Out("kept.fap")).value(), previous);
  EXPECT_EQ(ReadWholeFile(Out("kept.fba")).value(), previous);
  EXPECT_EQ(Listing(tmp_.path() / "out"), (std::set<std::string>{"kept.fap", "kept.fba"}));
}

TEST_F(CliRobustness, DamagedStreamWithAndWithoutResync) {
  const auto clean_bytes = ReadWholeFile(In("good.fba"));
  ASSERT_TRUE(clean_bytes.ok());
  ASSERT_EQ(RunCli("decode " + Q(In("good.fba")) + " -o " + Q(In("clean.fap"))).exit_code, 0);
  const auto clean = ReadFapFile(In("clean.fap"));
  ASSERT_TRUE(clean.ok());
  ASSERT_EQ(clean->track.frames.size(), 40u);

  // Four zero bytes a third of the way in: 23+ zeros in a row, which the stream cannot hold
  // anywhere but in a start code, inside the second intra period.
  std::string bad = *clean_bytes;
  for (size_t k = 0; k < 4; ++k) bad[bad.size() / 3 + k] = 0;
  ASSERT_TRUE(WriteFileAtomic(In("bad.fba"), bad).ok());

  const CommandResult strict = RunCli("decode " + Q(In("bad.fba")) + " -o " + Q(Out("strict.fap")));
  ExpectOneLineFailure(strict, In("bad.fba") + ": bit ");
  EXPECT_NE(strict.err.find("(plane "), std::string::npos) << strict.err;
  EXPECT_NE(strict.err.find("no output written"), std::string::npos) << strict.err;
  ExpectOutputFolderEmpty();

  const CommandResult loose = RunCli("decode " + Q(In("bad.fba")) + " -o " + Q(Out("loose.fap")) + " --resync");
  EXPECT_EQ(loose.exit_code, 0) << loose.err;
  EXPECT_NE(loose.err.find("fba: warning: " + In("bad.fba") + ": bit "), std::string::npos) << loose.err;
  EXPECT_NE(loose.err.find("resynchronising at the next plane start code"), std::string::npos) << loose.err;
  const auto recovered = ReadFapFile(Out("loose.fap"));
  ASSERT_TRUE(recovered.ok()) << recovered.status().message();
  const auto& got = recovered->track.frames;
  const auto& want = clean->track.frames;
  ASSERT_GT(got.size(), 10u);
  ASSERT_LT(got.size(), want.size());
  // The last two intra periods come back exactly (values and masks; frame numbers follow the
  // decoder's count, which lost the skipped planes).
  for (size_t k = 1; k <= 20; ++k) {
    ASSERT_EQ(got[got.size() - k].mask, want[want.size() - k].mask) << k;
    ASSERT_EQ(got[got.size() - k].values, want[want.size() - k].values) << k;
  }
  EXPECT_EQ(Listing(tmp_.path() / "out"), (std::set<std::string>{"loose.fap"}));
}

TEST_F(CliRobustness, TruncatedStreamWithResyncKeepsTheFramesBeforeTheCut) {
  const auto clean_bytes = ReadWholeFile(In("good.fba"));
  ASSERT_TRUE(clean_bytes.ok());
  ASSERT_TRUE(WriteFileAtomic(In("cut.fba"), clean_bytes->substr(0, clean_bytes->size() * 2 / 3)).ok());
  const CommandResult strict = RunCli("decode " + Q(In("cut.fba")) + " -o " + Q(Out("strict.fap")));
  ExpectOneLineFailure(strict, In("cut.fba") + ": bit ");
  ExpectOutputFolderEmpty();
  const CommandResult loose = RunCli("decode " + Q(In("cut.fba")) + " -o " + Q(Out("loose.fap")) + " --resync");
  EXPECT_EQ(loose.exit_code, 0) << loose.err;
  const auto recovered = ReadFapFile(Out("loose.fap"));
  ASSERT_TRUE(recovered.ok()) << recovered.status().message();
  EXPECT_GT(recovered->track.frames.size(), 10u);
  EXPECT_LT(recovered->track.frames.size(), 40u);
}

}  // namespace
}  // namespace fba
