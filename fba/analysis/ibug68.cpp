#include "fba/analysis/ibug68.h"

namespace fba::analysis {
namespace {

constexpr FeaturePointId P(int group, int index) {
  return {static_cast<uint8_t>(group), static_cast<uint8_t>(index)};
}
constexpr IbugFeaturePoint One(int group, int index, int landmark) {
  return {P(group, index), IbugRole::kTracked, 1, {landmark}};
}
constexpr IbugFeaturePoint Mid(int group, int index, int a, int b) {
  return {P(group, index), IbugRole::kTracked, 2, {a, b}};
}
constexpr IbugFeaturePoint Centroid(int group, int index, int first) {
  return {P(group, index), IbugRole::kStandIn, 6, {first, first + 1, first + 2, first + 3, first + 4, first + 5}};
}

// 0-based 68-point indices: 0-16 jaw line, 17-21 the subject's right brow, 22-26 left brow,
// 27-35 nose, 36-41 right eye (36 outer corner, 37-38 upper lid, 39 inner corner, 40-41 lower
// lid), 42-47 left eye (42 inner, 43-44 upper, 45 outer, 46-47 lower), 48-59 outer lip (48
// right corner, 51 top middle, 54 left corner, 57 bottom middle), 60-67 inner lip.
constexpr IbugFeaturePoint kMap[] = {
    // The published correspondence (eos morphable-model project, share/ibug_to_bfm.txt,
    // Apache-2.0), converted to 0-based indices as analysis.md §3.3 gives it.
    One(2, 1, 8),    // chin
    One(4, 6, 17),   // right brow, outer end
    One(4, 4, 19),   // right brow, middle
    One(4, 2, 21),   // right brow, inner end
    One(4, 1, 22),   // left brow, inner end
    One(4, 3, 24),   // left brow, middle
    One(4, 5, 26),   // left brow, outer end
    One(9, 3, 30),   // nose tip
    One(9, 15, 33),  // nose base, middle
    One(3, 12, 36),  // right eye, outer corner (its right corner)
    One(3, 8, 39),   // right eye, inner corner (its left corner)
    One(3, 11, 42),  // left eye, inner corner (its right corner)
    One(3, 7, 45),   // left eye, outer corner (its left corner)
    One(8, 4, 48),   // outer lip, right corner
    One(8, 1, 51),   // outer lip, top middle
    One(8, 3, 54),   // outer lip, left corner
    One(8, 2, 57),   // outer lip, bottom middle
    One(2, 5, 60),   // inner lip, right corner
    One(2, 7, 61),   // inner upper lip, right of middle
    One(2, 2, 62),   // inner upper lip, middle
    One(2, 6, 63),   // inner upper lip, left of middle
    One(2, 4, 64),   // inner lip, left corner
    One(2, 8, 65),   // inner lower lip, left of middle
    One(2, 3, 66),   // inner lower lip, middle
    One(2, 9, 67),   // inner lower lip, right of middle
    // [choice] not in that table. The lids' middles are the midpoints of the two landmarks on
    // each lid; the outer lips' halfway points (8.5-8.8) the midpoints of the two landmarks
    // between the middle and the corner.
    Mid(3, 1, 43, 44),  // left eye, upper lid
    Mid(3, 3, 46, 47),  // left eye, lower lid
    Mid(3, 2, 37, 38),  // right eye, upper lid
    Mid(3, 4, 40, 41),  // right eye, lower lid
    Mid(8, 5, 52, 53),  // outer upper lip, halfway to the left corner
    Mid(8, 6, 49, 50),  // outer upper lip, halfway to the right corner
    Mid(8, 7, 55, 56),  // outer lower lip, halfway to the left corner
    Mid(8, 8, 58, 59),  // outer lower lip, halfway to the right corner
    // [choice] The 68 points have no pupil: each eye's centroid stands in for it, which is
    // where the pupil of an eye looking straight ahead sits. It serves the FAP units (ES, ENS)
    // only; eyeball FAPs are never measured from it.
    Centroid(3, 5, 42),  // left pupil
    Centroid(3, 6, 36),  // right pupil
};

// py-feat's neutral face template, 68 points (x, y) in image pixels: file
// feat/resources/neutral_face_coordinates.csv of cosanlab/py-feat at commit 5d235ef6 (MIT licence,
// Copyright (c) 2022, Jin Hyun Cheong, Tiankang Xie, Sophie Byrne, Eshin Jolly, Luke Chang),
// rounded here to 1/1000 pixel.
constexpr double kPyFeatNeutral[kIbugPointCount][2] = {
    {37.515, 118.996},  {38.347, 135.931},  {40.776, 152.833},  {44.109, 169.128},  {49.983, 184.533},
    {59.189, 198.016},  {70.415, 209.283},  {83.660, 217.826},  {98.675, 220.006},  {113.365, 217.356},
    {126.097, 208.616}, {137.373, 197.266}, {146.151, 183.951}, {151.720, 168.703}, {154.902, 152.550},
    {157.017, 136.079}, {157.812, 119.287}, {45.873, 109.052},  {53.837, 101.433},  {65.612, 99.446},
    {77.490, 101.346},  {88.318, 105.662},  {108.805, 105.186}, {120.181, 100.849}, {131.671, 99.224},
    {142.804, 101.398}, {150.093, 108.746}, {98.940, 117.166},  {99.011, 128.449},  {99.091, 139.713},
    {99.224, 151.322},  {85.972, 158.191},  {92.206, 160.617},  {98.679, 162.564},  {105.269, 160.625},
    {111.142, 158.327}, {59.228, 118.632},  {66.087, 114.393},  {74.669, 114.599},  {81.807, 120.008},
    {74.344, 121.706},  {65.724, 121.822},  {114.752, 119.907}, {122.298, 114.263}, {130.620, 114.384},
    {137.037, 118.485}, {131.215, 121.512}, {122.975, 121.565}, {75.398, 179.407},  {84.560, 176.215},
    {92.902, 174.424},  {98.565, 176.065},  {104.978, 174.458}, {113.113, 176.400}, {121.200, 179.198},
    {113.163, 185.691}, {105.264, 188.314}, {98.418, 188.966},  {92.224, 188.385},  {84.051, 185.750},
    {79.184, 179.807},  {92.717, 179.520},  {98.530, 180.163},  {105.059, 179.424}, {117.437, 179.711},
    {104.909, 180.330}, {98.359, 181.160},  {92.495, 180.490},
};

}  // namespace

std::span<const IbugFeaturePoint> IbugToMpeg4() { return kMap; }

std::vector<FeaturePointId> TrackedIbugPoints() {
  std::vector<FeaturePointId> out;
  for (FeaturePointId id : AllFeaturePoints())
    for (const IbugFeaturePoint& m : kMap)
      if (m.point == id && m.role == IbugRole::kTracked) out.push_back(id);
  return out;
}

FeaturePointSet MapIbug68(const std::array<Vec3, kIbugPointCount>& landmarks) {
  FeaturePointSet out;
  for (const IbugFeaturePoint& m : kMap) {
    Vec3 sum;
    for (int i = 0; i < m.count; ++i) {
      const Vec3& p = landmarks[static_cast<size_t>(m.landmarks[static_cast<size_t>(i)])];
      sum.x += p.x;
      sum.y += p.y;
      sum.z += p.z;
    }
    out.set(m.point, {sum.x / m.count, sum.y / m.count, sum.z / m.count});
  }
  return out;
}

const std::array<Vec3, kIbugPointCount>& PyFeatNeutralTemplate() {
  static const std::array<Vec3, kIbugPointCount> points = [] {
    std::array<Vec3, kIbugPointCount> p{};
    for (int i = 0; i < kIbugPointCount; ++i) p[static_cast<size_t>(i)] = {kPyFeatNeutral[i][0], kPyFeatNeutral[i][1], 0};
    return p;
  }();
  return points;
}

}  // namespace fba::analysis
