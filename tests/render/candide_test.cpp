// Candide-3 from the corpus (the file is not shipped: its licence is unclear). Without the
// corpus these tests skip; the reader's error handling is tested on inline text.
#include <gtest/gtest.h>

#include <map>

#include "fba/render/face_model.h"
#include "fba/render/metrics.h"
#include "fba/render/renderer.h"
#include "test_support.h"

namespace fba::render {
namespace {

std::string CandidePath() { return (testing::CorpusDir() / "models" / "candide3" / "candide3.wfm").string(); }

TEST(Candide3, LoadsWithFeaturePointsAndUnits) {
  FBA_REQUIRE_SHARED();
  const FaceModel m = LoadCandide3(CandidePath()).value();
  EXPECT_EQ(m.positions.size(), 113u);
  EXPECT_EQ(m.triangles.size(), 184u);
  EXPECT_TRUE(ValidateModel(m).ok());
  EXPECT_GT(m.units.es, 0);
  EXPECT_GT(m.units.mw, m.units.mns);
  // FAP 3's unit moves vertex 10 (the chin) straight down.
  EXPECT_EQ(*m.feature_vertex({2, 1}), 10u);
  int faps = 0;
  for (const auto& list : m.influences) faps += !list.empty();
  EXPECT_EQ(faps, 54);  // FAPs 3-42 and 51-64
}

TEST(Candide3, TrianglesAreConsistentlyWoundAndFaceTheViewer) {
  // The file mixes windings; the reader fixes them so back-face culling leaves no holes.
  FBA_REQUIRE_SHARED();
  const FaceModel m = LoadCandide3(CandidePath()).value();
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  double facing = 0;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    facing += Cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]).z;
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " runs the same way twice";
  }
  EXPECT_GT(facing, 0);
}

TEST(Candide3, DeformsByTheFileUnits) {
  FBA_REQUIRE_SHARED();
  const FaceModel m = LoadCandide3(CandidePath()).value();
  FapValues v{};
  v[2] = 500;  // open_jaw
  std::vector<Vec3f> posed;
  Deformer(m).Pose(v, posed);
  const uint32_t chin = *m.feature_vertex({2, 1});
  EXPECT_NEAR(posed[chin].y - m.positions[chin].y, -500 * m.units.mns, 1e-5);
  EXPECT_EQ(posed[*m.feature_vertex({2, 2})], m.positions[*m.feature_vertex({2, 2})]);
}

TEST(Candide3, RendersAndAnimates) {
  FBA_REQUIRE_SHARED();
  RenderOptions o;
  o.width = 96;
  o.height = 96;
  Renderer r = Renderer::Create(LoadCandide3(CandidePath()).value(), o).value();
  const Image neutral = r.Render(FapFrame{});
  FapFrame open;
  open.set(3, 800);
  open.set(31, 300);
  open.set(32, 300);
  const Image moved = r.Render(open);
  EXPECT_LT(Psnr(neutral, moved).value(), 40.0);
  int face_pixels = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) face_pixels += neutral.at(x, y).r > neutral.at(x, y).b + 30;
  EXPECT_GT(face_pixels, 96 * 96 / 5);  // the mask fills a good part of the frame
}

TEST(Candide3, ReportsBrokenFilesWithTheirLine) {
  auto r = ParseCandide3("# VERTEX LIST:\n2\n0 0 0\n1 x 0\n", "bad.wfm");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "bad.wfm:4: expected a vertex 'x y z', found '1 x 0'");
  auto no_faces = ParseCandide3("# VERTEX LIST:\n1\n0 0 0\n", "short.wfm");
  ASSERT_FALSE(no_faces.ok());
  EXPECT_NE(no_faces.status().message().find("FACE LIST"), std::string::npos);
  auto bad_index = ParseCandide3("# VERTEX LIST:\n3\n0 0 0\n1 0 0\n0 1 0\n# FACE LIST:\n1\n0 1 7\n", "idx.wfm");
  ASSERT_FALSE(bad_index.ok());
  EXPECT_NE(bad_index.status().message().find("vertex 7"), std::string::npos);
  EXPECT_FALSE(ParseCandide3("", "empty.wfm").ok());
}

}  // namespace
}  // namespace fba::render
