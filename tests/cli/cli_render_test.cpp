// `fba render` and `fba compare` end to end: outputs, frame counts and rates, metrics printed,
// and one-line errors that leave no output behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_support.h"

namespace fba::testing {
namespace {

namespace fs = std::filesystem;

// A .fap file with `frames` frames at `fps`; FAP 3 (open_jaw) ramps by `step` per frame and
// FAPs 31/32 (inner brows, both, so a decoder's left/right copy changes nothing) are `brow`.
std::string WriteFap(const TempDir& dir, const std::string& name, double fps, int frames, int step, int brow = 0) {
  std::ostringstream text;
  text << "2.1 " << name << " " << fps << " " << frames << "\n";
  std::string mask;
  for (int n = 1; n <= 68; ++n) mask += (n == 3 || n == 31 || n == 32 ? "1" : "0") + std::string(n < 68 ? " " : "");
  for (int i = 0; i < frames; ++i) text << mask << "\n" << i << " " << step * i << " " << brow << " " << brow << "\n";
  const std::string path = dir.file(name + ".fap");
  std::ofstream(path) << text.str();
  return path;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string Y4mHeader(const std::string& path) {
  const std::string all = Slurp(path);
  return all.substr(0, all.find('\n'));
}

TEST(CliRender, WritesAFolderOfPngFrames) {
  TempDir tmp;
  const std::string fap = WriteFap(tmp, "ramp", 25, 6, 100);
  const std::string out = tmp.file("frames") + "/";
  const auto r = RunCli("render '" + fap + "' -o '" + out + "' --size 48x40");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int pngs = 0;
  for (const auto& entry : fs::directory_iterator(out)) pngs += entry.path().extension() == ".png";
  EXPECT_EQ(pngs, 6);
  EXPECT_TRUE(fs::exists(out + "frame_000005.png"));
  EXPECT_NE(r.out.find("6 frames, 48x40"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
}

TEST(CliRender, Y4mCarriesTheTrackFrameRate) {
  TempDir tmp;
  for (auto [fps, tag] : {std::pair{25.0, "F25:1"}, std::pair{29.97, "F30000:1001"}, std::pair{2.0, "F2:1"}}) {
    const std::string fap = WriteFap(tmp, "rate", fps, 4, 50);
    const std::string out = tmp.file("rate.y4m");
    const auto r = RunCli("render '" + fap + "' -o '" + out + "' --size 32x24");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string header = Y4mHeader(out);
    EXPECT_NE(header.find("W32 H24"), std::string::npos) << header;
    EXPECT_NE(header.find(tag), std::string::npos) << header;
    EXPECT_EQ(fs::file_size(out), header.size() + 1 + 4 * (6 + 32 * 24 * 3 / 2));
  }
}

TEST(CliRender, FramesOptionRendersAPrefix) {
  TempDir tmp;
  const std::string fap = WriteFap(tmp, "ten", 25, 10, 40);
  const std::string out = tmp.file("three.y4m");
  const auto r = RunCli("render '" + fap + "' -o '" + out + "' --size 16x16 --frames 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fs::file_size(out), Y4mHeader(out).size() + 1 + 3 * (6 + 16 * 16 * 3 / 2));
}

TEST(CliRender, RendersACorpusTrackWithBothModels) {
  FBA_REQUIRE_SHARED();
  TempDir tmp;
  const std::string fap = (CorpusDir() / "fap" / "xface" / "test_lf.fap").string();
  const auto r = RunCli("render '" + fap + "' -o '" + tmp.file("x.y4m") + "' --size 32x32");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("43 frames"), std::string::npos) << r.out;
  const std::string wfm = (CorpusDir() / "models" / "candide3" / "candide3.wfm").string();
  const auto c = RunCli("render '" + fap + "' -o '" + tmp.file("c/") + "' --size 32x32 --frames 2 --model '" + wfm + "'");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_TRUE(fs::exists(tmp.file("c/frame_000001.png")));
}

TEST(CliRender, BadInputGivesOneLineAndNoOutput) {
  TempDir tmp;
  const std::string out = tmp.file("never.mp4");
  auto r = RunCli("render '" + tmp.file("missing.fap") + "' -o '" + out + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.fap"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  const std::string broken = tmp.file("broken.fap");
  std::ofstream(broken) << "2.1 x 25 1\n1 0 1\n";
  r = RunCli("render '" + broken + "' -o '" + out + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("broken.fap:"), std::string::npos) << r.err;

  const std::string fap = WriteFap(tmp, "ok", 25, 2, 10);
  r = RunCli("render '" + fap + "' -o '" + out + "' --size 12by12");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  r = RunCli("render '" + fap + "' -o '" + tmp.file("x.avi") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(".mp4"), std::string::npos) << r.err;
  r = RunCli("render '" + fap + "' -o '" + out + "' --size 15x16");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("even"), std::string::npos) << r.err;
  r = RunCli("render '" + fap + "' -o '" + out + "' --model nose.obj");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::exists(fap));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(tmp.path())) files += entry.is_regular_file();
  EXPECT_EQ(files, 2);  // broken.fap and ok.fap: no output and no temporary file left behind
}

TEST(CliRender, DecodesAnFbaStreamOnTheFly) {
  TempDir tmp;
  const std::string fap = WriteFap(tmp, "coded", 25, 5, 90, 60);
  const std::string fba = tmp.file("coded.fba");
  const auto enc = RunCli("encode '" + fap + "' -o '" + fba + "' --quant 0");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  const auto r = RunCli("render '" + fba + "' -o '" + tmp.file("coded.y4m") + "' --size 24x24");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("5 frames"), std::string::npos) << r.out;
  // Lossless coding: the decoded track renders exactly like the source.
  const auto c = RunCli("compare '" + fap + "' '" + fba + "' --render --size 32x32");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.out.find("fap error: max 0,"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("mean inf dB"), std::string::npos) << c.out;
}

TEST(CliCompare, IdenticalTracksRenderIdentically) {
  TempDir tmp;
  const std::string fap = WriteFap(tmp, "same", 25, 5, 120, 80);
  const auto r = RunCli("compare '" + fap + "' '" + fap + "' --render --size 48x48");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("fap error: max 0, rms 0.0000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mean inf dB"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("min inf dB"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ssim (luma, 8x8 windows): mean 1.000000, min 1.000000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("vertex error (model units): max 0.000000"), std::string::npos) << r.out;
}

TEST(CliCompare, ReportsTheFapErrorAndALowerPsnrForAChange) {
  TempDir tmp;
  const std::string a = WriteFap(tmp, "a", 25, 4, 100, 0), b = WriteFap(tmp, "b", 25, 4, 100, 150);
  const auto plain = RunCli("compare '" + a + "' '" + b + "'");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(plain.out.find("fap error: max 150"), std::string::npos) << plain.out;
  EXPECT_NE(plain.out.find("31 raise_l_i_eyebrow"), std::string::npos) << plain.out;
  EXPECT_EQ(plain.out.find("psnr"), std::string::npos);  // no rendering without --render
  const auto rendered = RunCli("compare '" + a + "' '" + b + "' --render --size 64x64 --per-frame");
  ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
  EXPECT_EQ(rendered.out.find("inf dB"), std::string::npos) << rendered.out;
  EXPECT_NE(rendered.out.find("frame 3: psnr "), std::string::npos) << rendered.out;
}

TEST(CliCompare, WritesASideBySideVideo) {
  TempDir tmp;
  const std::string a = WriteFap(tmp, "a", 25, 3, 100, 0), b = WriteFap(tmp, "b", 25, 3, 300, 0);
  const std::string out = tmp.file("sbs.y4m");
  const auto r = RunCli("compare '" + a + "' '" + b + "' -o '" + out + "' --size 40x32");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(Y4mHeader(out).find("W120 H32"), std::string::npos);  // three panels
  EXPECT_NE(r.out.find("3 side-by-side frames"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace fba::testing
