// The fba binary end to end: --help, --version, `fba info` on the corpus and on broken
// input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fba/fap_file.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

size_t LineCount(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// A single-line error on stderr that names the file.
void ExpectOneLineErrorNaming(const testing::CommandResult& r, const std::string& file) {
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(LineCount(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("fba: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
}

TEST(Cli, HelpListsTheCommands) {
  const auto r = RunCli("--help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("info"), std::string::npos);
  EXPECT_NE(r.out.find("demo"), std::string::npos);
}

TEST(Cli, VersionPrintsTheVersion) {
  const auto r = RunCli("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("fba ", 0), 0u) << r.out;
  EXPECT_EQ(LineCount(r.out), 1u);
}

TEST(Cli, WrongFlagFails) {
  const auto top = RunCli("--no-such-flag");
  EXPECT_NE(top.exit_code, 0);
  EXPECT_EQ(LineCount(top.err), 1u) << top.err;
  const auto demo = RunCli("demo --no-such-flag");
  EXPECT_NE(demo.exit_code, 0);
  EXPECT_NE(demo.err.find("--no-such-flag"), std::string::npos) << demo.err;
  const auto sub = RunCli("info --bogus x.fap");
  EXPECT_NE(sub.exit_code, 0);
  EXPECT_NE(sub.err.find("--bogus"), std::string::npos) << sub.err;
  EXPECT_NE(RunCli("info").exit_code, 0);  // FILE is required
}

TEST(CliInfo, EveryCorpusFileSucceeds) {
  FBA_REQUIRE_SHARED();
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(testing::CorpusDir() / "fap")) {
    if (entry.path().extension() != ".fap") continue;
    ++files;
    const std::string path = entry.path().string();
    const auto r = RunCli("info " + Quoted(path));
    EXPECT_EQ(r.exit_code, 0) << path << ": " << r.err;
    auto read = ReadFapFile(path);
    ASSERT_TRUE(read.ok()) << read.status().message();
    EXPECT_NE(r.out.find("frames      " + std::to_string(read->track.frames.size()) + " "), std::string::npos)
        << path << "\n" << r.out;
    if (read->headerless) {
      EXPECT_NE(r.err.find("fba: warning: " + path + ":1: no header line"), std::string::npos) << r.err;
      EXPECT_NE(r.out.find("without header"), std::string::npos) << r.out;
    }
    // Every warning of the reader reaches stderr, one line each.
    EXPECT_EQ(LineCount(r.err), read->warnings.size()) << r.err;
  }
  EXPECT_GE(files, 20);
}

TEST(CliInfo, AngerSummaryShowsHeaderAndRanges) {
  FBA_REQUIRE_SHARED();
  const auto r = RunCli(Quoted((testing::CorpusDir() / "fap/xface/anger.fap").string()).insert(0, "info "));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const std::string line : {"format      FAP text, version 2.1\n",
                                 "name        C:\\Users\\balci\\Work\\FACE\\exml2fap\\files\\TempFile\n",
                                 "fps         25\n", "frames      108 (numbered 0..107)\n",
                                 "duration    4.320 s\n", "masks       1 distinct, 0 changes\n",
                                 "active FAPs 48\n", "warnings    none\n"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << "missing: " << line << "\n" << r.out;
  }
  // FAP 49 (head yaw) in anger goes from -3830 to 0 (checked against the file's values).
  EXPECT_NE(r.out.find("     49  head_yaw                 AU        108    -3830        0\n"), std::string::npos)
      << r.out;
}

TEST(CliInfo, HeaderlessRateComesFromFps) {
  FBA_REQUIRE_SHARED();
  const std::string path = (testing::CorpusDir() / "fap/semaine/semaine_example2.fap").string();
  const auto r = RunCli("info --fps 50 " + Quoted(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("fps         50\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("duration    1.000 s\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("masks       2 distinct, 1 change\n"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("reading it at 50 fps"), std::string::npos) << r.err;
}

TEST(CliInfo, MillisecondFrameNumbersShowTheirStep) {
  FBA_REQUIRE_SHARED();
  const auto r = RunCli("info " + Quoted((testing::CorpusDir() / "fap/semaine/semaine_example3_2008.fap").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frames      3 (numbered 1720..1800, step 40)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("name        960\n"), std::string::npos) << r.out;
}

TEST(CliInfo, FpsOnAFileWithHeaderIsIgnoredWithAWarning) {
  testing::TempDir tmp;
  const std::string path = tmp.file("h.fap");
  std::string empty_mask = "0";
  for (int i = 1; i < kNumFaps; ++i) empty_mask += " 0";
  WriteText(path, "2.1 h 10 1\n" + empty_mask + "\n0\n");
  const auto r = RunCli("info --fps 30 " + Quoted(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("fps         10\n"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("--fps 30 ignored"), std::string::npos) << r.err;
}

TEST(CliInfo, MissingFileFailsWithOneLine) {
  testing::TempDir tmp;
  const std::string path = tmp.file("nope.fap");
  ExpectOneLineErrorNaming(RunCli("info " + Quoted(path)), path);
}

TEST(CliInfo, BrokenFileFailsWithFileAndLine) {
  testing::TempDir tmp;
  const std::string path = tmp.file("broken.fap");
  WriteText(path, "2.1 b 25 1\r\n# comment\r\n0 0 1 1\r\n0 5 6\r\n");
  const auto r = RunCli("info " + Quoted(path));
  ExpectOneLineErrorNaming(r, path + ":3: expected a mask line of 68 entries (0 or 1), found 4 entries");
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliInfo, FbaStreamsGoToTheStreamInspector) {
  // Garbage behind an .fba name or behind a face object start code is never read as .fap
  // text: the stream inspector answers, and must fail on it with one line naming the file.
  testing::TempDir tmp;
  const std::string by_name = tmp.file("junk.fba");
  WriteText(by_name, "not a bitstream");
  ExpectOneLineErrorNaming(RunCli("info " + Quoted(by_name)), by_name);
  const std::string by_magic = tmp.file("junk.bin");
  WriteText(by_magic, std::string("\x00\x00\x01\xBA\xFF\xFF", 6));
  const auto r = RunCli("info " + Quoted(by_magic));
  ExpectOneLineErrorNaming(r, by_magic);
  EXPECT_EQ(r.err.find("expected a header"), std::string::npos) << "read as .fap: " << r.err;
}

// `fba demo` (now the synthesize -> encode -> decode -> render chain) is tested in
// cli_demo_test.cpp; that the embedded demo.fap is the shipped file, in tests/bench.

}  // namespace
}  // namespace fba
