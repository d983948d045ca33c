// Video output: MP4 (probed back with libavformat), Y4M, PNG folders, frame rates, atomic files.
#include <gtest/gtest.h>

#include <filesystem>

#include "fba/fap_file.h"
#include "fba/render/face_shapes.h"
#include "fba/render/renderer.h"
#include "fba/video/png.h"
#include "fba/video/video_writer.h"
#include "test_support.h"

namespace fba::video {
namespace {

namespace fs = std::filesystem;
using render::Image;

std::vector<Image> Frames(int count, int w, int h) {
  render::RenderOptions o;
  o.width = w;
  o.height = h;
  render::Renderer r = render::Renderer::Create(render::DefaultFace(), o).value();
  std::vector<Image> out;
  for (int i = 0; i < count; ++i) {
    FapFrame f;
    f.set(3, 60 * i);
    out.push_back(r.Render(f));
  }
  return out;
}

void WriteAll(const std::string& path, const std::vector<Image>& frames, double fps, VideoOptions options = {}) {
  auto w = VideoWriter::Open(path, frames[0].width, frames[0].height, fps, options);
  ASSERT_TRUE(w.ok()) << w.status().message();
  for (const Image& f : frames) ASSERT_TRUE((*w)->Write(f).ok());
  ASSERT_TRUE((*w)->Close().ok());
  EXPECT_EQ((*w)->frames_written(), static_cast<int64_t>(frames.size()));
}

TEST(Video, OutputKindFollowsThePath) {
  testing::TempDir tmp;
  EXPECT_EQ(OutputKindForPath("a.mp4").value(), OutputKind::kMp4);
  EXPECT_EQ(OutputKindForPath("A.MP4").value(), OutputKind::kMp4);
  EXPECT_EQ(OutputKindForPath("x/a.y4m").value(), OutputKind::kY4m);
  EXPECT_EQ(OutputKindForPath("frames/").value(), OutputKind::kPngFolder);
  EXPECT_EQ(OutputKindForPath(tmp.path().string()).value(), OutputKind::kPngFolder);
  auto bad = OutputKindForPath("a.avi");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find(".mp4"), std::string::npos);
}

TEST(Video, FrameRatesBecomeExactFractions) {
  EXPECT_EQ(FrameRateFraction(25).value().num, 25);
  EXPECT_EQ(FrameRateFraction(25).value().den, 1);
  EXPECT_EQ(FrameRateFraction(29.97).value().num, 30000);
  EXPECT_EQ(FrameRateFraction(29.97).value().den, 1001);
  EXPECT_EQ(FrameRateFraction(2).value().num, 2);
  EXPECT_EQ(FrameRateFraction(12.5).value().num, 25);
  EXPECT_EQ(FrameRateFraction(12.5).value().den, 2);
  EXPECT_FALSE(FrameRateFraction(0).ok());
  EXPECT_FALSE(FrameRateFraction(-3).ok());
}

TEST(Video, Mp4HasTheFramesSizeAndRate) {
  testing::TempDir tmp;
  const auto frames = Frames(7, 64, 48);
  for (double fps : {25.0, 29.97, 2.0}) {
    const std::string path = tmp.file("v" + std::to_string(static_cast<int>(fps * 100)) + ".mp4");
    WriteAll(path, frames, fps);
    const VideoInfo info = ProbeVideo(path).value();
    EXPECT_EQ(info.frames, 7);
    EXPECT_EQ(info.width, 64);
    EXPECT_EQ(info.height, 48);
    EXPECT_NEAR(info.fps, fps, 1e-3 * fps);
  }
}

TEST(Video, Mpeg4Part2FallbackWorksToo) {
  testing::TempDir tmp;
  const std::string path = tmp.file("part2.mp4");
  VideoOptions o;
  o.force_mpeg4 = true;
  WriteAll(path, Frames(5, 64, 64), 25, o);
  const VideoInfo info = ProbeVideo(path).value();
  EXPECT_EQ(info.codec, "mpeg4");
  EXPECT_EQ(info.frames, 5);
}

TEST(Video, Y4mIsRawYuv420) {
  testing::TempDir tmp;
  const std::string path = tmp.file("v.y4m");
  WriteAll(path, Frames(3, 32, 16), 2);
  const std::string header = "YUV4MPEG2 W32 H16 F2:1 Ip A1:1 C420jpeg XCOLORRANGE=LIMITED\n";
  EXPECT_EQ(fs::file_size(path), header.size() + 3 * (6 + 32 * 16 * 3 / 2));
  const VideoInfo info = ProbeVideo(path).value();
  EXPECT_EQ(info.frames, 3);
  EXPECT_EQ(info.width, 32);
}

TEST(Video, PngFolderHoldsTheExactFrames) {
  testing::TempDir tmp;
  const std::string dir = tmp.file("frames") + "/";
  const auto frames = Frames(3, 40, 30);
  WriteAll(dir, frames, 25);
  for (int i = 0; i < 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", i);
    const Image back = ReadPng(dir + name).value();
    EXPECT_EQ(back, frames[static_cast<size_t>(i)]) << name;
  }
}

TEST(Video, AnUnfinishedVideoLeavesNoFile) {
  testing::TempDir tmp;
  const std::string path = tmp.file("never.mp4");
  {
    auto w = VideoWriter::Open(path, 64, 64, 25);
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE((*w)->Write(Frames(1, 64, 64)[0]).ok());
  }  // destroyed without Close()
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(tmp.path()));
}

TEST(Video, RejectsWrongSizes) {
  testing::TempDir tmp;
  auto odd = VideoWriter::Open(tmp.file("odd.mp4"), 63, 64, 25);
  ASSERT_FALSE(odd.ok());
  EXPECT_NE(odd.status().message().find("even"), std::string::npos);
  auto w = VideoWriter::Open(tmp.file("v.mp4"), 64, 64, 25);
  ASSERT_TRUE(w.ok());
  EXPECT_FALSE((*w)->Write(Image(32, 32)).ok());
}

TEST(Png, RoundTripsAndRejectsGarbage) {
  Image img(5, 3);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<uint8_t>(i * 37);
  EXPECT_EQ(DecodePng(EncodePng(img), "x").value(), img);
  EXPECT_EQ(EncodePng(img), EncodePng(img));
  auto bad = DecodePng("not a png", "junk.png");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("junk.png"), std::string::npos);
  std::string cut = EncodePng(img);
  cut.resize(cut.size() - 20);
  EXPECT_FALSE(DecodePng(cut, "cut.png").ok());
}

TEST(Video, RenderingAnXfaceTrackGivesTheRightMp4) {
  FBA_REQUIRE_SHARED();
  const std::string fap = (testing::CorpusDir() / "fap" / "xface" / "anger.fap").string();
  const FapTrack track = ReadFapFile(fap).value().track;
  testing::TempDir tmp;
  const std::string out = tmp.file("anger.mp4");
  const auto run = testing::RunCli("render '" + fap + "' -o '" + out + "' --size 96x64");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const VideoInfo info = ProbeVideo(out).value();
  EXPECT_EQ(info.frames, static_cast<int64_t>(track.frames.size()));
  EXPECT_EQ(info.frames, 108);
  EXPECT_EQ(info.width, 96);
  EXPECT_EQ(info.height, 64);
  EXPECT_NEAR(info.fps, track.fps, 1e-6);
}

}  // namespace
}  // namespace fba::video
