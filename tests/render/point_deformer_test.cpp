// PointDeformer poses a subset of vertices with the Deformer's own arithmetic: the analysis fit
// relies on seeing exactly the positions a render would, so equality is bit for bit.
#include <gtest/gtest.h>

#include <random>

#include "fba/render/deform.h"
#include "fba/render/face_model.h"
#include "fba/render/renderer.h"

namespace fba::render {
namespace {

FapValues RandomValues(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  FapValues v{};
  for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
    const double scale = Fap(n).unit == FapUnit::kAU ? 20000 : 400;
    v[static_cast<size_t>(n - 1)] = std::round(u(rng) * scale);
  }
  v[3 - 1] = std::fabs(v[3 - 1]);  // open_jaw is unidirectional
  return v;
}

void ExpectSameAsDeformer(const FaceModel& model, const std::vector<uint32_t>& vertices) {
  PointDeformer points(model, vertices);
  ASSERT_EQ(points.size(), vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) EXPECT_EQ(points.rest()[i], model.positions[vertices[i]]);
  std::mt19937 rng(11);
  std::vector<Vec3f> full, some;
  for (int trial = 0; trial < 20; ++trial) {
    const FapValues v = trial == 0 ? FapValues{} : RandomValues(rng);
    Deformer(model).Pose(v, full);
    points.Pose(v, some);
    ASSERT_EQ(some.size(), vertices.size());
    for (size_t i = 0; i < vertices.size(); ++i)
      ASSERT_EQ(some[i], full[vertices[i]]) << "vertex " << vertices[i] << ", trial " << trial;
  }
}

TEST(PointDeformer, FeaturePointsPoseBitForBitAsTheFullMesh) {
  const FaceModel model = DefaultFace();
  std::vector<uint32_t> vertices;
  for (const auto& [id, v] : model.feature_vertices) vertices.push_back(v);
  ExpectSameAsDeformer(model, vertices);
}

TEST(PointDeformer, AnySubsetInAnyOrderWithRepeats) {
  const FaceModel model = DefaultFace();
  // Lids, eyeballs (not their poles), jaw, tongue, ears, neck: every rig path.
  std::vector<uint32_t> vertices = {model.eyes[0]->lids.front(), model.eyes[1]->eyeball.back(),
                                    model.jaw->vertices.back().vertex, model.head.back().vertex,
                                    *model.feature_vertex({6, 1}), *model.feature_vertex({10, 2}),
                                    *model.feature_vertex({2, 1}), *model.feature_vertex({2, 1})};
  ExpectSameAsDeformer(model, vertices);
}

TEST(Renderer, ProjectToPixelsMatchesTheFramingCamera) {
  auto renderer = Renderer::Create(DefaultFace(), {.width = 512, .height = 256, .camera = std::nullopt});
  ASSERT_TRUE(renderer.ok());
  // The camera looks at its target: the target lands in the picture's centre.
  const auto centre = renderer->ProjectToPixels(renderer->camera().target);
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR((*centre)[0], 256, 1e-3);
  EXPECT_NEAR((*centre)[1], 128, 1e-3);
  // x to the face's left is to the viewer's right; y up is up in the picture (smaller row).
  const auto right = renderer->ProjectToPixels(renderer->camera().target + Vec3f{0.1f, 0.1f, 0});
  EXPECT_GT((*right)[0], 256);
  EXPECT_LT((*right)[1], 128);
  EXPECT_FALSE(renderer->ProjectToPixels(renderer->camera().eye + Vec3f{0, 0, 1}).has_value());  // behind
}

}  // namespace
}  // namespace fba::render
