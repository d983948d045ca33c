// The closed loop: synthesised FAP tracks, posed on the rasterizer's face, read back as feature
// points and analysed. On the model's own noise-free points the fit must give back what was
// synthesised (2 FAP units RMS; 1 % of the largest value for the FAPs the model moves
// non-linearly); Table 2 within 10 % of a Table 3 standard deviation where its distance measures
// what the face moves. The noisy figures are pinned by bench_data_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis_test_util.h"
#include "fba/analysis/analyze.h"
#include "synthesis/profile.h"
#include "tools/analysis_bench/closed_loop.h"

namespace fba::bench {
namespace {

const render::FaceModel& Model() {
  static const render::FaceModel model = render::DefaultFace();
  return model;
}

std::vector<LoopResult> NoiseFree(const std::vector<LoopCondition>& conditions) {
  auto results = RunClosedLoop(CheckCases(), conditions, Model());
  EXPECT_TRUE(results.ok()) << results.status().message();
  return results.ok() ? *results : std::vector<LoopResult>{};
}

TEST(ClosedLoop, FitReproducesEveryFapItEstimatesOnTheModelsOwnPoints) {
  const auto results = NoiseFree({{"model", 3, 0, 0}, {"68pt", 3, 0, 0}, {"model", 3, 0, 20}, {"68pt", 3, 0, 20}});
  int checked = 0;
  for (const LoopResult& r : results) {
    if (r.method != analysis::Method::kFit) continue;
    EXPECT_EQ(r.not_converged, 0) << r.condition.Name();
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      if (!r.estimated.test(static_cast<size_t>(fap - 1))) continue;
      const FapError& e = r.per_fap[static_cast<size_t>(fap - 1)];
      const double limit = IsNonLinearFap(fap) && e.truth_max > 0 ? std::max(2.0, 0.01 * e.truth_max) : 2.0;
      EXPECT_LE(e.rms(), limit) << Fap(fap).name << " " << r.condition.Name() << " rotation " << r.condition.rotation_deg;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

// Every FAP the fit estimates on the model's points at once, at random values (jaw, eyeballs,
// tongue, ears, lids sliding over thrust eyeballs), with the head turned: still exact.
TEST(ClosedLoop, FitIsExactForRandomValuesOfEveryFapItEstimates) {
  std::vector<FeaturePointId> all;
  for (const auto& [id, v] : Model().feature_vertices) all.push_back(id);
  for (int dims : {3, 2}) {
    const FapMask estimated = analysis::EstimableFaps(analysis::Method::kFit, all, dims, Model());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<FapFrame> truth;
    for (int i = 0; i < 30; ++i) {
      FapFrame f;
      for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
        if (!estimated.test(static_cast<size_t>(n - 1))) continue;
        // Angles up to 0.2 rad (head 0.35), distances up to 250 units, eyeball thrust 100.
        const double scale = Fap(n).unit == FapUnit::kAU ? (n >= 48 && n <= 50 ? 34900 : 20000) : (n == 27 || n == 28 ? 100 : 250);
        double v = i == 0 ? 0 : std::round(u(rng) * scale);
        if (!Fap(n).bidirectional) v = std::fabs(v);
        f.set(n, static_cast<int32_t>(v));
      }
      truth.push_back(f);
    }
    analysis::PointTrack track;
    track.dimensions = dims;
    render::Deformer deformer(Model());
    for (size_t i = 0; i < truth.size(); ++i) {
      const std::vector<render::Vec3f> posed = deformer.Pose(truth[i]);  // the full mesh, as a render
      analysis::PointFrame f;
      f.frame_number = static_cast<int64_t>(i);
      for (const auto& [id, v] : Model().feature_vertices)
        f.points.set(id, {posed[v].x, posed[v].y, dims == 3 ? posed[v].z : 0.0});
      track.frames.push_back(f);
    }
    analysis::AnalysisOptions options;
    options.neutral_frame = 0;
    const auto r = analysis::AnalyzeTrack(track, options);
    ASSERT_TRUE(r.ok()) << r.status().message();
    for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
      if (!r->estimated.test(static_cast<size_t>(n - 1))) continue;
      double sum = 0;
      for (size_t i = 0; i < truth.size(); ++i) sum += std::pow(r->values[i][static_cast<size_t>(n - 1)] - truth[i].value(n), 2);
      EXPECT_LE(std::sqrt(sum / static_cast<double>(truth.size())), 2.0) << Fap(n).name << ", " << dims << "-D";
    }
  }
}

TEST(ClosedLoop, Table2IsWithinTenPercentOfTable3WhereItsDistanceIsWhatTheFaceMoves) {
  const auto results = NoiseFree({{"model", 3, 0, 0}});
  for (const LoopResult& r : results) {
    if (r.method != analysis::Method::kTable2) continue;
    // raise_l/r_o_eyebrow: s(4.5, 3.7) is vertical and 3.7 does not move. The other Table 2
    // FAPs deviate by the geometry of their distances or by their split rule (README
    // "Analysis", tools/data/analysis_bench.csv).
    for (int fap : {35, 36}) {
      const auto stddev = synthesis::Table3StddevSpan(fap);
      ASSERT_TRUE(stddev.has_value());
      EXPECT_LE(r.per_fap[static_cast<size_t>(fap - 1)].rms(), 0.1 * stddev->min) << Fap(fap).name;
    }
  }
}

TEST(ClosedLoop, Table2DistancesThatMeasureAnotherPointThanTheFapMovesGiveNothing) {
  // FAP 4 moves the inner upper lip (2.2); Table 2's f3 = s(9.3, 8.1) the outer one, which the
  // default face moves with FAP 51 only: an upper lip lowered by FAP 4 is invisible to it.
  analysis::PointTrack track;
  for (int v : {0, 200}) {
    FapFrame f;
    f.set(4, v);
    analysis::PointFrame p;
    p.frame_number = v;
    p.points = testing::PosedFeaturePoints(Model(), f);
    track.frames.push_back(p);
  }
  analysis::AnalysisOptions options;
  options.method = analysis::Method::kTable2;
  options.neutral_frame = 0;
  const auto r = analysis::AnalyzeTrack(track, options);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->values[1][4 - 1], 0, 1e-6);
  options.method = analysis::Method::kFit;
  EXPECT_NEAR(analysis::AnalyzeTrack(track, options)->values[1][4 - 1], 200, 0.01);
}

}  // namespace
}  // namespace fba::bench
