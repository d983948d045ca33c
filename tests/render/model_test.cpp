// The default face: a valid, detailed mesh that carries every feature point the low-level FAPs
// move and that the FAP units are defined by, with openings only where eyes and mouth sit.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "fba/fap_table.h"
#include "fba/fapu.h"
#include "fba/render/face_model.h"

namespace fba::render {
namespace {

const FaceModel& Face() {
  static const FaceModel face = DefaultFace();
  return face;
}

TEST(DefaultFace, IsValidAndDetailed) {
  const FaceModel& m = Face();
  ASSERT_TRUE(ValidateModel(m).ok()) << ValidateModel(m).message();
  EXPECT_GT(m.triangles.size(), 5000u);
  EXPECT_EQ(m.colors.size(), m.positions.size());
  std::set<Part> parts(m.parts.begin(), m.parts.end());
  for (Part p : {Part::kSkin, Part::kLeftEyeball, Part::kRightEyeball, Part::kMouthInterior, Part::kUpperTeeth,
                 Part::kLowerTeeth, Part::kTongue, Part::kLeftEar, Part::kRightEar, Part::kNeck})
    EXPECT_TRUE(parts.count(p)) << "missing part " << static_cast<int>(p);
}

TEST(DefaultFace, CarriesEveryFeaturePointTheFapsMove) {
  const FaceModel& m = Face();
  for (const FapInfo& f : AllFaps()) {
    if (!f.feature_point.valid()) continue;
    EXPECT_TRUE(m.feature_points.get(f.feature_point).has_value())
        << "FAP " << f.number << " moves " << FeaturePointName(f.feature_point) << ", which the model lacks";
  }
  for (const char* name : {"2.2", "3.1", "3.3", "3.5", "3.6", "8.3", "8.4", "9.15"}) {
    const FeaturePointId id = ParseFeaturePoint(name).value();
    EXPECT_TRUE(m.feature_vertex(id).has_value()) << name << " must sit on a vertex";
  }
}

TEST(DefaultFace, FapUnitsComeFromItsFeaturePointsAndHaveHumanProportions) {
  const FaceModel& m = Face();
  const FapUnits u = ComputeFapUnits(m.feature_points).value();
  EXPECT_DOUBLE_EQ(u.es, m.units.es);
  EXPECT_DOUBLE_EQ(u.mns, m.units.mns);
  // Ratios to the pupil distance of an average adult face (63 mm): iris 11-12 mm, eye-nose
  // 40-50 mm, mouth-nose 15-25 mm, mouth width 45-55 mm.
  EXPECT_NEAR(u.irisd / u.es, 11.5 / 63, 0.05);
  EXPECT_NEAR(u.ens / u.es, 45.0 / 63, 0.12);
  EXPECT_NEAR(u.mns / u.es, 20.0 / 63, 0.10);
  EXPECT_NEAR(u.mw / u.es, 50.0 / 63, 0.12);
}

TEST(DefaultFace, FeaturePointsSitOnTheRightSides) {
  const FaceModel& m = Face();
  auto p = [&](const char* name) { return *m.feature_points.get(ParseFeaturePoint(name).value()); };
  // x grows toward the face's own left, y up, z toward the viewer.
  EXPECT_GT(p("3.5").x, 0);
  EXPECT_LT(p("3.6").x, 0);
  EXPECT_GT(p("4.1").x, 0);
  EXPECT_GT(p("8.3").x, p("8.4").x);
  EXPECT_GT(p("3.1").y, p("3.3").y);
  EXPECT_GT(p("4.3").y, p("3.1").y);
  EXPECT_GT(p("9.15").y, p("2.2").y);
  EXPECT_GT(p("2.2").y, p("2.1").y);
  EXPECT_GT(p("9.3").z, p("9.15").z);  // the nose tip is in front of its base
  EXPECT_NEAR(p("2.2").x, 0, 1e-6);
}

TEST(DefaultFace, SkinIsClosedExceptForTheEyesAndTheMouth) {
  const FaceModel& m = Face();
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (const auto& t : m.triangles) {
    if (m.parts[t[0]] != Part::kSkin) continue;
    for (int k = 0; k < 3; ++k) {
      uint32_t a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  const Vec3f eye[2] = {m.eyes[0]->center, m.eyes[1]->center};
  const auto mouth_l = *m.feature_points.get({2, 4}), mouth_r = *m.feature_points.get({2, 5});
  int open = 0;
  for (const auto& [edge, count] : edges) {
    EXPECT_LE(count, 2) << "non-manifold skin edge";
    if (count == 2) continue;
    ++open;
    const Vec3f p = m.positions[edge.first];
    const bool near_eye = Length(p - eye[0]) < 0.25f || Length(p - eye[1]) < 0.25f;
    const bool in_mouth = p.x <= mouth_l.x + 1e-4 && p.x >= mouth_r.x - 1e-4 && std::fabs(p.y - mouth_l.y) < 0.1;
    EXPECT_TRUE(near_eye || in_mouth) << "open skin edge at " << p.x << " " << p.y << " " << p.z;
  }
  EXPECT_GT(open, 0);  // the eyes and the mouth's slit are real openings
}

TEST(DefaultFace, IsMirrorSymmetric) {
  const FaceModel& m = Face();
  std::multimap<std::tuple<long, long, long>, uint32_t> by_position;
  auto key = [](Vec3f p) { return std::make_tuple(std::lround(p.x * 1e4), std::lround(p.y * 1e4), std::lround(p.z * 1e4)); };
  for (uint32_t i = 0; i < m.positions.size(); ++i) by_position.insert({key(m.positions[i]), i});
  for (uint32_t i = 0; i < m.positions.size(); ++i) {
    const Vec3f p = m.positions[i];
    const Vec3f mirror{-p.x, p.y, p.z};
    ASSERT_TRUE(by_position.count(key(mirror)) > 0) << "vertex " << i << " has no mirror image";
  }
}

TEST(DefaultFace, ColoursMarkLipsBrowsAndEyes) {
  const FaceModel& m = Face();
  auto colour = [&](const char* fp) { return m.colors[*m.feature_vertex(ParseFeaturePoint(fp).value())]; };
  const ColorF cheek = colour("5.1"), lip = colour("8.1"), brow = colour("4.3"), pupil = colour("3.5");
  EXPECT_GT(lip.r - lip.g, cheek.r - cheek.g + 0.15f);            // lips are redder than skin
  EXPECT_LT(brow.r + brow.g + brow.b, 0.6f * (cheek.r + cheek.g + cheek.b));  // brows are dark
  EXPECT_LT(pupil.r + pupil.g + pupil.b, 0.3f);                   // the pupil is near black
}

TEST(DefaultFace, IsGeneratedIdenticallyEachTime) {
  const FaceModel a = DefaultFace(), b = DefaultFace();
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(LoadModel, NamesTheAcceptedChoices) {
  EXPECT_TRUE(LoadModel("default").ok());
  auto bad = LoadModel("face.obj");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find(".wfm"), std::string::npos);
}

}  // namespace
}  // namespace fba::render
