// PSNR, SSIM, the difference heat map, side-by-side panels and vertex error.
#include <gtest/gtest.h>

#include <cmath>

#include "fba/render/metrics.h"
#include "fba/render/renderer.h"

namespace fba::render {
namespace {

Image Flat(int w, int h, uint8_t v) {
  Image img(w, h);
  std::fill(img.rgb.begin(), img.rgb.end(), v);
  return img;
}

TEST(Metrics, IdenticalPicturesHaveInfinitePsnrAndUnitSsim) {
  const Image a = Flat(20, 12, 90);
  EXPECT_TRUE(std::isinf(Psnr(a, a).value()));
  EXPECT_EQ(FormatPsnr(Psnr(a, a).value()), "inf");
  EXPECT_DOUBLE_EQ(Ssim(a, a).value(), 1.0);
}

TEST(Metrics, PsnrOfAKnownError) {
  // Every luma value off by exactly 16: MSE 256, PSNR = 10 log10(255^2 / 256).
  const Image a = Flat(16, 16, 100), b = Flat(16, 16, 116);
  EXPECT_NEAR(Psnr(a, b).value(), 10 * std::log10(255.0 * 255.0 / 256.0), 1e-3);
  EXPECT_EQ(FormatPsnr(Psnr(a, b).value()), "24.05");
  EXPECT_LT(Ssim(a, b).value(), 1.0);
}

TEST(Metrics, SsimSeesStructureThatPsnrMisses) {
  // A constant shift keeps structure; noise of about the same energy destroys it.
  Image base(32, 32), shifted(32, 32), noisy(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const uint8_t v = static_cast<uint8_t>(60 + 4 * x + 2 * y);
      base.put(x, y, {v, v, v});
      const uint8_t s = static_cast<uint8_t>(v + 10);
      shifted.put(x, y, {s, s, s});
      const uint8_t n = static_cast<uint8_t>(v + (((x * 7 + y * 13) % 3) - 1) * 10);
      noisy.put(x, y, {n, n, n});
    }
  EXPECT_GT(Ssim(base, shifted).value(), Ssim(base, noisy).value());
}

TEST(Metrics, RejectsPicturesOfDifferentSizes) {
  auto r = Psnr(Flat(4, 4, 0), Flat(4, 5, 0));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("4x4 vs 4x5"), std::string::npos);
  EXPECT_FALSE(Ssim(Flat(4, 4, 0), Flat(5, 4, 0)).ok());
}

TEST(Metrics, HeatMapAndSideBySide) {
  const Image a = Flat(6, 4, 100);
  Image b = a;
  b.put(2, 1, {255, 255, 255});
  const Image heat = DifferenceHeatMap(a, b).value();
  EXPECT_EQ(heat.at(0, 0), (Rgb8{0, 0, 0}));
  EXPECT_EQ(heat.at(2, 1), (Rgb8{255, 255, 255}));  // 155 levels: past the top of the scale
  const Image sbs = SideBySide(a, b).value();
  EXPECT_EQ(sbs.width, 18);
  EXPECT_EQ(sbs.height, 4);
  EXPECT_EQ(sbs.at(2, 1), a.at(2, 1));
  EXPECT_EQ(sbs.at(8, 1), b.at(2, 1));
  EXPECT_EQ(sbs.at(14, 1), heat.at(2, 1));
}

TEST(Metrics, VertexDisplacement) {
  std::vector<Vec3f> a = {{0, 0, 0}, {1, 0, 0}}, b = {{0, 0, 0}, {1, 3, 4}};
  const VertexError e = VertexDisplacement(a, b).value();
  EXPECT_DOUBLE_EQ(e.max, 5.0);
  EXPECT_NEAR(e.rms, std::sqrt(25.0 / 2), 1e-12);
  EXPECT_FALSE(VertexDisplacement(a, {{0, 0, 0}}).ok());
}

TEST(Metrics, PsnrFallsAsAFapChangeGrows) {
  RenderOptions o;
  o.width = 128;
  o.height = 128;
  Renderer r = Renderer::Create(DefaultFace(), o).value();
  FapFrame base;
  base.set(3, 100);
  const Image reference = r.Render(base);
  double last_psnr = INFINITY, last_ssim = 1.0, last_vertex = 0;
  for (int delta : {25, 50, 100, 200, 400, 800}) {
    FapFrame changed = base;
    changed.set(3, 100 + delta);
    const Image img = r.Render(changed);
    const double psnr = Psnr(reference, img).value(), ssim = Ssim(reference, img).value();
    EXPECT_LT(psnr, last_psnr) << "delta " << delta;
    EXPECT_LE(ssim, last_ssim) << "delta " << delta;
    std::vector<Vec3f> p0, p1;
    Deformer(r.model()).Pose(EffectiveFapValues(base), p0);
    Deformer(r.model()).Pose(EffectiveFapValues(changed), p1);
    const double vertex = VertexDisplacement(p0, p1).value().max;
    EXPECT_GT(vertex, last_vertex);
    last_psnr = psnr;
    last_ssim = ssim;
    last_vertex = vertex;
  }
  EXPECT_LT(last_psnr, 30.0);
}

}  // namespace
}  // namespace fba::render
