// `fba demo`: the whole chain on built-in data. It must write its four files, print a summary
// whose numbers are those of the files it wrote, give the same stream every run, and work from
// any folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fba/fap_file.h"
#include "fba/track_metrics.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::RunCli;

std::string Quoted(const std::string& s) { return "'" + s + "'"; }

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string Format(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

TEST(CliDemo, WritesItsFilesAndSummarizesThem) {
  testing::TempDir tmp;
  const std::filesystem::path dir = tmp.path() / "out";
  const auto r = RunCli("demo -o " + Quoted(dir.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;

  const std::string mp4 = Slurp(dir / "side_by_side.mp4");
  ASSERT_GT(mp4.size(), 1000u);
  EXPECT_EQ(mp4.substr(4, 4), "ftyp");  // an ISO base media file
  const std::string stream = Slurp(dir / "stream.fba");
  ASSERT_FALSE(stream.empty());
  auto original = ReadFapFile((dir / "original.fap").string());
  auto decoded = ReadFapFile((dir / "decoded.fap").string());
  ASSERT_TRUE(original.ok()) << original.status().message();
  ASSERT_TRUE(decoded.ok()) << decoded.status().message();
  const FapTrack& a = original->track;
  ASSERT_EQ(a.frames.size(), decoded->track.frames.size());
  ASSERT_GE(a.frames.size(), 100u);  // several seconds of animation

  // The printed figures are those of the files.
  const double bits_per_frame = 8.0 * static_cast<double>(stream.size()) / static_cast<double>(a.frames.size());
  EXPECT_NE(r.out.find(": " + std::to_string(stream.size()) + " bytes\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(Format("%.2f kbit/s", bits_per_frame * a.fps / 1000)), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(Format("%.1f bits/frame", bits_per_frame)), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(".fap text " + std::to_string(Slurp(dir / "original.fap").size()) + " bytes"),
            std::string::npos)
      << r.out;
  const TrackError e = CompareTracks(a, decoded->track);
  EXPECT_GT(e.max_abs, 0);  // lossy: quantised
  EXPECT_NE(r.out.find("fap error   max " + Format("%g", e.max_abs) + ", rms " + Format("%.2f", e.rms)),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("zlib-9 of it"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PSNR mean"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SSIM mean"), std::string::npos) << r.out;
  // The stream is several times smaller than the text it came from.
  EXPECT_LT(stream.size() * 5, Slurp(dir / "original.fap").size());
}

TEST(CliDemo, RunsFromAnyFolderIntoFbaDemoAndIsDeterministic) {
  testing::TempDir first, second;
  ASSERT_EQ(RunCli("demo -o " + Quoted((first.path() / "x").string())).exit_code, 0);
  const std::string out = second.file("out");
  const std::string cmd = "cd " + Quoted(second.path().string()) + " && " + Quoted(testing::CliPath()) + " demo >" +
                          Quoted(out) + " 2>&1 </dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Slurp(out);
  const std::filesystem::path dir = second.path() / "fba-demo";
  for (const char* name : {"original.fap", "stream.fba", "decoded.fap", "side_by_side.mp4"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / name)) << name;
  EXPECT_EQ(Slurp(dir / "stream.fba"), Slurp(first.path() / "x" / "stream.fba"));
  EXPECT_EQ(Slurp(dir / "decoded.fap"), Slurp(first.path() / "x" / "decoded.fap"));
}

TEST(CliDemo, UnwritableOutputIsAOneLineError) {
  testing::TempDir tmp;
  const std::string file = tmp.file("plain-file");
  std::ofstream(file) << "x";
  const auto r = RunCli("demo -o " + Quoted(file));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
}

// `fba demo --analysis`: the analysis side end to end. With a landmark file that does not exist it
// warns and measures a track it synthesises itself; its printed figures are those of its files.
TEST(CliDemo, AnalysisSendsWhatItRecognisesAndPrintsTheFiguresOfItsFiles) {
  testing::TempDir tmp;
  const std::filesystem::path dir = tmp.path() / "analysis";
  const auto r = RunCli("demo --analysis --landmarks " + Quoted((tmp.path() / "absent.csv").string()) + " -o " +
                        Quoted(dir.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("absent.csv: no such file; the demo synthesises and measures its own track"), std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("the built-in mixed timeline"), std::string::npos) << r.out;
  // The mixed timeline's emotions are recognised in it (joy, worry = fear, surprise, anger).
  for (const char* label : {"joy (", "fear (", "surprise (", "anger ("})
    EXPECT_NE(r.out.find(label), std::string::npos) << label << "\n" << r.out;
  EXPECT_EQ(Slurp(dir / "side_by_side.mp4").substr(4, 4), "ftyp");
  const std::string stream = Slurp(dir / "stream.fba");
  auto estimate = ReadFapFile((dir / "estimate.fap").string());
  auto sent = ReadFapFile((dir / "sent.fap").string());
  auto decoded = ReadFapFile((dir / "decoded.fap").string());
  ASSERT_TRUE(estimate.ok() && sent.ok() && decoded.ok());
  const size_t frames = estimate->track.frames.size();
  ASSERT_EQ(frames, 200u);
  ASSERT_EQ(sent->track.frames.size(), frames);
  ASSERT_EQ(decoded->track.frames.size(), frames);
  EXPECT_NE(Slurp(dir / "sent.fap"), Slurp(dir / "estimate.fap")) << "the recognised profiles are sent";
  const double bits_per_frame = 8.0 * static_cast<double>(stream.size()) / static_cast<double>(frames);
  EXPECT_NE(r.out.find(Format("%.1f bits/frame", bits_per_frame)), std::string::npos) << r.out;
  const TrackError e = CompareTracks(estimate->track, sent->track);
  EXPECT_GT(e.max_abs, 0);
  EXPECT_NE(r.out.find("sent vs estimate: max " + Format("%g", e.max_abs) + ", rms " + Format("%.2f", e.rms)),
            std::string::npos)
      << r.out;
  std::ifstream report(dir / "recognition.csv");
  std::string header;
  std::getline(report, header);
  EXPECT_EQ(header.rfind("frame,time,label,", 0), 0u) << header;
}

TEST(CliDemo, AnalysisOnTheOpenFaceCorpusFile) {
  if (!testing::HaveShared()) GTEST_SKIP() << "no ../shared corpus";
  testing::TempDir tmp;
  const std::string csv = (testing::CorpusDir() / "landmarks/openface/OpenFace_Test.csv").string();
  const auto r = RunCli("demo --analysis --landmarks " + Quoted(csv) + " -o " + Quoted((tmp.path() / "o").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("OpenFace_Test.csv (OpenFace 2.x CSV"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("estimate    100 frames at 25 fps"), std::string::npos) << r.out;
  EXPECT_EQ(RunCli("demo --landmarks " + Quoted(csv)).exit_code, 1) << "--landmarks goes with --analysis";
}

}  // namespace
}  // namespace fba
