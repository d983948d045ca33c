// `fba info X.bap` end to end: the summary of every corpus .bap file, the dialect and units it
// reports, warnings on stderr, .bap text found without its extension, and one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "fba/bap_file.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;

std::string Quoted(const std::string& s) { return "'" + s + "'"; }
size_t LineCount(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }
std::string Corpus(const std::string& file) { return (testing::CorpusDir() / "bap" / file).string(); }

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string Mask(std::initializer_list<int> baps, int entries = 186) {
  std::string out;
  for (int i = 1; i <= entries; ++i) {
    if (i > 1) out += ' ';
    out += std::find(baps.begin(), baps.end(), i) != baps.end() ? '1' : '0';
  }
  return out;
}

void ExpectLines(const std::string& out, std::initializer_list<std::string> lines) {
  for (const std::string& line : lines) EXPECT_NE(out.find(line), std::string::npos) << "missing: " << line << "\n" << out;
}

TEST(CliBapInfo, SyntheticFileShowsGroupsRangesAndDegrees) {
  testing::TempDir tmp;
  const std::string path = tmp.file("wave.bap");
  WriteText(path, "3.1 wave 10 2\n" + Mask({32, 38, 181}) + "\n0 -314159 157080 -90\n" + Mask({32}) + "\n1 8726\n");
  const auto r = RunCli("info " + Quoted(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  ExpectLines(r.out, {"format      BAP text: Visage/VREng 3.1, 186 mask entries, angles in 1e-5 rad\n",
                      "units       rotations in 1e-5 rad (version 3.1), values as written; translations and extensions as "
                      "written\n",
                      "name        wave\n", "fps         10\n", "frames      2 (numbered 0..1)\n",
                      "duration    0.200 s\n", "masks       2 distinct, 1 change\n", "active BAPs 3 in 2 groups\n",
                      "  group 6: left arm 1 (2 of 5)\n",
                      "     32  l_shoulder_flexion            rot        2    -314159       8726    -180.00       5.00\n",
                      "     38  l_elbow_flexion               rot        1     157080     157080      90.00      90.00\n",
                      "  group 19: global positioning (HumanoidRoot) (1 of 6)\n",
                      "    181  HumanoidRoot_tr_vertical      trans      1        -90        -90\n", "warnings    none\n"});
}

TEST(CliBapInfo, BapTextIsRecognisedWithoutItsExtension) {
  testing::TempDir tmp;
  const std::string text = "3.2 sit 10 1\n" + Mask({10}) + "\n0 50000\n";
  const std::string path = tmp.file("body.txt");
  WriteText(path, text);
  for (const std::string& args : {"info " + Quoted(path), std::string("info -")}) {
    SCOPED_TRACE(args);
    const auto r = RunCli(args, args == "info -" ? path : "");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ExpectLines(r.out, {"format      BAP text: VREng 3.2, 186 mask entries, angles in 100000 = 180 deg\n",
                        "units       rotations in 100000 = 180 deg (version 3.2, VREng's convention), values as "
                        "written",
                        "     10  l_knee_flexion                rot        1      50000      50000      90.00      90.00\n"});
  }
  // The unit can be forced.
  const auto raw = RunCli("info --bap-angle-unit rad1e5 " + Quoted(path));
  ASSERT_EQ(raw.exit_code, 0) << raw.err;
  ExpectLines(raw.out, {"units       rotations in 1e-5 rad (option)", "      50000      50000      28.65      28.65\n"});
  // ... but not for a .fap file.
  const std::string fap = tmp.file("face.fap");
  WriteText(fap, "2.1 f 25 0\n");
  const auto wrong = RunCli("info --bap-angle-unit rad1e5 " + Quoted(fap));
  EXPECT_NE(wrong.exit_code, 0);
  EXPECT_NE(wrong.err.find("--bap-angle-unit applies to .bap files only"), std::string::npos) << wrong.err;
}

TEST(CliBapInfo, BrokenFilesFailWithOneLine) {
  testing::TempDir tmp;
  const std::string path = tmp.file("broken.bap");
  WriteText(path, "3.1 b 25 1\r\n# comment\r\n" + Mask({3}) + "\r\n0 5 6\r\n");
  const auto r = RunCli("info " + Quoted(path));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(LineCount(r.err), 1u) << r.err;
  EXPECT_EQ(r.err, "fba: " + path + ":4: expected 1 values after frame number 0 for the mask on line 3, found 2\n");
  EXPECT_TRUE(r.out.empty()) << r.out;
  // A .fap file named .bap is refused as a .bap file, with the hint.
  WriteText(path, "2.1 face 25 1\n" + Mask({3}, 68) + "\n0 1\n");
  const auto fap = RunCli("info " + Quoted(path));
  EXPECT_NE(fap.exit_code, 0);
  EXPECT_NE(fap.err.find(path + ":2: expected a mask line of 186, 295 or 296 entries (0 or 1), found 68 entries "
                                "(a .fap mask line?)"),
            std::string::npos)
      << fap.err;
  const std::string missing = tmp.file("nope.bap");
  const auto none = RunCli("info " + Quoted(missing));
  EXPECT_NE(none.exit_code, 0);
  EXPECT_EQ(LineCount(none.err), 1u) << none.err;
  EXPECT_NE(none.err.find(missing), std::string::npos) << none.err;
}

TEST(CliBapInfo, EveryCorpusFileSucceeds) {
  FBA_REQUIRE_SHARED();
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(testing::CorpusDir() / "bap")) {
    if (entry.path().extension() != ".bap") continue;
    ++files;
    const std::string path = entry.path().string();
    const auto r = RunCli("info " + Quoted(path));
    EXPECT_EQ(r.exit_code, 0) << path << ": " << r.err;
    auto read = ReadBapFile(path);
    ASSERT_TRUE(read.ok()) << read.status().message();
    ExpectLines(r.out, {"frames      " + std::to_string(read->track.frames.size()) + " ",
                        "format      BAP text: " + DescribeBapLayout(read->layout) + "\n"});
    EXPECT_EQ(LineCount(r.err), read->warnings.size()) << r.err;  // every warning, one line each
    for (const std::string& w : read->warnings) EXPECT_NE(r.err.find("fba: warning: " + w), std::string::npos);
  }
  EXPECT_EQ(files, 11);
}

TEST(CliBapInfo, GretaFileShowsTheStaleHeaderAndTheGaps) {
  FBA_REQUIRE_SHARED();
  const std::string path = Corpus("greta/frame_incrementality.bap");
  const auto r = RunCli("info " + Quoted(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectLines(r.out, {"format      BAP text: Greta 2.1, 295 mask entries, angles in 1e-5 rad, trailing blanks\n",
                      "frames      240 (numbered 3..292, with gaps); header declares 1\n",
                      "duration    9.600 s (11.600 s by frame numbers)\n",
                      "masks       5 distinct, 15 changes, 64 empty frames\n", "warnings    1 (on stderr)\n"});
  EXPECT_EQ(r.err, "fba: warning: " + path + ":1: header declares 1 frames, the file has 240; keeping the 240 present\n");
}

TEST(CliBapInfo, VrengHiShowsItsArmsInDegrees) {
  FBA_REQUIRE_SHARED();
  const auto r = RunCli("info " + Quoted(Corpus("vreng/hi.bap")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  // hi.bap's first value line starts "0 4167 -298": BAP 32 at 4167 half turns = 7.50 degrees,
  // kept as written.
  ExpectLines(r.out, {"name        hello.bap\n", "fps         15\n", "frames      49 (numbered 0..48)\n",
                      "active BAPs 20 in 6 groups\n", "  group 13: spine 4 (3 of 18)\n",
                      "    184  HumanoidRoot_rt_body_turn     rot       49"});
  auto read = ReadBapFile(Corpus("vreng/hi.bap"));
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read->track.frames[0].value(32), 4167);
  EXPECT_EQ(read->track.angle_unit, BapAngleUnit::kHalfTurn1e5);
}

}  // namespace
}  // namespace fba
