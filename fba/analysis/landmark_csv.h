// Landmark CSV files in, and the toolkit's own feature-point CSV out.
//
// Readers (the format is detected from the header row, or forced):
//  * OpenFace 2.x FeatureExtraction output: old and new column layouts, ", " or "," separators,
//    columns found by name. 3-D landmarks X_i/Y_i/Z_i (mm, camera frame) are preferred; x_i/y_i
//    (pixels) with use_2d or when the file has no 3-D columns. Rows with success = 0 are kept as
//    invalid frames and counted; rows of a face other than face_id 0 are skipped. The timestamp
//    column gives the frame rate, the AU intensities (AU*_r) a neutral score.
//  * py-feat detector output: x_i/y_i (pixels), FaceScore as confidence, the "neutral"
//    probability as a neutral score. A row whose landmarks are all empty or NaN (no face found)
//    is an invalid frame.
//  * The feature-point CSV of this toolkit (README "Analysis"): one row per point and frame,
//        frame,time,point,x,y,z,px,py,confidence
//    with `frame`, `point` (MPEG-4 "G.I"), `x`, `y` required and the rest optional; x, y, z are
//    face or world coordinates with y up (model units, mm, ...), px, py image pixels with y down.
//    A file with z is 3-D; use_2d reads px, py (or x, y without z) instead.
// 68-point layouts become MPEG-4 feature points through the one table of ibug68.h.
//
// Every malformed input is one error "file:line: ..." naming the row and column: a missing
// landmark column, a cell that is not a finite number, a row with more or fewer fields than the
// header, no frame with landmarks at all. Memory follows the text.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "fba/analysis/point_track.h"
#include "fba/status.h"

namespace fba::analysis {

enum class LandmarkFormat { kAuto, kOpenFace, kPyFeat, kPoints };
std::string_view LandmarkFormatName(LandmarkFormat format);  // "auto", "openface", "py-feat", "points"
std::optional<LandmarkFormat> LandmarkFormatByName(std::string_view name);

struct LandmarkReadOptions {
  std::string source_name = "<input>";
  LandmarkFormat format = LandmarkFormat::kAuto;
  bool use_2d = false;  // image-plane landmarks instead of 3-D ones
};

Result<PointTrack> ReadLandmarkText(std::string_view text, const LandmarkReadOptions& options);
Result<PointTrack> ReadLandmarkFile(const std::string& path, LandmarkReadOptions options);

// One frame of the toolkit's feature-point CSV: points in face/world coordinates and, when
// known, the same points in image pixels.
struct PointCsvFrame {
  int64_t frame_number = 0;
  std::optional<double> time;
  std::optional<double> confidence;
  FeaturePointSet points;
  bool three_d = true;               // write z
  std::optional<FeaturePointSet> pixels;
};

// Writes the header, then appends frames; rows in group/index order within a frame. Numbers
// are written in their shortest exact form, so reading the text back gives the same doubles.
class PointCsvWriter {
 public:
  // The columns are fixed at construction: time, z, px/py and confidence are included on request.
  PointCsvWriter(bool with_time, bool three_d, bool with_pixels, bool with_confidence);
  void Add(const PointCsvFrame& frame);
  const std::string& text() const { return text_; }

 private:
  bool with_time_, three_d_, with_pixels_, with_confidence_;
  std::string text_;
};

}  // namespace fba::analysis
