// Helpers of the analysis tests: landmark files written the way the trackers write them, from
// the default face posed by FAPs, so that what the analysis must find is known.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "fba/analysis/ibug68.h"
#include "fba/fap_track.h"
#include "fba/render/deform.h"
#include "fba/render/face_model.h"
#include "fba/render/face_shapes.h"

namespace fba::testing {

// The model's feature points (those on vertices) posed by a frame.
inline FeaturePointSet PosedFeaturePoints(const render::FaceModel& model, const FapFrame& frame) {
  std::vector<uint32_t> vertices;
  for (const auto& [id, v] : model.feature_vertices) vertices.push_back(v);
  render::PointDeformer deformer(model, vertices);
  std::vector<render::Vec3f> posed;
  deformer.Pose(render::EffectiveFapValues(frame), posed);
  FeaturePointSet out;
  for (size_t i = 0; i < vertices.size(); ++i)
    out.set(model.feature_vertices[i].first, {posed[i].x, posed[i].y, posed[i].z});
  return out;
}

// 68 landmarks that map back onto these feature points (analysis/ibug68.h): each landmark a
// feature point is made of sits on it; landmarks no MPEG-4 point uses sit on the chin.
inline std::array<Vec3, analysis::kIbugPointCount> Ibug68FromFeaturePoints(const FeaturePointSet& points) {
  std::array<Vec3, analysis::kIbugPointCount> out{};
  const Vec3 chin = *points.get({2, 1});
  out.fill(chin);
  for (const analysis::IbugFeaturePoint& m : analysis::IbugToMpeg4()) {
    if (m.role != analysis::IbugRole::kTracked) continue;
    for (int i = 0; i < m.count; ++i) out[static_cast<size_t>(m.landmarks[static_cast<size_t>(i)])] = *points.get(m.point);
  }
  return out;
}

struct OpenFaceLayout {
  bool face_id = false;   // OpenFace 2.2 writes face_id after frame
  bool gaze_angle = false;
  bool eye_landmarks = false;  // eye_lmk_x_0.. columns (not read)
  std::string separator = ", ";
};

// An OpenFace FeatureExtraction CSV: model-space points (x to the face's left, y up, z toward
// the viewer) as a camera 600 mm away sees them (X right, Y down, Z away; 100 mm per model
// unit), 2-D landmarks by a pinhole of focal 500 px centred on (320, 240).
inline std::string OpenFaceCsv(const std::vector<std::array<Vec3, analysis::kIbugPointCount>>& frames,
                               const OpenFaceLayout& layout, const std::vector<int>& success = {},
                               const std::vector<double>& au_max = {}) {
  const std::string& s = layout.separator;
  std::string out = "frame";
  if (layout.face_id) out += s + "face_id";
  out += s + "timestamp" + s + "confidence" + s + "success";
  for (const char* g : {"gaze_0_x", "gaze_0_y", "gaze_0_z"}) out += s + g;
  if (layout.gaze_angle) out += s + "gaze_angle_x" + s + "gaze_angle_y";
  if (layout.eye_landmarks)
    for (int i = 0; i < 4; ++i) out += s + "eye_lmk_x_" + std::to_string(i);
  for (const char* p : {"pose_Tx", "pose_Ty", "pose_Tz", "pose_Rx", "pose_Ry", "pose_Rz"}) out += s + p;
  for (const char* axis : {"x", "y", "X", "Y", "Z"})
    for (int i = 0; i < analysis::kIbugPointCount; ++i) out += s + axis + "_" + std::to_string(i);
  for (const char* au : {"AU01_r", "AU12_r", "AU45_r", "AU01_c"}) out += s + au;
  out += "\n";
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return std::string(buf);
  };
  for (size_t f = 0; f < frames.size(); ++f) {
    // OpenFace's data rows use plain commas even where its header has ", ".
    const std::string c = ",";
    out += std::to_string(f + 1);
    if (layout.face_id) out += c + "0";
    out += c + num(0.04 * static_cast<double>(f)) + c + "0.98" + c + std::to_string(success.empty() ? 1 : success[f]);
    out += c + "0" + c + "0" + c + "-1";
    if (layout.gaze_angle) out += c + "0" + c + "0";
    if (layout.eye_landmarks) out += c + "1" + c + "2" + c + "3" + c + "4";
    out += c + "0" + c + "0" + c + "600" + c + "0" + c + "0" + c + "0";
    std::array<std::array<double, 5>, analysis::kIbugPointCount> v{};
    for (int i = 0; i < analysis::kIbugPointCount; ++i) {
      const Vec3& p = frames[f][static_cast<size_t>(i)];
      const double X = 100 * p.x, Y = -100 * p.y, Z = 600 - 100 * p.z;
      v[static_cast<size_t>(i)] = {320 + 500 * X / Z, 240 + 500 * Y / Z, X, Y, Z};
    }
    for (int axis = 0; axis < 5; ++axis)
      for (int i = 0; i < analysis::kIbugPointCount; ++i) out += c + num(v[static_cast<size_t>(i)][static_cast<size_t>(axis)]);
    const double au = au_max.empty() ? 0.2 : au_max[f];
    out += c + num(au) + c + num(au / 2) + c + "0" + c + "0";
    out += "\n";
  }
  return out;
}

}  // namespace fba::testing
