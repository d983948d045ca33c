// A neutral reference averaged over several frames (AnalysisOptions::neutral_last_frame, `fba
// analyze --neutral FIRST-LAST`): the mean of the frames, each aligned to the first, so head
// movement between them does not blur it; what it reports; the ranges it refuses.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis_test_util.h"
#include "fba/analysis/analyze.h"

namespace fba::analysis {
namespace {

using testing::PosedFeaturePoints;

const render::FaceModel& Model() {
  static const render::FaceModel model = render::DefaultFace();
  return model;
}

FapFrame With(std::initializer_list<std::pair<int, int>> values) {
  FapFrame f;
  for (auto [fap, v] : values) f.set(fap, v);
  return f;
}

// The frame's points turned by `yaw` radians about the vertical and moved, as a head moves.
FeaturePointSet Moved(const FeaturePointSet& points, double yaw, Vec3 shift) {
  FeaturePointSet out;
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (FeaturePointId id : AllFeaturePoints())
    if (auto p = points.get(id)) out.set(id, {c * p->x + s * p->z + shift.x, p->y + shift.y, -s * p->x + c * p->z + shift.z});
  return out;
}

// Frames 0 and 1 hold the inner brows at +40 and -40 (their mean is the neutral face), frame 1
// with the head turned and moved; frame 2 raises them to 200, frame 3 has no landmarks.
PointTrack TwoHalfNeutrals() {
  PointTrack track;
  track.source = "pair.csv";
  const FapFrame frames[] = {With({{31, 40}, {32, 40}}), With({{31, -40}, {32, -40}}), With({{31, 200}, {32, 200}}),
                             With({})};
  for (int i = 0; i < 4; ++i) {
    PointFrame f;
    f.frame_number = 10 + i;
    f.line = i + 2;
    f.points = PosedFeaturePoints(Model(), frames[i]);
    if (i == 1) f.points = Moved(f.points, 0.15, {0.02, -0.01, 0.03});
    f.valid = i != 3;
    track.frames.push_back(f);
  }
  return track;
}

TEST(NeutralFrames, TheMeanOfSeveralFramesIsTheReference) {
  AnalysisOptions options;
  options.model = &Model();
  options.symmetry_stddev = 0;
  options.neutral_frame = 10;
  const auto one = AnalyzeTrack(TwoHalfNeutrals(), options);
  ASSERT_TRUE(one.ok()) << one.status().message();
  EXPECT_EQ(one->neutral.measured_frames, 1);
  EXPECT_NEAR(one->values[2][31 - 1], 160, 3);  // relative to a face whose brows are at +40

  options.neutral_last_frame = 13;  // frame 13 has no landmarks: left out
  const auto mean = AnalyzeTrack(TwoHalfNeutrals(), options);
  ASSERT_TRUE(mean.ok()) << mean.status().message();
  EXPECT_EQ(mean->neutral.measured_frames, 3);  // 10, 11 (turned, aligned back) and 12
  EXPECT_EQ(mean->neutral.frame_index, 0u);
  EXPECT_TRUE(mean->neutral.evidence);
  EXPECT_NE(mean->neutral.rule.find("the mean of 3 frames"), std::string::npos) << mean->neutral.rule;
  EXPECT_NE(mean->neutral.rule.find("1 without landmarks"), std::string::npos) << mean->neutral.rule;
  // The reference holds the brows at (40 - 40 + 200) / 3.
  EXPECT_NEAR(mean->values[2][31 - 1], 200 - 200.0 / 3, 3);

  options.neutral_last_frame = 11;  // +40 and -40: the neutral face itself, though the head moved
  const auto pair = AnalyzeTrack(TwoHalfNeutrals(), options);
  ASSERT_TRUE(pair.ok()) << pair.status().message();
  EXPECT_EQ(pair->neutral.measured_frames, 2);
  EXPECT_NEAR(pair->values[2][31 - 1], 200, 3);
  EXPECT_NEAR(pair->values[2][32 - 1], 200, 3);
}

TEST(NeutralFrames, RangesWithoutFramesAreRefused) {
  AnalysisOptions options;
  options.neutral_frame = 12;
  options.neutral_last_frame = 11;
  const auto backwards = AnalyzeTrack(TwoHalfNeutrals(), options);
  ASSERT_FALSE(backwards.ok());
  EXPECT_NE(backwards.status().message().find("pair.csv: neutral frames 12-11: the last is before the first"),
            std::string::npos)
      << backwards.status().message();
  options.neutral_frame = 13;
  options.neutral_last_frame = 40;  // only frame 13, which has no landmarks
  const auto empty = AnalyzeTrack(TwoHalfNeutrals(), options);
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.status().message().find("no frame numbered 13-40 with landmarks"), std::string::npos)
      << empty.status().message();
}

}  // namespace
}  // namespace fba::analysis
