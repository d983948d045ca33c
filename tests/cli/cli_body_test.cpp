// Body tracks end to end: `fba convert` (BAP -> BVH -> BAP, --fps, the corpus walk and back),
// `fba render` of .bap and .bvh (deterministic, sizes, frame counts, the face on the neck),
// `fba compare` of body tracks, and malformed BVH: one-line errors with line numbers, nothing
// written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "codec/body_test_util.h"
#include "fba/bap_file.h"
#include "test_support.h"

namespace fba::testing {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A short movement: left hip and right elbow flexing, the root rising; 1e-5 rad, mm.
std::string WriteBap(const TempDir& dir, const std::string& name, int frames, double fps, int scale = 1) {
  BapTrack t;
  t.fps = fps;
  for (int i = 0; i < frames; ++i) {
    BapFrame f;
    f.frame_number = i;
    f.set(4, scale * 4000 * i);    // l_hip_flexion
    f.set(39, scale * 9000 * i);   // r_elbow_flexion
    f.set(48, scale * -2000 * i);  // skullbase_roll
    f.set(181, 10 * i);            // HumanoidRoot vertical
    t.frames.push_back(f);
  }
  auto text = WriteBapText(t);
  EXPECT_TRUE(text.ok());
  const std::string path = dir.file(name + ".bap");
  std::ofstream(path) << text->text;
  return path;
}

double NumberAfter(const std::string& text, const std::string& label) {
  const size_t at = text.find(label);
  if (at == std::string::npos) return -1;
  return std::strtod(text.c_str() + at + label.size(), nullptr);
}

TEST(CliBody, ConvertsBapToBvhAndBack) {
  TempDir tmp;
  const std::string bap = WriteBap(tmp, "move", 11, 25), bvh = tmp.file("move.bvh"), back = tmp.file("back.bap");
  auto r = RunCli("convert '" + bap + "' -o '" + bvh + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("11 frames at 25 fps, joint map 'hanim'"), std::string::npos) << r.out;
  EXPECT_EQ(Slurp(bvh).rfind("HIERARCHY\nROOT HumanoidRoot", 0), 0u);
  r = RunCli("convert '" + bvh + "' -o '" + back + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("joint map 'hanim'"), std::string::npos) << r.err;
  r = RunCli("compare '" + bap + "' '" + back + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("compared 11"), std::string::npos) << r.out;
  const double joint = NumberAfter(r.out, "joint angle error (degrees between local rotations): max ");
  EXPECT_GE(joint, 0) << r.out;
  EXPECT_LT(joint, 0.01) << r.out;
  EXPECT_LT(NumberAfter(r.out, "end-effector position error (cm): max "), 0.1) << r.out;
  // Resampled: 11 frames at 25 fps span 0.4 s, 21 frames at 50 fps.
  r = RunCli("convert '" + bvh + "' -o '" + tmp.file("fast.bap") + "' --fps 50");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("21 frames at 50 fps"), std::string::npos) << r.out;
}

TEST(CliBody, MalformedBvhGivesOneLineErrorsAndWritesNothing) {
  TempDir tmp;
  const std::string bvh = tmp.file("good.bvh");
  ASSERT_EQ(RunCli("convert '" + WriteBap(tmp, "m", 3, 25) + "' -o '" + bvh + "'").exit_code, 0);
  const std::string good = Slurp(bvh);
  struct Case {
    const char* what;
    std::string from, to;
    std::string expect;  // part of the message
  };
  const size_t motion = good.find("MOTION");
  ASSERT_NE(motion, std::string::npos);
  const std::string last_value_line = good.substr(good.rfind('\n', good.size() - 2) + 1);
  const Case cases[] = {
      {"unbalanced braces", "}\nMOTION", "MOTION", "more opening than closing braces"},
      {"channel count", "CHANNELS 3", "CHANNELS 2", "channel names after 'CHANNELS 2'"},
      {"non-numeric motion", last_value_line, "x" + last_value_line, "expected a number"},
      {"too few values", last_value_line, last_value_line.substr(0, last_value_line.rfind(' ')) + "\n", "values for frame 2"},
      {"absurd frame time", "Frame Time:", "Frame Time: 1e9\nX:", "expected a frame time in seconds"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.what;
    text.replace(at, c.from.size(), c.to);
    const std::string bad = tmp.file("bad.bvh");
    std::ofstream(bad, std::ios::binary | std::ios::trunc) << text;
    const std::string out = tmp.file("out.bap"), video = tmp.file("out.y4m"), kept = tmp.file("kept.bap");
    std::ofstream(kept) << "keep me";
    // Into a new file, over an existing one, and (once) into a video.
    std::vector<std::string> commands = {"convert '" + bad + "' -o '" + out + "'", "convert '" + bad + "' -o '" + kept + "'"};
    if (&c == &cases[0]) commands.push_back("render '" + bad + "' -o '" + video + "' --size 32x32");
    for (const std::string& cmd : commands) {
      const auto r = RunCli(cmd);
      EXPECT_EQ(r.exit_code, 1) << c.what << ": " << cmd;
      EXPECT_TRUE(std::regex_search(r.err, std::regex("^fba: [^\n]*bad\\.bvh:[0-9]+: [^\n]*\n$"))) << c.what << ": " << r.err;
      EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.what << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(out)) << c.what;
    EXPECT_FALSE(fs::exists(video)) << c.what;
    EXPECT_EQ(Slurp(kept), "keep me") << c.what;
    for (const auto& entry : fs::directory_iterator(tmp.path()))
      EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST(CliBody, RendersBodyTracksDeterministically) {
  TempDir tmp;
  const std::string bap = WriteBap(tmp, "move", 5, 25), bvh = tmp.file("move.bvh");
  ASSERT_EQ(RunCli("convert '" + bap + "' -o '" + bvh + "'").exit_code, 0);
  const std::string a = tmp.file("a.y4m"), b = tmp.file("b.y4m");
  auto r = RunCli("render '" + bap + "' -o '" + a + "' --size 64x48");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("5 frames, 64x48, 25 fps"), std::string::npos) << r.out;
  const std::string video = Slurp(a);
  EXPECT_EQ(video.rfind("YUV4MPEG2 W64 H48 F25:1", 0), 0u) << video.substr(0, 40);
  size_t frames = 0;
  for (size_t at = video.find("FRAME\n"); at != std::string::npos; at = video.find("FRAME\n", at + 1)) ++frames;
  EXPECT_EQ(frames, 5u);
  ASSERT_EQ(RunCli("render '" + bap + "' -o '" + b + "' --size 64x48").exit_code, 0);
  EXPECT_EQ(Slurp(b), video) << "the same track renders to the same bytes";
  // The BVH of the same motion, and a folder of PNGs; --frames.
  const std::string pngs = tmp.file("frames") + "/";
  r = RunCli("render '" + bvh + "' -o '" + pngs + "' --size 40x40 --frames 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(pngs + "frame_000002.png"));
  EXPECT_FALSE(fs::exists(pngs + "frame_000003.png"));
  EXPECT_NE(r.out.find("3 frames"), std::string::npos) << r.out;
}

TEST(CliBody, RendersTheFaceOnTheNeck) {
  TempDir tmp;
  const std::string bap = WriteBap(tmp, "move", 3, 25), fap = tmp.file("talk.fap");
  std::ofstream(fap) << "2.1 talk 25 3\n" << [] {
    std::string mask;
    for (int n = 1; n <= 68; ++n) mask += std::string(n == 3 ? "1" : "0") + (n < 68 ? " " : "");
    return mask + "\n0 0\n" + mask + "\n1 800\n" + mask + "\n2 1600\n";
  }();
  const std::string plain = tmp.file("plain.y4m"), face = tmp.file("face.y4m");
  ASSERT_EQ(RunCli("render '" + bap + "' -o '" + plain + "' --size 64x64").exit_code, 0);
  const auto r = RunCli("render '" + bap + "' -o '" + face + "' --size 64x64 --face '" + fap + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("with the face"), std::string::npos) << r.out;
  EXPECT_NE(Slurp(plain), Slurp(face));
  EXPECT_EQ(RunCli("render '" + bap + "' -o '" + face + "' --points-out x.csv").exit_code, 1);
}

TEST(CliBody, ComparesBodyTracks) {
  TempDir tmp;
  const std::string a = WriteBap(tmp, "a", 4, 25), b = WriteBap(tmp, "b", 4, 25, 2);
  auto r = RunCli("compare '" + a + "' '" + a + "' --render --size 48x48");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("psnr (luma, 48x48): mean inf dB"), std::string::npos) << r.out;
  EXPECT_EQ(NumberAfter(r.out, "joint angle error (degrees between local rotations): max "), 0) << r.out;
  const std::string sbs = tmp.file("sbs.y4m");
  r = RunCli("compare '" + a + "' '" + b + "' --size 48x48 -o '" + sbs + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Frame 3: l_hip_flexion 12000 against 24000 (1e-5 rad): 6.875 deg apart.
  EXPECT_NE(r.out.find("l_hip_flexion"), std::string::npos) << r.out;
  EXPECT_NEAR(NumberAfter(r.out, "l_hip_flexion                      max "), 6.87549, 1e-4) << r.out;
  EXPECT_GT(NumberAfter(r.out, "end-effector position error (cm): max "), 1) << r.out;
  EXPECT_EQ(r.out.find("mean inf dB"), std::string::npos) << r.out;
  EXPECT_EQ(Slurp(sbs).rfind("YUV4MPEG2 W144 H48", 0), 0u);
  EXPECT_EQ(RunCli("compare '" + a + "' x.fap").exit_code, 1);
}

TEST(CliBody, TheCorpusWalkConvertsAndComesBack) {
  FBA_REQUIRE_SHARED();
  TempDir tmp;
  const std::string walk = (CorpusDir() / "bvh" / "131_01.bvh").string();
  const std::string bap = tmp.file("walk.bap"), back = tmp.file("back.bvh");
  auto r = RunCli("convert '" + walk + "' -o '" + bap + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("994 frames at 120 fps"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("joint map 'cmu'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("BVH joints with no BAP: LHipJoint, RHipJoint, lhand, rhand"), std::string::npos) << r.err;
  r = RunCli("convert '" + bap + "' -o '" + back + "' --skeleton '" + walk + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli("compare '" + walk + "' '" + back + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double rotation = NumberAfter(r.out, "bvh rotation error (degrees): max ");
  EXPECT_GE(rotation, 0) << r.out;
  EXPECT_LT(rotation, 0.01) << r.out;
  const size_t at = r.out.find("bvh root position error: max ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_LT(NumberAfter(r.out.substr(at), "units = "), 0.1) << r.out;
  r = RunCli("convert '" + walk + "' -o '" + tmp.file("walk30.bap") + "' --fps 30");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("249 frames at 30 fps"), std::string::npos) << r.out;
}

// Issue 21: the walk through a stream at bap_quant 1 keeps every BAP within its quantiser's bound.
TEST(CliBody, TheCorpusWalkThroughAStreamAtBapQuant1StaysWithinTheBound) {
  FBA_REQUIRE_SHARED();
  TempDir tmp;
  const std::string walk = (CorpusDir() / "bvh" / "131_01.bvh").string();
  const std::string bap = tmp.file("walk.bap"), stream = tmp.file("walk.fba"), decoded = tmp.file("decoded.bap");
  auto r = RunCli("convert '" + walk + "' -o '" + bap + "' --fps 30");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli("encode '" + bap + "' -o '" + stream + "' --bap-quant 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli("decode '" + stream + "' -o '" + decoded + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto in = ReadBapFile(bap);
  auto out = ReadBapFile(decoded);
  ASSERT_TRUE(in.ok()) << in.status().message();
  ASSERT_TRUE(out.ok()) << out.status().message();
  ASSERT_EQ(in->track.frames.size(), 249u);
  codec::ExpectWithinStep(in->track, out->track, 1, BqpTable::kReference);
}

}  // namespace
}  // namespace fba::testing
