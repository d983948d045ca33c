// The renderer: deterministic pictures, expressions that differ visibly from each other, and
// golden pictures of a few poses (bit-identical, committed as small PNGs).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "fba/render/face_shapes.h"
#include "fba/render/metrics.h"
#include "fba/render/renderer.h"
#include "fba/video/png.h"
#include "test_support.h"

namespace fba::render {
namespace {

FapFrame ExpressionFrame(int expression, int intensity = 63) {
  FapFrame f;
  f.mask.set(1);
  f.expression.select1 = expression;
  f.expression.intensity1 = intensity;
  return f;
}

Renderer Make(int w, int h, int supersample = 1) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.supersample = supersample;
  return Renderer::Create(DefaultFace(), o).value();
}

double MeanAbsDiff(const Image& a, const Image& b) {
  double sum = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return sum / a.rgb.size();
}

TEST(Renderer, RejectsBadOptions) {
  RenderOptions o;
  o.width = 0;
  EXPECT_FALSE(Renderer::Create(DefaultFace(), o).ok());
  o.width = 64;
  o.supersample = 5;
  EXPECT_FALSE(Renderer::Create(DefaultFace(), o).ok());
  FaceModel broken = DefaultFace();
  broken.triangles.push_back({0, 1, static_cast<uint32_t>(broken.positions.size())});
  auto r = Renderer::Create(broken, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("triangle"), std::string::npos);
}

TEST(Renderer, SameInputGivesTheSamePicture) {
  Renderer a = Make(96, 80), b = Make(96, 80);
  FapFrame f = ExpressionFrame(6);
  f.set(49, 9000);
  const Image first = a.Render(f);
  EXPECT_EQ(first.width, 96);
  EXPECT_EQ(first.height, 80);
  EXPECT_EQ(first, a.Render(f));  // again on the same renderer
  EXPECT_EQ(first, b.Render(f));  // and on another
}

TEST(Renderer, DrawsAFaceOnTheBackground) {
  Renderer r = Make(64, 64);
  const Image img = r.Render(FapFrame{});
  // The corner is background, the centre is skin (warm: red above blue).
  const Rgb8 corner = img.at(0, 0), centre = img.at(32, 30);
  EXPECT_LT(corner.r, corner.b);
  EXPECT_GT(centre.r, centre.b + 30);
}

TEST(Renderer, ArchetypalExpressionsAreDistinct) {
  Renderer r = Make(128, 128);
  std::vector<Image> images;
  for (int e = 0; e < kNumExpressions; ++e) images.push_back(r.Render(ExpressionFrame(e)));
  for (int i = 0; i < kNumExpressions; ++i)
    for (int j = i + 1; j < kNumExpressions; ++j) {
      const double psnr = Psnr(images[i], images[j]).value();
      EXPECT_LT(psnr, 38.0) << ExpressionName(i) << " vs " << ExpressionName(j);
      EXPECT_GT(MeanAbsDiff(images[i], images[j]), 0.3) << ExpressionName(i) << " vs " << ExpressionName(j);
    }
}

TEST(Renderer, IntensityScalesTheExpression) {
  Renderer r = Make(96, 96);
  const Image neutral = r.Render(FapFrame{});
  double last = INFINITY;
  for (int intensity : {8, 24, 40, 63}) {
    const double psnr = Psnr(neutral, r.Render(ExpressionFrame(6, intensity))).value();
    EXPECT_LT(psnr, last) << intensity;
    last = psnr;
  }
}

TEST(Renderer, SupersamplingSmoothsButKeepsThePicture) {
  Renderer plain = Make(96, 96, 1), smooth = Make(96, 96, 3);
  const Image a = plain.Render(FapFrame{}), b = smooth.Render(FapFrame{});
  EXPECT_NE(a, b);
  EXPECT_GT(Psnr(a, b).value(), 25.0);
}

TEST(Renderer, HighLevelFapsBlendTheirShapes) {
  // Viseme blend 63 is all select1, 0 all select2 (fba-bitstream.md §4.1).
  Renderer r = Make(64, 64);
  FapFrame v;
  v.mask.set(0);
  v.viseme.select1 = 10;
  v.viseme.select2 = 0;
  v.viseme.blend = 63;
  FapFrame jaw;
  for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n)
    if (VisemeShape(10)[static_cast<size_t>(n - 1)] != 0) jaw.set(n, static_cast<int32_t>(VisemeShape(10)[static_cast<size_t>(n - 1)]));
  EXPECT_EQ(r.Render(v), r.Render(jaw));
  v.viseme.blend = 0;
  EXPECT_EQ(r.Render(v), r.Render(FapFrame{}));
  EXPECT_EQ(EffectiveFapValues(ExpressionFrame(6, 63))[2], ExpressionShape(6)[2]);
}

// Golden pictures: 128x128 renders of a few poses. Regenerate with FBA_UPDATE_GOLDEN=1 after an
// intended change to the model or the renderer, and look at them before committing.
struct Golden {
  const char* name;
  FapFrame frame;
};

std::vector<Golden> GoldenPoses() {
  std::vector<Golden> out;
  out.push_back({"neutral", FapFrame{}});
  out.push_back({"joy", ExpressionFrame(1)});
  out.push_back({"sadness", ExpressionFrame(2)});
  out.push_back({"surprise", ExpressionFrame(6)});
  FapFrame turned;
  turned.set(3, 500);    // open jaw
  turned.set(19, 1024);  // left eye shut
  turned.set(49, 25000); // head turned to its left
  turned.set(31, 250);   // left inner brow up
  out.push_back({"jaw_wink_turn", turned});
  return out;
}

TEST(Renderer, MatchesTheGoldenPictures) {
  Renderer r = Make(128, 128);
  const auto dir = testing::SourceDir() / "tests" / "render" / "golden";
  const bool update = std::getenv("FBA_UPDATE_GOLDEN") != nullptr;
  for (const Golden& g : GoldenPoses()) {
    const Image img = r.Render(g.frame);
    const std::string path = (dir / (std::string(g.name) + ".png")).string();
    if (update) {
      ASSERT_TRUE(video::WritePng(path, img).ok());
      std::printf("golden %s %016llx\n", g.name, static_cast<unsigned long long>(ImageHash(img)));
      continue;
    }
    auto golden = video::ReadPng(path);
    ASSERT_TRUE(golden.ok()) << golden.status().message();
    EXPECT_EQ(ImageHash(*golden), ImageHash(img)) << g.name << ": the render differs from " << path
                                                   << " (PSNR " << FormatPsnr(Psnr(*golden, img).value()) << " dB)";
  }
}

}  // namespace
}  // namespace fba::render
