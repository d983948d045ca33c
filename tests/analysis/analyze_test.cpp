// AnalyzeTrack's decisions: the neutral reference and its warnings, impossible neutrals, which
// FAPs each method estimates, held frames, the unidirectional clamp, smoothing, the frame rate.
#include "fba/analysis/analyze.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis_test_util.h"
#include "fba/analysis/ibug68.h"
#include "fba/analysis/landmark_csv.h"

namespace fba::analysis {
namespace {

using testing::Ibug68FromFeaturePoints;
using testing::OpenFaceCsv;
using testing::PosedFeaturePoints;

const render::FaceModel& Model() {
  static const render::FaceModel model = render::DefaultFace();
  return model;
}

// A 3-D track of the model's own points, one frame per FAP frame.
PointTrack ModelTrack(const std::vector<FapFrame>& frames, int dims = 3) {
  PointTrack track;
  track.source = "model.csv";
  track.dimensions = dims;
  for (size_t i = 0; i < frames.size(); ++i) {
    PointFrame f;
    f.frame_number = static_cast<int64_t>(i);
    f.line = static_cast<int64_t>(i) + 2;
    f.points = PosedFeaturePoints(Model(), frames[i]);
    if (dims == 2)
      for (FeaturePointId id : AllFeaturePoints())
        if (auto p = f.points.get(id)) f.points.set(id, {p->x, p->y, 0});
    track.frames.push_back(f);
  }
  return track;
}

FapFrame With(std::initializer_list<std::pair<int, int>> values) {
  FapFrame f;
  for (auto [fap, v] : values) f.set(fap, v);
  return f;
}

bool Mentions(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

TEST(Analyze, NamedNeutralFrameIsUsedAndUnknownOnesAreRefused) {
  PointTrack track = ModelTrack({With({{31, 200}}), With({}), With({{31, 100}})});
  AnalysisOptions options;
  options.neutral_frame = 1;
  const auto r = AnalyzeTrack(track, options);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->neutral.frame_index, 1u);
  EXPECT_TRUE(r->neutral.evidence);
  EXPECT_NEAR(r->values[0][31 - 1], 200, 0.01);
  EXPECT_NEAR(r->values[2][31 - 1], 100, 0.01);
  options.neutral_frame = 7;
  const auto missing = AnalyzeTrack(track, options);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("no frame numbered 7"), std::string::npos);
  track.frames[1].valid = false;
  options.neutral_frame = 1;
  EXPECT_FALSE(AnalyzeTrack(track, options).ok());
}

TEST(Analyze, WithoutEvidenceTheFirstFrameIsTheNeutralWithAWarning) {
  const auto r = AnalyzeTrack(ModelTrack({With({}), With({{3, 300}})}), {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->neutral.frame_index, 0u);
  EXPECT_FALSE(r->neutral.evidence);
  EXPECT_TRUE(Mentions(r->warnings, "no evidence of a neutral face"));
}

TEST(Analyze, OpenFaceAuIntensitiesChooseTheNeutral) {
  std::vector<std::array<Vec3, kIbugPointCount>> faces;
  for (int jaw : {300, 0, 200}) faces.push_back(Ibug68FromFeaturePoints(PosedFeaturePoints(Model(), With({{3, jaw}}))));
  LandmarkReadOptions read;
  read.source_name = "au.csv";
  const auto track = ReadLandmarkText(OpenFaceCsv(faces, {}, {}, {2.5, 0.3, 1.8}), read);
  ASSERT_TRUE(track.ok());
  const auto r = AnalyzeTrack(*track, {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->neutral.frame_index, 1u);
  EXPECT_TRUE(r->neutral.evidence);
  EXPECT_TRUE(r->warnings.empty() || !Mentions(r->warnings, "neutral"));
  EXPECT_GT(r->values[0][3 - 1], 150);  // the jaw that was open relative to the neutral
  // Every AU strong: no evidence, a warning, still the least expressive frame.
  const auto busy = ReadLandmarkText(OpenFaceCsv(faces, {}, {}, {2.5, 1.3, 1.8}), read);
  const auto r2 = AnalyzeTrack(*busy, {});
  ASSERT_TRUE(r2.ok());
  EXPECT_EQ(r2->neutral.frame_index, 1u);
  EXPECT_FALSE(r2->neutral.evidence);
  EXPECT_TRUE(Mentions(r2->warnings, "no frame of au.csv is neutral"));
}

TEST(Analyze, PyFeatTemplateServesAsTheNeutralOfLastResort) {
  PointTrack one = ModelTrack({With({{3, 200}})}, 2);
  one.from_68_points = true;
  one.neutral_evidence_threshold = 0.5;
  one.neutral_evidence_name = "py-feat's neutral probability";
  one.frames[0].neutral_score = 0.01;
  const auto r = AnalyzeTrack(one, {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_FALSE(r->neutral.frame_index.has_value());
  EXPECT_NE(r->neutral.rule.find("template"), std::string::npos);
  // Asked for explicitly; refused for 3-D tracks.
  AnalysisOptions options;
  options.neutral_template = true;
  EXPECT_TRUE(AnalyzeTrack(one, options).ok());
  const auto refused = AnalyzeTrack(ModelTrack({With({})}), options);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("2-D 68-point"), std::string::npos);
}

TEST(Analyze, NeutralFileMustMatchTheTracksDimensions) {
  const PointTrack track = ModelTrack({With({{31, 120}})});
  const PointTrack neutral = ModelTrack({With({})});
  AnalysisOptions options;
  options.neutral_track = &neutral;
  const auto r = AnalyzeTrack(track, options);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->values[0][31 - 1], 120, 0.01);
  const PointTrack flat = ModelTrack({With({})}, 2);
  options.neutral_track = &flat;
  EXPECT_FALSE(AnalyzeTrack(track, options).ok());
}

TEST(Analyze, AnImpossibleNeutralIsAOneLineError) {
  PointTrack track = ModelTrack({With({}), With({})});
  track.frames[0].points.set({3, 6}, *track.frames[0].points.get({3, 5}));  // pupils coincide
  AnalysisOptions options;
  options.neutral_frame = 0;
  for (Method m : {Method::kFit, Method::kTable2}) {
    options.method = m;
    const auto r = AnalyzeTrack(track, options);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().message().rfind("model.csv:2: neutral frame 0: ", 0), 0u) << r.status().message();
    EXPECT_EQ(r.status().message().find('\n'), std::string::npos);
  }
  PointTrack few = ModelTrack({With({})});
  FeaturePointSet eyes;
  for (FeaturePointId id : {FeaturePointId{3, 5}, FeaturePointId{3, 6}, FeaturePointId{8, 1}})
    eyes.set(id, *few.frames[0].points.get(id));
  few.frames[0].points = eyes;
  const auto r = AnalyzeTrack(few, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("FAPU need feature points"), std::string::npos);
}

TEST(Analyze, WhichFapsEachMethodEstimates) {
  const std::vector<FeaturePointId> ibug = TrackedIbugPoints();
  const FapMask t3 = EstimableFaps(Method::kTable2, ibug, 3, Model());
  const FapMask t2 = EstimableFaps(Method::kTable2, ibug, 2, Model());
  for (int fap : {3, 4, 5, 6, 7, 19, 20, 21, 22, 31, 32, 33, 34, 35, 36, 37, 38, 53, 54, 48, 49, 50})
    EXPECT_TRUE(t3.test(static_cast<size_t>(fap - 1))) << fap;
  EXPECT_EQ(t3.count(), 22u);
  EXPECT_EQ(t2.count(), 20u);  // head roll only
  const FapMask f3 = EstimableFaps(Method::kFit, ibug, 3, Model());
  const FapMask f2 = EstimableFaps(Method::kFit, ibug, 2, Model());
  // More than Table 2: both corners separately, the lips' halfway points, corner raises, jaw thrust.
  for (int fap : {8, 9, 10, 11, 12, 13, 14, 51, 52, 55, 56, 57, 58, 59, 60})
    EXPECT_TRUE(f3.test(static_cast<size_t>(fap - 1))) << fap;
  // Not measurable from 68 points: eyeballs (no pupil), cheeks, tongue, ears.
  for (int fap : {23, 24, 25, 26, 29, 30, 39, 41, 43, 47, 65, 68})
    EXPECT_FALSE(f3.test(static_cast<size_t>(fap - 1))) << fap;
  // 2-D: nothing along z (jaw thrust, lip pushes) and no nose FAPs.
  for (int fap : {14, 16, 17, 63, 64}) EXPECT_FALSE(f2.test(static_cast<size_t>(fap - 1))) << fap;
  std::vector<FeaturePointId> all;
  for (const auto& [id, v] : Model().feature_vertices) all.push_back(id);
  EXPECT_GT(EstimableFaps(Method::kFit, all, 3, Model()).count(), 60u);
}

TEST(Analyze, FramesWithoutLandmarksHoldTheLastEstimate) {
  PointTrack track = ModelTrack({With({}), With({{31, 150}}), With({{31, 50}}), With({{31, 90}})});
  track.frames[2].valid = false;
  track.frames[2].points = {};
  track.invalid_rows = 1;
  AnalysisOptions options;
  options.neutral_frame = 0;
  const auto r = AnalyzeTrack(track, options);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->frames[2].valid);
  EXPECT_EQ(r->track.frames[2].value(31), r->track.frames[1].value(31));
  EXPECT_EQ(r->track.frames[3].value(31), 90);
  EXPECT_TRUE(Mentions(r->notes, "hold the previous values"));
}

TEST(Analyze, UnidirectionalFapsStayNonNegative) {
  // The jaw "closing" beyond the neutral: a neutral with the jaw open by 200.
  const auto r = AnalyzeTrack(ModelTrack({With({{3, 200}}), With({})}), {});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->track.frames[1].value(3), 0);
}

TEST(Analyze, SmoothingReducesLandmarkNoise) {
  std::vector<FapFrame> frames(60, With({{31, 120}, {3, 200}}));
  frames[0] = With({});
  PointTrack track = ModelTrack(frames);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.004);
  for (size_t i = 1; i < track.frames.size(); ++i)
    for (FeaturePointId id : AllFeaturePoints())
      if (auto p = track.frames[i].points.get(id)) track.frames[i].points.set(id, {p->x + noise(rng), p->y + noise(rng), p->z + noise(rng)});
  auto rms = [&](double smooth) {
    AnalysisOptions options;
    options.neutral_frame = 0;
    options.fps = 25;
    options.smooth_seconds = smooth;
    const auto r = AnalyzeTrack(track, options);
    EXPECT_TRUE(r.ok());
    double sum = 0;
    for (size_t i = 10; i < 50; ++i) sum += std::pow(r->values[i][31 - 1] - 120, 2);
    return std::sqrt(sum / 40);
  };
  EXPECT_LT(rms(0.2), 0.5 * rms(0));
}

TEST(Analyze, FrameRateFromTheInputUnlessAStreamCannotCarryIt) {
  PointTrack track = ModelTrack({With({}), With({{31, 50}})});
  track.fps = 30;
  EXPECT_DOUBLE_EQ(AnalyzeTrack(track, {})->track.fps, 30);
  track.fps = 1000;  // OpenFace_Test.csv's timestamps step 1 ms
  const auto r = AnalyzeTrack(track, {});
  EXPECT_DOUBLE_EQ(r->track.fps, kDefaultFps);
  EXPECT_TRUE(Mentions(r->warnings, "1000 frames/s"));
  AnalysisOptions options;
  options.fps = 50;
  EXPECT_DOUBLE_EQ(AnalyzeTrack(track, options)->track.fps, 50);
  track.fps = 0;
  const auto none = AnalyzeTrack(track, {});
  EXPECT_DOUBLE_EQ(none->track.fps, kDefaultFps);
  EXPECT_TRUE(Mentions(none->notes, "no timestamps"));
}

TEST(Analyze, TwoDimensionalInputIsSaidToBeAnApproximation) {
  const auto r = AnalyzeTrack(ModelTrack({With({}), With({{3, 300}})}, 2), {});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(Mentions(r->notes, "2-D points"));
  EXPECT_EQ(r->dimensions, 2);
}

}  // namespace
}  // namespace fba::analysis
