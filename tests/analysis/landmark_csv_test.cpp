// The landmark CSV readers (OpenFace 2.x old and new layouts, py-feat, the points CSV), the
// points CSV writer, and the one-line errors on every kind of broken input.
#include "fba/analysis/landmark_csv.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "analysis_test_util.h"
#include "fba/render/face_model.h"

namespace fba::analysis {
namespace {

using testing::Ibug68FromFeaturePoints;
using testing::OpenFaceCsv;
using testing::OpenFaceLayout;
using testing::PosedFeaturePoints;

std::vector<std::array<Vec3, kIbugPointCount>> Faces(int count) {
  const render::FaceModel model = render::DefaultFace();
  std::vector<std::array<Vec3, kIbugPointCount>> out;
  for (int i = 0; i < count; ++i) {
    FapFrame f;
    f.set(3, 100 * i);
    f.set(31, 40 * i);
    out.push_back(Ibug68FromFeaturePoints(PosedFeaturePoints(model, f)));
  }
  return out;
}

LandmarkReadOptions Named(const std::string& name, bool use_2d = false) {
  LandmarkReadOptions o;
  o.source_name = name;
  o.use_2d = use_2d;
  return o;
}

TEST(LandmarkCsv, OpenFaceOldLayoutWithSpacedHeader) {
  const auto faces = Faces(3);
  const auto track = ReadLandmarkText(OpenFaceCsv(faces, {}), Named("old.csv"));
  ASSERT_TRUE(track.ok()) << track.status().message();
  EXPECT_EQ(track->dimensions, 3);
  EXPECT_TRUE(track->from_68_points);
  EXPECT_NE(track->format.find("OpenFace"), std::string::npos);
  ASSERT_EQ(track->frames.size(), 3u);
  EXPECT_DOUBLE_EQ(track->fps, 25);
  EXPECT_EQ(track->frames[0].frame_number, 1);
  EXPECT_DOUBLE_EQ(*track->frames[1].confidence, 0.98);
  EXPECT_NEAR(*track->frames[0].neutral_score, 1 - 0.2 / 5, 1e-12);
  EXPECT_NEAR(*track->neutral_evidence_threshold, 0.8, 1e-12);
  // Camera frame, 100 mm per model unit: X = 100 x, Y = -100 y, Z = 600 - 100 z.
  const Vec3 chin = faces[2][8];
  const Vec3 read = *track->frames[2].points.get({2, 1});
  EXPECT_NEAR(read.x, 100 * chin.x, 1e-6);
  EXPECT_NEAR(read.y, -100 * chin.y, 1e-6);
  EXPECT_NEAR(read.z, 600 - 100 * chin.z, 1e-6);
  // The upper-lid midpoint is the mean of landmarks 43 and 44.
  const Vec3 lid = *track->frames[0].points.get({3, 1});
  EXPECT_NEAR(lid.x, 100 * 0.5 * (faces[0][43].x + faces[0][44].x), 1e-6);
  EXPECT_EQ(track->stand_ins.size(), 2u);
  EXPECT_TRUE(track->is_stand_in({3, 5}));
}

TEST(LandmarkCsv, OpenFaceNewLayoutWithPlainCommasReadsTheSame) {
  const auto faces = Faces(2);
  OpenFaceLayout layout;
  layout.face_id = layout.gaze_angle = layout.eye_landmarks = true;
  layout.separator = ",";
  const auto a = ReadLandmarkText(OpenFaceCsv(faces, {}), Named("a.csv"));
  const auto b = ReadLandmarkText(OpenFaceCsv(faces, layout), Named("b.csv"));
  ASSERT_TRUE(a.ok() && b.ok()) << b.status().message();
  for (size_t f = 0; f < 2; ++f)
    for (FeaturePointId id : AllFeaturePoints()) {
      const auto p = a->frames[f].points.get(id), q = b->frames[f].points.get(id);
      ASSERT_EQ(p.has_value(), q.has_value());
      if (p) {
        EXPECT_EQ(p->x, q->x);
      }
    }
}

TEST(LandmarkCsv, OpenFace2dLandmarksOnRequest) {
  const auto track = ReadLandmarkText(OpenFaceCsv(Faces(2), {}), Named("x.csv", true));
  ASSERT_TRUE(track.ok());
  EXPECT_EQ(track->dimensions, 2);
  EXPECT_NE(track->format.find("2-D"), std::string::npos);
  EXPECT_EQ(track->frames[0].points.get({2, 1})->z, 0);
  EXPECT_GT(track->frames[0].points.get({2, 1})->y, 240);  // the chin is below the image centre
}

TEST(LandmarkCsv, OpenFaceRowsWithoutSuccessAreCountedAndCarryNoPoints) {
  const auto track = ReadLandmarkText(OpenFaceCsv(Faces(4), {}, {1, 0, 1, 0}), Named("s.csv"));
  ASSERT_TRUE(track.ok());
  EXPECT_EQ(track->invalid_rows, 2);
  EXPECT_FALSE(track->frames[1].valid);
  EXPECT_FALSE(track->frames[1].points.get({2, 1}).has_value());
  EXPECT_TRUE(track->frames[2].valid);
}

TEST(LandmarkCsv, OpenFaceOtherFacesAreSkipped) {
  OpenFaceLayout layout;
  layout.face_id = true;
  std::string text = OpenFaceCsv(Faces(2), layout);
  // Duplicate the second row as face 1.
  const size_t last = text.rfind('\n', text.size() - 2);
  std::string row = text.substr(last + 1);
  row.replace(row.find(','), 2, ",1");
  text += row;
  const auto track = ReadLandmarkText(text, Named("multi.csv"));
  ASSERT_TRUE(track.ok()) << track.status().message();
  EXPECT_EQ(track->frames.size(), 2u);
  ASSERT_EQ(track->warnings.size(), 1u);
  EXPECT_NE(track->warnings[0].find("face_id 0"), std::string::npos);
}

std::string PyFeatCsv(const std::vector<std::array<Vec3, kIbugPointCount>>& faces, bool nan_row) {
  std::string out = "FaceRectX,FaceRectY,FaceRectWidth,FaceRectHeight,FaceScore";
  for (const char* axis : {"x", "y"})
    for (int i = 0; i < kIbugPointCount; ++i) out += std::string(",") + axis + "_" + std::to_string(i);
  out += ",Pitch,Roll,Yaw,AU01,happiness,neutral,input,frame\n";
  for (size_t f = 0; f < faces.size(); ++f) {
    out += "10,20,200,250,0.99";
    for (int axis = 0; axis < 2; ++axis)
      for (int i = 0; i < kIbugPointCount; ++i) {
        const Vec3& p = faces[f][static_cast<size_t>(i)];
        out += "," + (nan_row && f == 1 ? std::string("nan") : std::to_string(axis == 0 ? 300 + 200 * p.x : 300 - 200 * p.y));
      }
    out += ",1.5,-2,0.5,0.1,0.2," + std::string(f == 0 ? "0.7" : "0.1") + ",clip.mp4," + std::to_string(f) + "\n";
  }
  return out;
}

TEST(LandmarkCsv, PyFeatLandmarksAndTheDetectorsNeutralProbability) {
  const auto track = ReadLandmarkText(PyFeatCsv(Faces(3), true), Named("p.csv"));
  ASSERT_TRUE(track.ok()) << track.status().message();
  EXPECT_EQ(track->dimensions, 2);
  EXPECT_EQ(track->fps, 0);  // py-feat writes no timestamps
  ASSERT_EQ(track->frames.size(), 3u);
  EXPECT_DOUBLE_EQ(*track->frames[0].neutral_score, 0.7);
  EXPECT_DOUBLE_EQ(*track->frames[0].confidence, 0.99);
  EXPECT_FALSE(track->frames[1].valid);  // all landmarks NaN: no face found
  EXPECT_EQ(track->invalid_rows, 1);
}

TEST(LandmarkCsv, PointsCsvRoundTripsThroughTheWriter) {
  const render::FaceModel model = render::DefaultFace();
  PointCsvWriter writer(true, true, true, true);
  for (int i = 0; i < 3; ++i) {
    FapFrame f;
    f.set(19, 300 * i);
    PointCsvFrame frame;
    frame.frame_number = i;
    frame.time = i / 25.0;
    frame.confidence = 0.5 + 0.1 * i;
    frame.points = PosedFeaturePoints(model, f);
    frame.pixels.emplace();
    for (FeaturePointId id : AllFeaturePoints())
      if (auto p = frame.points.get(id)) frame.pixels->set(id, {256 + 200 * p->x, 256 - 200 * p->y, 0});
    writer.Add(frame);
  }
  const auto three = ReadLandmarkText(writer.text(), Named("pts.csv"));
  ASSERT_TRUE(three.ok()) << three.status().message();
  EXPECT_EQ(three->dimensions, 3);
  EXPECT_DOUBLE_EQ(three->fps, 25);
  EXPECT_DOUBLE_EQ(*three->frames[2].confidence, 0.7);
  FapFrame f;
  f.set(19, 600);
  const FeaturePointSet expected = PosedFeaturePoints(model, f);
  for (FeaturePointId id : AllFeaturePoints()) {
    const auto p = expected.get(id), q = three->frames[2].points.get(id);
    ASSERT_EQ(p.has_value(), q.has_value()) << FeaturePointName(id);
    if (p) {
      EXPECT_EQ(p->x, q->x);
      EXPECT_EQ(p->y, q->y);
      EXPECT_EQ(p->z, q->z);
    }
  }
  const auto pixels = ReadLandmarkText(writer.text(), Named("pts.csv", true));
  ASSERT_TRUE(pixels.ok());
  EXPECT_EQ(pixels->dimensions, 2);
  EXPECT_EQ(pixels->frames[2].points.get({3, 1})->x, 256 + 200 * expected.get({3, 1})->x);
}

TEST(LandmarkCsv, FormatIsDetectedOrForced) {
  EXPECT_EQ(LandmarkFormatByName("py-feat"), LandmarkFormat::kPyFeat);
  EXPECT_FALSE(LandmarkFormatByName("dlib").has_value());
  LandmarkReadOptions forced = Named("f.csv");
  forced.format = LandmarkFormat::kPyFeat;  // an OpenFace file read as py-feat still has x_i / y_i
  const auto track = ReadLandmarkText(OpenFaceCsv(Faces(1), {}), forced);
  ASSERT_TRUE(track.ok()) << track.status().message();
  EXPECT_EQ(track->dimensions, 2);
}

// Every broken input: one line, "name:line:", the column where one is at fault, and no track.
struct BadCase {
  const char* what;
  std::string text;
  std::string expect_line;  // "name:N:"
  std::string expect_in_message;
};

std::vector<BadCase> BadCases() {
  const std::string good = OpenFaceCsv(Faces(2), {});
  const size_t row1 = good.find('\n') + 1;
  auto replace_cell = [&](const std::string& value) {
    std::string t = good;
    // The first landmark cell of row 1 (x_0): after frame, timestamp, confidence, success,
    // three gaze cells and six pose cells.
    size_t pos = row1;
    for (int i = 0; i < 13; ++i) pos = t.find(',', pos) + 1;
    t.replace(pos, t.find(',', pos) - pos, value);
    return t;
  };
  std::string missing = good;
  missing.replace(missing.find(" Y_17,"), 6, " Q_17,");
  std::string ragged = good;
  ragged.insert(ragged.find('\n', row1), ",7");
  std::string short_row = good;
  short_row.erase(short_row.rfind(','), std::string::npos);
  short_row += "\n";
  const std::string failed = OpenFaceCsv(Faces(2), {}, {0, 0});
  return {
      {"a non-numeric cell", replace_cell("abc"), "bad.csv:2:", "'x_0'"},
      {"NaN", replace_cell("nan"), "bad.csv:2:", "'x_0'"},
      {"infinity", replace_cell("inf"), "bad.csv:2:", "finite number"},
      {"a missing landmark column", missing, "bad.csv:1:", "'Y_17'"},
      {"a row with an extra field", ragged, "bad.csv:2:", "fields"},
      {"a row with a field missing", short_row, "bad.csv:3:", "fields"},
      {"no usable frame", failed, "bad.csv:1:", "at least one frame with landmarks"},
      {"a header and nothing else", good.substr(0, row1), "bad.csv:1:", "at least one row"},
      {"an empty file", "", "bad.csv:1:", "header"},
      {"an unknown header", "a,b,c\n1,2,3\n", "bad.csv:1:", "expected the header"},
      {"a bad feature point", "frame,point,x,y\n0,3.99,1,2\n", "bad.csv:2:", "'point'"},
      {"a point twice", "frame,point,x,y\n0,3.5,1,2\n0,3.5,1,2\n", "bad.csv:3:", "twice"},
      {"a frame split", "frame,point,x,y\n0,3.5,1,2\n1,3.5,1,2\n0,3.6,1,2\n", "bad.csv:4:", "together"},
      {"a bad confidence", "frame,point,x,y,confidence\n0,3.5,1,2,7\n", "bad.csv:2:", "'confidence'"},
      {"a non-integer frame", "frame,point,x,y\n0.5,3.5,1,2\n", "bad.csv:2:", "'frame'"},
      {"duplicate columns", "frame,point,x,x,y\n0,3.5,1,1,2\n", "bad.csv:1:", "twice"},
  };
}

TEST(LandmarkCsv, BrokenInputGivesOneLineErrorNamingFileRowAndColumn) {
  for (const BadCase& c : BadCases()) {
    const auto track = ReadLandmarkText(c.text, Named("bad.csv"));
    ASSERT_FALSE(track.ok()) << c.what;
    const std::string& m = track.status().message();
    EXPECT_EQ(m.find('\n'), std::string::npos) << c.what << ": " << m;
    EXPECT_EQ(m.rfind(c.expect_line, 0), 0u) << c.what << ": " << m;
    EXPECT_NE(m.find(c.expect_in_message), std::string::npos) << c.what << ": " << m;
  }
}

}  // namespace
}  // namespace fba::analysis
