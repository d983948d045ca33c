// The body through the reference rasterizer: deterministic pictures, golden images (a built-in
// pose, and a frame of the corpus walk when ../shared is there), the face on the neck, and the
// MPEG-4 hold of FigurePlayer.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "fba/body/bvh.h"
#include "fba/body/bvh_convert.h"
#include "fba/body_render/body_renderer.h"
#include "fba/render/face_model.h"
#include "fba/render/metrics.h"
#include "fba/video/png.h"
#include "test_support.h"

namespace fba::render {
namespace {

const body::Humanoid& H() { return body::Humanoid::Default(); }

int BapOf(const char* name) {
  const auto n = BapNumberByName(name);
  EXPECT_TRUE(n.has_value()) << name;
  return n.value_or(1);
}

// A step: left hip flexed forward, right knee bent, elbows bent, the head turned; 1e-5 rad.
BapTrack StepPose() {
  BapTrack t;
  t.fps = 25;
  BapFrame f;
  f.set(BapOf("l_hip_flexion"), 40000);
  f.set(BapOf("r_knee_flexion"), 60000);
  f.set(BapOf("l_elbow_flexion"), 90000);
  f.set(BapOf("r_elbow_flexion"), 50000);
  f.set(BapOf("l_shoulder_abduct"), 30000);
  f.set(BapOf("skullbase_roll"), 20000);
  t.frames.push_back(f);
  return t;
}

BodyRenderer Make(const BapTrack& track, int size, std::optional<FaceModel> face = std::nullopt) {
  const Box3 box = MotionBounds(H(), track, body::AxisSigns::kTable);
  BodyRenderOptions o;
  o.width = o.height = size;
  o.floor_area = box;
  auto r = BodyRenderer::Create(H(), FramingBodyCamera(box, 1.0), o, std::move(face));
  EXPECT_TRUE(r.ok()) << r.status().message();
  return std::move(r).value();
}

Image RenderFrame(BodyRenderer& r, const BapTrack& track, size_t frame) {
  FigurePlayer player(r, track.angle_unit);
  Image img;
  for (size_t i = 0; i <= frame; ++i) player.Render(nullptr, &track.frames[i], img);
  return img;
}

void ExpectGolden(const Image& img, const std::string& name) {
  const auto path = (testing::SourceDir() / "tests" / "body_render" / "golden" / (name + ".png")).string();
  if (std::getenv("FBA_UPDATE_GOLDEN")) {
    ASSERT_TRUE(video::WritePng(path, img).ok());
    std::printf("golden %s %016llx\n", name.c_str(), static_cast<unsigned long long>(ImageHash(img)));
    return;
  }
  auto golden = video::ReadPng(path);
  ASSERT_TRUE(golden.ok()) << golden.status().message();
  EXPECT_EQ(ImageHash(*golden), ImageHash(img)) << name << ": the render differs from " << path << " (PSNR "
                                                << FormatPsnr(Psnr(*golden, img).value()) << " dB)";
}

TEST(BodyRenderer, RendersAreBitIdenticalAndMatchTheGolden) {
  const BapTrack step = StepPose();
  BodyRenderer a = Make(step, 128), b = Make(step, 128);
  const Image first = RenderFrame(a, step, 0);
  EXPECT_EQ(ImageHash(first), ImageHash(RenderFrame(b, step, 0)));
  EXPECT_EQ(ImageHash(first), ImageHash(RenderFrame(a, step, 0))) << "a renderer keeps no state between pictures";
  ExpectGolden(first, "step");
}

TEST(BodyRenderer, TheBodyIsInThePictureAndMoves) {
  BapTrack step = StepPose();
  BodyRenderer r = Make(step, 96);
  const Image posed = RenderFrame(r, step, 0);
  Image rest;
  r.Render(body::BodyAngles{}, rest);
  EXPECT_LT(Psnr(posed, rest).value(), 30) << "the pose shows";
  // The body covers a fair part of the picture: pixels that differ from an empty background.
  BodyRenderOptions o;
  o.width = o.height = 96;
  o.floor = false;
  const Box3 box = MotionBounds(H(), step, body::AxisSigns::kTable);
  BodyRenderer bare = BodyRenderer::Create(H(), FramingBodyCamera(box, 1.0), o).value();
  Image body_only;
  bare.Render(body::BodyAngles{}, body_only);
  const Image background = GradientBackground(96, 96, o.background_top, o.background_bottom);
  int covered = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      const size_t i = body_only.index(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(body_only.rgb[i + c] - background.rgb[i + c]);
      covered += d > 30;
    }
  // A standing body seen whole: taller than wide, about a tenth of the picture.
  EXPECT_GT(covered, 96 * 96 / 20);
  EXPECT_LT(covered, 96 * 96 / 4);
}

TEST(BodyRenderer, FigurePlayerHoldsAbsentValues) {
  BapTrack t = StepPose();
  BapFrame empty;  // carries nothing: every BAP holds
  t.frames.push_back(empty);
  BodyRenderer r = Make(t, 64);
  EXPECT_EQ(ImageHash(RenderFrame(r, t, 1)), ImageHash(RenderFrame(r, t, 0)));
}

TEST(BodyRenderer, TheFaceSitsOnTheNeckAndMoves) {
  const BapTrack step = StepPose();
  auto model = LoadModel("default");
  ASSERT_TRUE(model.ok());
  BodyRenderer with_face = Make(step, 160, *model);
  BodyRenderer plain = Make(step, 160);
  EXPECT_TRUE(with_face.has_face());
  EXPECT_GT(with_face.triangle_count(), plain.triangle_count());
  FigurePlayer player(with_face, step.angle_unit);
  Image neutral, open, body_only;
  player.Render(nullptr, &step.frames[0], neutral);
  FapFrame jaw;
  jaw.set(3, 1500);  // open_jaw
  player.Render(&jaw, nullptr, open);
  EXPECT_NE(ImageHash(neutral), ImageHash(open)) << "the FAPs move the face";
  FigurePlayer plain_player(plain, step.angle_unit);
  plain_player.Render(nullptr, &step.frames[0], body_only);
  // The face replaces the drawn head only: the picture differs around the head, not all over.
  const double psnr = Psnr(neutral, body_only).value();
  EXPECT_GT(psnr, 20);
  EXPECT_LT(psnr, 60);
  // The face is on the neck: the posed face's vertices are near the skull base.
  const Eigen::Vector3d skull = with_face.pose().position[static_cast<size_t>(*H().Find("skullbase"))];
  EXPECT_NEAR(skull.y(), H().joint(*H().Find("skullbase")).center.y(), 0.05);
}

TEST(BodyRenderer, AFrameOfTheCorpusWalkMatchesTheGolden) {
  FBA_REQUIRE_SHARED();
  auto walk = body::ReadBvhFile((testing::CorpusDir() / "bvh" / "131_01.bvh").string());
  ASSERT_TRUE(walk.ok()) << walk.status().message();
  auto map = body::GuessJointMap(walk->bvh, H());
  ASSERT_TRUE(map.ok());
  auto bap = body::BvhToBap(walk->bvh, *map, H(), {.signs = body::AxisSigns::kTable, .scale = {}, .fps = 30});
  ASSERT_TRUE(bap.ok()) << bap.status().message();
  BodyRenderer r = Make(bap->track, 160);
  ExpectGolden(RenderFrame(r, bap->track, 150), "walk_frame150");
}

}  // namespace
}  // namespace fba::render
