// The fit's prior on left-right differences (analyze.h kDefaultSymmetryStddev) and its
// Cramer-Rao bound (AnalysisOptions::bound_noise):
//  * the pairs come from the FAP table's names;
//  * a one-sided smile is still fitted exactly on exact points, and at 1 px of noise keeps most
//    of its asymmetry (the bound below is the prior's expected shrinkage, README "Method");
//  * on a symmetric face at 1 px the prior lowers the error of the paired FAPs;
//  * the bound is what an unregularised fit's errors actually reach (Monte Carlo), so the
//    benchmark's crb column means what it says.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis_test_util.h"
#include "fba/analysis/analyze.h"
#include "fba/analysis/model_fit.h"
#include "synthesis/prng.h"

namespace fba::analysis {
namespace {

const render::FaceModel& Model() {
  static const render::FaceModel model = render::DefaultFace();
  return model;
}

// 1 px of the benchmark's 512x512 render, in model units (tools/data: 200.5 px per unit).
constexpr double kOnePixel = 1 / 200.5;

double Gaussian(uint64_t stream, uint64_t index) { return synthesis::RandomGaussian(11, stream, index); }

// Frame 0 neutral, then `frames` frames of `expression`, as the model's feature points with
// Gaussian noise of `sigma` model units per coordinate (3-D).
PointTrack Posed(const FapFrame& expression, int frames, double sigma) {
  PointTrack track;
  track.dimensions = 3;
  const FeaturePointSet neutral = testing::PosedFeaturePoints(Model(), FapFrame{});
  const FeaturePointSet moved = testing::PosedFeaturePoints(Model(), expression);
  uint64_t index = 0;
  for (int i = 0; i <= frames; ++i) {
    PointFrame f;
    f.frame_number = i;
    const FeaturePointSet& exact = i == 0 ? neutral : moved;
    for (FeaturePointId id : AllFeaturePoints())
      if (const auto p = exact.get(id)) {
        Vec3 q = *p;
        if (i > 0 && sigma > 0) {
          q.x += sigma * Gaussian(1, index++);
          q.y += sigma * Gaussian(1, index++);
          q.z += sigma * Gaussian(1, index++);
        }
        f.points.set(id, q);
      }
    track.frames.push_back(f);
  }
  return track;
}

struct Moments {
  double mean = 0, rms_error = 0;
};

Moments Of(const AnalysisResult& r, int fap, double truth) {
  Moments m;
  const auto n = static_cast<double>(r.values.size() - 1);
  for (size_t i = 1; i < r.values.size(); ++i) {
    const double v = r.values[i][static_cast<size_t>(fap - 1)];
    m.mean += v / n;
    m.rms_error += (v - truth) * (v - truth) / n;
  }
  m.rms_error = std::sqrt(m.rms_error);
  return m;
}

AnalysisResult Analyze(const PointTrack& track, double symmetry, double bound_noise = 0) {
  AnalysisOptions options;
  options.neutral_frame = 0;
  options.model = &Model();
  options.symmetry_stddev = symmetry;
  options.bound_noise = bound_noise;
  auto r = AnalyzeTrack(track, options);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? *r : AnalysisResult{};
}

TEST(SymmetryPrior, PairsComeFromTheFapNames) {
  using detail::RightPartner;
  for (int left : {6, 8, 10, 12, 19, 21, 23, 25, 27, 29, 31, 33, 35, 37, 39, 41, 53, 55, 57, 59, 61, 65, 67})
    EXPECT_EQ(RightPartner(left), left + 1) << Fap(left).name;
  for (int other : {3, 4, 5, 7, 9, 14, 15, 16, 20, 48, 49, 51, 52, 54, 63, 64, 68}) EXPECT_FALSE(RightPartner(other)) << other;
}

// A smile on the left corner only: the outer and inner corners stretched and raised on the left,
// nothing on the right.
FapFrame OneSidedSmile() {
  FapFrame f;
  f.set(53, 240);
  f.set(6, 240);
  f.set(59, 160);
  f.set(12, 160);
  return f;
}

TEST(SymmetryPrior, AOneSidedSmileIsFittedExactlyOnExactPoints) {
  const AnalysisResult r = Analyze(Posed(OneSidedSmile(), 4, 0), kDefaultSymmetryStddev);
  const FapFrame truth = OneSidedSmile();
  for (int fap : {6, 7, 12, 13, 53, 54, 59, 60})
    EXPECT_LE(Of(r, fap, truth.value(fap)).rms_error, 2.0) << Fap(fap).name;
}

// At 1 px the prior keeps the factor s^2 / (s^2 + v) of the measured difference, v its noise
// variance from these points. The bound gives v <= 2 * 16^2 for the stretch FAPs (their
// single-FAP bounds are <= 16 MW with 68 or all points, tools/data/analysis_bench.csv), so with
// s = 40 at least 0.75 of the difference is kept; the raise FAPs move less per unit (v up to
// 2 * 20^2, 0.66 kept). The recovered difference over 60 frames must show that, and the
// untouched side may take up what the difference loses, split in two.
TEST(SymmetryPrior, AOneSidedSmileKeepsMostOfItsAsymmetryAtOnePixel) {
  const PointTrack track = Posed(OneSidedSmile(), 60, kOnePixel);
  const AnalysisResult with = Analyze(track, kDefaultSymmetryStddev, kOnePixel);
  const AnalysisResult without = Analyze(track, 0);
  const FapFrame truth = OneSidedSmile();
  struct Pair {
    int left, right;
    double kept;  // the least fraction of the difference the prior keeps
  };
  for (const Pair& p : {Pair{53, 54, 0.75}, Pair{6, 7, 0.75}, Pair{59, 60, 0.66}, Pair{12, 13, 0.66}}) {
    const double d = truth.value(p.left) - truth.value(p.right);
    const double measured = Of(with, p.left, 0).mean - Of(with, p.right, 0).mean;
    const double unregularised = Of(without, p.left, 0).mean - Of(without, p.right, 0).mean;
    EXPECT_GE(measured, p.kept * d - 10) << Fap(p.left).name;
    EXPECT_LE(measured, d + 10) << Fap(p.left).name;
    EXPECT_NEAR(unregularised, d, 10) << Fap(p.left).name;
    EXPECT_LE(Of(with, p.right, 0).mean, (1 - p.kept) * d / 2 + 10) << Fap(p.right).name;
  }
}

// Both corners alike (as the synthesis moves them): the prior pools the two sides' evidence.
TEST(SymmetryPrior, ASymmetricSmileIsMeasuredMoreAccuratelyAtOnePixel) {
  FapFrame smile;
  for (int fap : {6, 7, 53, 54}) smile.set(fap, 200);
  for (int fap : {12, 13, 59, 60}) smile.set(fap, 120);
  const PointTrack track = Posed(smile, 60, kOnePixel);
  const AnalysisResult with = Analyze(track, kDefaultSymmetryStddev);
  const AnalysisResult without = Analyze(track, 0);
  for (int fap : {6, 7, 53, 54, 12, 13, 59, 60}) {
    const double a = Of(with, fap, smile.value(fap)).rms_error, b = Of(without, fap, smile.value(fap)).rms_error;
    EXPECT_LT(a, 0.9 * b) << Fap(fap).name << ": " << a << " with the prior, " << b << " without";
  }
}

// The bound is sigma sqrt(diag (J^T J)^-1): an almost unregularised fit (no symmetry prior; the
// N(0, 300^2) prior weighs (noise / 300)^2, nothing at 1 px) is unbiased to first order, so over
// 300 frames its RMS error must come to the bound, within the sampling error of 300 frames
// (about 4 %) and the fit's small non-linearity.
TEST(CramerRaoBound, AnUnregularisedFitReachesIt) {
  FapFrame expression;
  expression.set(3, 300);
  for (int fap : {6, 7, 53, 54}) expression.set(fap, 100);
  for (int fap : {31, 32, 33, 34}) expression.set(fap, 80);
  const PointTrack track = Posed(expression, 300, kOnePixel);
  const AnalysisResult r = Analyze(track, 0, kOnePixel);
  ASSERT_EQ(r.bounds.size(), r.values.size());
  int checked = 0;
  // Not F3: in 3-D the bound is the neutral pose's Jacobian, and the jaw opened by 300 units
  // moves the points along other directions than the closed one (its RMS is below the bound).
  for (int fap : {4, 5, 6, 7, 19, 20, 21, 22, 31, 32, 33, 34, 35, 36, 37, 38, 53, 54}) {
    ASSERT_TRUE(r.estimated.test(static_cast<size_t>(fap - 1))) << fap;
    const double bound = r.bounds[1][static_cast<size_t>(fap - 1)];
    EXPECT_GT(bound, 0) << Fap(fap).name;
    const double rms = Of(r, fap, expression.value(fap)).rms_error;
    EXPECT_GT(rms, 0.85 * bound) << Fap(fap).name << ": RMS " << rms << ", bound " << bound;
    EXPECT_LT(rms, 1.2 * bound) << Fap(fap).name << ": RMS " << rms << ", bound " << bound;
    ++checked;
  }
  EXPECT_EQ(checked, 18);
  // Linear in the noise, and not reported unless asked for.
  const AnalysisResult twice = Analyze(track, 0, 2 * kOnePixel);
  EXPECT_NEAR(twice.bounds[1][52], 2 * r.bounds[1][52], 1e-9 * r.bounds[1][52]);
  EXPECT_TRUE(Analyze(track, 0).bounds.empty());
}

TEST(CramerRaoBound, OptionsAreChecked) {
  const PointTrack track = Posed(FapFrame{}, 2, 0);
  for (double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    AnalysisOptions options;
    options.bound_noise = bad;
    EXPECT_FALSE(AnalyzeTrack(track, options).ok()) << bad;
    options.bound_noise = 0;
    options.symmetry_stddev = bad;
    EXPECT_FALSE(AnalyzeTrack(track, options).ok()) << bad;
  }
}

}  // namespace
}  // namespace fba::analysis
