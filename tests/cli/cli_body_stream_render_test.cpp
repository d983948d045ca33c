// `fba render X.fba` for streams with body data: a body-only stream (object mask 2) plays on the
// figure and a face + body stream (mask 3) plays the body with the face on its neck, picture for
// picture the same as rendering the tracks `fba decode` writes from that stream.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fba/bap_file.h"
#include "test_support.h"

namespace fba::testing {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

size_t CountFrames(const std::string& y4m) {
  size_t frames = 0;
  for (size_t at = y4m.find("FRAME\n"); at != std::string::npos; at = y4m.find("FRAME\n", at + 1)) ++frames;
  return frames;
}

// A short movement (1e-5 rad, mm): a hip, an elbow and the head turning, the root rising.
std::string WriteBap(const TempDir& dir, int frames) {
  BapTrack t;
  t.fps = 25;
  for (int i = 0; i < frames; ++i) {
    BapFrame f;
    f.frame_number = i;
    f.set(4, 5000 * i);     // l_hip_flexion
    f.set(39, -9000 * i);   // r_elbow_flexion
    f.set(48, 3000 * i);    // skullbase_roll
    f.set(181, 15 * i);     // HumanoidRoot vertical
    t.frames.push_back(f);
  }
  auto text = WriteBapText(t);
  EXPECT_TRUE(text.ok());
  const std::string path = dir.file("body.bap");
  std::ofstream(path) << text->text;
  return path;
}

// The jaw opening over `frames` frames at 25 fps.
std::string WriteFap(const TempDir& dir, int frames) {
  std::string mask;
  for (int n = 1; n <= 68; ++n) mask += std::string(n == 3 ? "1" : "0") + (n < 68 ? " " : "");
  std::string text = "2.1 talk 25 " + std::to_string(frames) + "\n";
  for (int i = 0; i < frames; ++i) text += mask + "\n" + std::to_string(i) + " " + std::to_string(700 * i) + "\n";
  const std::string path = dir.file("face.fap");
  std::ofstream(path) << text;
  return path;
}

TEST(CliBodyStreamRender, BodyOnlyStreamRendersAsItsDecodedTrack) {
  TempDir tmp;
  const std::string bap = WriteBap(tmp, 6), fba = tmp.file("body.fba"), decoded = tmp.file("decoded.bap");
  ASSERT_EQ(RunCli("encode '" + bap + "' -o '" + fba + "'").exit_code, 0);
  ASSERT_EQ(RunCli("decode '" + fba + "' -o '" + decoded + "'").exit_code, 0);
  const std::string from_stream = tmp.file("stream.y4m"), from_track = tmp.file("track.y4m");
  auto r = RunCli("render '" + fba + "' -o '" + from_stream + "' --size 64x48");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("6 frames, 64x48, 25 fps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(body, "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("with the face"), std::string::npos) << r.out;
  ASSERT_EQ(RunCli("render '" + decoded + "' -o '" + from_track + "' --size 64x48").exit_code, 0);
  const std::string video = Slurp(from_stream);
  EXPECT_EQ(CountFrames(video), 6u);
  EXPECT_EQ(video, Slurp(from_track)) << "the stream and its decoded .bap render to the same bytes";
  // From standard input, and with --frames.
  const std::string piped = tmp.file("piped.y4m");
  r = RunCli("render - -o '" + piped + "' --size 64x48", fba);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Slurp(piped), video);
  ASSERT_EQ(RunCli("render '" + fba + "' -o '" + piped + "' --size 64x48 --frames 2").exit_code, 0);
  EXPECT_EQ(CountFrames(Slurp(piped)), 2u);
  // The motion shows: the first and last pictures differ.
  const size_t first = video.find("FRAME\n"), last = video.rfind("FRAME\n");
  const size_t picture = 64 * 48 * 3 / 2;
  EXPECT_NE(video.substr(first, picture), video.substr(last, picture));
  // Feature points are a face's.
  EXPECT_EQ(RunCli("render '" + fba + "' -o '" + piped + "' --points-out '" + tmp.file("p.csv") + "'").exit_code, 1);
}

TEST(CliBodyStreamRender, FaceAndBodyStreamRendersTheFaceOnTheNeck) {
  TempDir tmp;
  const std::string bap = WriteBap(tmp, 5), fap = WriteFap(tmp, 5), fba = tmp.file("both.fba");
  ASSERT_EQ(RunCli("encode '" + fap + "' --bap '" + bap + "' -o '" + fba + "'").exit_code, 0);
  const std::string face = tmp.file("decoded.fap"), body = tmp.file("decoded.bap");
  ASSERT_EQ(RunCli("decode '" + fba + "' -o '" + face + "' --bap-out '" + body + "'").exit_code, 0);
  const std::string from_stream = tmp.file("stream.y4m"), from_tracks = tmp.file("tracks.y4m");
  auto r = RunCli("render '" + fba + "' -o '" + from_stream + "' --size 64x64");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("5 frames, 64x64, 25 fps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("with the face"), std::string::npos) << r.out;
  r = RunCli("render '" + body + "' --face '" + face + "' -o '" + from_tracks + "' --size 64x64");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string video = Slurp(from_stream);
  EXPECT_EQ(CountFrames(video), 5u);
  EXPECT_EQ(video, Slurp(from_tracks)) << "the stream and its decoded .bap + .fap render to the same bytes";
  // The face is there: the body alone renders differently.
  const std::string body_only = tmp.file("body_only.y4m");
  ASSERT_EQ(RunCli("render '" + body + "' -o '" + body_only + "' --size 64x64").exit_code, 0);
  EXPECT_NE(Slurp(body_only), video);
  // The stream carries its own face: a second one is an error, and nothing is written.
  const std::string refused = tmp.file("refused.y4m");
  r = RunCli("render '" + fba + "' --face '" + fap + "' -o '" + refused + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("carries its own face"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(refused));
}

TEST(CliBodyStreamRender, BodyOnlyStreamTakesAFaceTrack) {
  TempDir tmp;
  const std::string bap = WriteBap(tmp, 4), fap = WriteFap(tmp, 4), fba = tmp.file("body.fba");
  ASSERT_EQ(RunCli("encode '" + bap + "' -o '" + fba + "'").exit_code, 0);
  const std::string decoded = tmp.file("decoded.bap");
  ASSERT_EQ(RunCli("decode '" + fba + "' -o '" + decoded + "'").exit_code, 0);
  const std::string a = tmp.file("a.y4m"), b = tmp.file("b.y4m");
  auto r = RunCli("render '" + fba + "' --face '" + fap + "' -o '" + a + "' --size 48x48");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("with the face"), std::string::npos) << r.out;
  ASSERT_EQ(RunCli("render '" + decoded + "' --face '" + fap + "' -o '" + b + "' --size 48x48").exit_code, 0);
  EXPECT_EQ(Slurp(a), Slurp(b));
}

}  // namespace
}  // namespace fba::testing
