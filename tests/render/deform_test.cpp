// Deformation of the default face: each FAP moves its feature point by value x FAPU along the
// table's direction, rotations turn the right way, and influence stays in its region and side.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fba/fap_table.h"
#include "fba/render/deform.h"
#include "fba/render/face_model.h"

namespace fba::render {
namespace {

const FaceModel& Face() {
  static const FaceModel face = DefaultFace();
  return face;
}

std::vector<Vec3f> Pose(const FaceModel& m, std::initializer_list<std::pair<int, double>> faps) {
  FapValues v{};
  for (auto [n, value] : faps) v[static_cast<size_t>(n - 1)] = value;
  std::vector<Vec3f> out;
  Deformer(m).Pose(v, out);
  return out;
}

std::set<uint32_t> Moved(const FaceModel& m, const std::vector<Vec3f>& posed, float eps = 1e-6f) {
  std::set<uint32_t> out;
  for (uint32_t i = 0; i < posed.size(); ++i)
    if (Length(posed[i] - m.positions[i]) > eps) out.insert(i);
  return out;
}

bool IsTranslation(FapMotion m) {
  return m == FapMotion::kTranslateX || m == FapMotion::kTranslateY || m == FapMotion::kTranslateZ;
}

TEST(Deform, NeutralValuesLeaveTheFaceAlone) {
  EXPECT_EQ(Pose(Face(), {}), Face().positions);
}

TEST(Deform, EachTranslationFapMovesItsFeaturePointByValueTimesFapu) {
  const FaceModel& m = Face();
  int checked = 0;
  for (const FapInfo& f : AllFaps()) {
    // FAP 3 turns the jaw and the lids (19..22) slide over the eyeball: tested on their own.
    if (f.number < kFirstLowLevelFap || !IsTranslation(f.motion) || f.number == 3 || (f.number >= 19 && f.number <= 22))
      continue;
    const auto vertex = m.feature_vertex(f.feature_point);
    ASSERT_TRUE(vertex) << "FAP " << f.number;
    const double value = 200;
    const Vec3f d = Pose(m, {{f.number, value}})[*vertex] - m.positions[*vertex];
    const double expected = value * m.units.of(f.unit) * f.sign;
    const double along = f.motion == FapMotion::kTranslateX ? d.x : f.motion == FapMotion::kTranslateY ? d.y : d.z;
    EXPECT_NEAR(along, expected, 1e-4 * std::fabs(expected) + 1e-7) << "FAP " << f.number << " " << f.name;
    EXPECT_NEAR(Length(d), std::fabs(expected), 1e-4 * std::fabs(expected) + 1e-7) << "FAP " << f.number << " off-axis";
    ++checked;
  }
  EXPECT_GE(checked, 50);
}

TEST(Deform, OpenJawRotatesTheChinDownByValueTimesMns) {
  const FaceModel& m = Face();
  const uint32_t chin = *m.feature_vertex({2, 1});
  for (double value : {100.0, 400.0, 1000.0}) {
    const Vec3f d = Pose(m, {{3, value}})[chin] - m.positions[chin];
    const double drop = value * m.units.mns;
    EXPECT_NEAR(d.y, -drop, 1e-4 * drop) << value;  // FAP 3 is the chin's vertical drop
    EXPECT_LT(d.z, 0);                              // and it swings back: the jaw turns about its hinge
    EXPECT_NEAR(d.x, 0, 1e-6);
  }
  // The upper lip and the nose stay; the lower lip goes with the jaw.
  const auto posed = Pose(m, {{3, 600}});
  for (const char* fp : {"2.2", "8.1", "9.3", "3.5"}) {
    const uint32_t v = *m.feature_vertex(ParseFeaturePoint(fp).value());
    EXPECT_EQ(posed[v], m.positions[v]) << fp;
  }
  const uint32_t lower = *m.feature_vertex({2, 3});
  EXPECT_LT(posed[lower].y, m.positions[lower].y - 0.3 * 600 * m.units.mns);
}

TEST(Deform, UpperAndLowerLipsMoveIndependently) {
  const FaceModel& m = Face();
  std::set<uint32_t> upper, lower;
  for (int fap : {4, 8, 9, 51, 55, 56, 17})
    for (uint32_t v : Moved(m, Pose(m, {{fap, 300}}))) upper.insert(v);
  for (int fap : {5, 10, 11, 52, 57, 58, 16})
    for (uint32_t v : Moved(m, Pose(m, {{fap, 300}}))) lower.insert(v);
  EXPECT_GT(upper.size(), 20u);
  EXPECT_GT(lower.size(), 20u);
  // Only the lip line beyond the slit (the corners and the cheek beside them) belongs to both.
  const Vec3f corner = m.positions[*m.feature_vertex({2, 4})];
  for (uint32_t v : upper) {
    if (!lower.count(v)) continue;
    const Vec3f p = m.positions[v];
    EXPECT_TRUE(p.y == corner.y && std::fabs(p.x) >= corner.x - 1e-6f) << "vertex " << v << " is moved by both lips";
  }
  for (const char* fp : {"2.3", "2.8", "2.9", "8.2", "8.7", "8.8"})
    EXPECT_EQ(upper.count(*m.feature_vertex(ParseFeaturePoint(fp).value())), 0u) << fp;
  // Opening the upper lip upward really parts the lips.
  const auto posed = Pose(m, {{4, -300}, {5, -300}});
  EXPECT_GT(posed[*m.feature_vertex({2, 2})].y - posed[*m.feature_vertex({2, 3})].y, 500 * m.units.mns);
}

TEST(Deform, LeftFapsMoveOnlyTheLeftSideAndMirrorTheRight) {
  const FaceModel& m = Face();
  for (const auto& [left, right] : LeftRightFapPairs()) {
    const auto pl = Pose(m, {{left, 250}}), pr = Pose(m, {{right, 250}});
    const auto moved_l = Moved(m, pl), moved_r = Moved(m, pr);
    EXPECT_FALSE(moved_l.empty()) << "FAP " << left << " moves nothing";
    for (uint32_t v : moved_l) EXPECT_GT(m.positions[v].x, 0) << "FAP " << left << " moves vertex " << v;
    for (uint32_t v : moved_r) EXPECT_LT(m.positions[v].x, 0) << "FAP " << right << " moves vertex " << v;
    EXPECT_EQ(moved_l.size(), moved_r.size()) << "FAPs " << left << "/" << right;
    // The same motion, mirrored: the feature points move by mirrored displacements.
    const Vec3f dl = pl[*m.feature_vertex(Fap(left).feature_point)] - m.positions[*m.feature_vertex(Fap(left).feature_point)];
    const Vec3f dr = pr[*m.feature_vertex(Fap(right).feature_point)] - m.positions[*m.feature_vertex(Fap(right).feature_point)];
    EXPECT_NEAR(std::fabs(dl.x), std::fabs(dr.x), 1e-5) << left;  // eyeball yaw turns both eyes the same way
    EXPECT_NEAR(dl.y, dr.y, 1e-5) << left;
    EXPECT_NEAR(dl.z, dr.z, 1e-5) << left;
  }
}

TEST(Deform, LeftBrowLeavesTheRightBrowAlone) {
  const FaceModel& m = Face();
  const auto posed = Pose(m, {{31, 400}, {33, 400}, {35, 400}});
  for (const char* fp : {"4.2", "4.4", "4.6"}) {
    const uint32_t v = *m.feature_vertex(ParseFeaturePoint(fp).value());
    EXPECT_EQ(posed[v], m.positions[v]) << fp;
  }
  for (const char* fp : {"4.1", "4.3", "4.5"}) {
    const uint32_t v = *m.feature_vertex(ParseFeaturePoint(fp).value());
    EXPECT_NEAR(posed[v].y - m.positions[v].y, 400 * m.units.ens, 1e-5) << fp;
  }
}

TEST(Deform, BrowFapsShareOutTheBrowEvenly) {
  // Raising all three points of a brow by the same value lifts every brow vertex by it.
  const FaceModel& m = Face();
  const auto posed = Pose(m, {{31, 300}, {33, 300}, {35, 300}});
  const Vec3f inner = m.positions[*m.feature_vertex({4, 1})], outer = m.positions[*m.feature_vertex({4, 5})];
  int checked = 0;
  for (uint32_t v = 0; v < m.positions.size(); ++v) {
    const Vec3f p = m.positions[v];
    if (m.parts[v] != Part::kSkin || p.z < 0 || p.x < inner.x || p.x > outer.x || std::fabs(p.y - inner.y) > 0.02) continue;
    EXPECT_NEAR(posed[v].y - p.y, 300 * m.units.ens, 0.02 * 300 * m.units.ens)
        << "vertex " << v << " at " << p.x << " " << p.y << " " << p.z;
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

TEST(Deform, ClosingTheLidsMeetsTheLowerLidAndCoversTheEyeball) {
  const FaceModel& m = Face();
  const auto posed = Pose(m, {{19, 1024}});
  const uint32_t top = *m.feature_vertex({3, 1}), bottom = *m.feature_vertex({3, 3});
  EXPECT_NEAR(posed[top].y, m.positions[bottom].y, 0.12 * m.units.irisd * 1024);
  const EyeRig& eye = *m.eyes[0];
  for (uint32_t v : eye.lids) EXPECT_GE(Length(posed[v] - eye.center), eye.radius) << "lid vertex inside the eyeball";
  // The right eye stays open.
  EXPECT_EQ(posed[*m.feature_vertex({3, 2})], m.positions[*m.feature_vertex({3, 2})]);
}

TEST(Deform, EyeballsTurnAboutTheirCentres) {
  const FaceModel& m = Face();
  const EyeRig& eye = *m.eyes[0];
  const uint32_t pupil = *m.feature_vertex({3, 5});
  const double angle = 0.3;
  const auto yaw = Pose(m, {{23, angle / FapUnits::kAngleUnit}});
  EXPECT_GT(yaw[pupil].x, m.positions[pupil].x);  // positive yaw looks to the face's left
  EXPECT_NEAR(Length(yaw[pupil] - eye.center), eye.radius, 1e-5);
  EXPECT_NEAR(std::asin((yaw[pupil].x - eye.center.x) / eye.radius), angle, 1e-4);
  const auto pitch = Pose(m, {{25, angle / FapUnits::kAngleUnit}});
  EXPECT_LT(pitch[pupil].y, m.positions[pupil].y);  // positive pitch looks down
  EXPECT_EQ(pitch[*m.feature_vertex({3, 6})], m.positions[*m.feature_vertex({3, 6})]);
}

TEST(Deform, HeadRotationsFollowTheTableDirections) {
  const FaceModel& m = Face();
  const uint32_t nose = *m.feature_vertex({9, 3}), top = *m.feature_vertex({11, 1});
  const double au = 0.2 / FapUnits::kAngleUnit;
  EXPECT_LT(Pose(m, {{48, au}})[nose].y, m.positions[nose].y);  // pitch: down
  EXPECT_GT(Pose(m, {{49, au}})[nose].x, m.positions[nose].x);  // yaw: toward the face's left
  EXPECT_LT(Pose(m, {{50, au}})[top].x, m.positions[top].x);    // roll: the top tilts to its right
  // Rigid: distances between head vertices are kept.
  const auto posed = Pose(m, {{49, au}, {48, au}});
  EXPECT_NEAR(Length(posed[nose] - posed[top]), Length(m.positions[nose] - m.positions[top]), 1e-5);
}

TEST(Deform, PupilDilationWidensThePupil) {
  const FaceModel& m = Face();
  const EyeRig& eye = *m.eyes[0];
  const uint32_t center = *m.feature_vertex({3, 5});
  auto pupil_radius = [&](const std::vector<Vec3f>& p) {
    double r = 0;
    for (uint32_t v : eye.eyeball)
      if (m.colors[v].r < 0.1f && v != center) r = std::max(r, static_cast<double>(Length(p[v] - p[center])));
    return r;
  };
  EXPECT_GT(pupil_radius(Pose(m, {{29, 200}})), pupil_radius(m.positions) + 0.3 * 100 * m.units.irisd);
  EXPECT_LT(pupil_radius(Pose(m, {{29, -150}})), pupil_radius(m.positions));
}

TEST(Deform, IsDeterministic) {
  const FaceModel& m = Face();
  const auto a = Pose(m, {{3, 300}, {19, 500}, {49, 8000}, {31, 120}});
  const auto b = Pose(m, {{3, 300}, {19, 500}, {49, 8000}, {31, 120}});
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace fba::render
