// Landmark CSV readers (OpenFace 2.x, py-feat, the toolkit's own point CSV) and the point CSV
// writer. Lines, fields and numbers are scanned with the .fap reader's machinery
// (fba/text_lines.h); errors are one line "file:line: ...".
#include "fba/analysis/landmark_csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <unordered_map>

#include "fba/analysis/ibug68.h"
#include "fba/file_io.h"
#include "fba/text_lines.h"

namespace fba::analysis {
namespace {

using text::CsvFields;
using text::Lines;
using text::ParseDouble;
using text::ParseInt64;
using text::Quote;

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr size_t kMaxColumns = 100000;  // far beyond any tracker's output; bounds the header
constexpr double kMaxCoordinate = 1e7;  // beyond any image or scene, and squares stay finite
// OpenFace rates AU intensity 0..5; below 1 (FACS "trace") no AU is visibly present, which is
// what a neutral face is.
constexpr double kOpenFaceAuScale = 5.0;
constexpr double kOpenFaceNeutralAu = 1.0;
// py-feat's neutral probability: above one half, "neutral" is the detector's own verdict.
constexpr double kPyFeatNeutralProbability = 0.5;

bool IsNanText(std::string_view s) {
  if (s.size() != 3 && s.size() != 4) return false;
  if (s.front() == '-' || s.front() == '+') s.remove_prefix(1);
  return s.size() == 3 && (s[0] == 'n' || s[0] == 'N') && (s[1] == 'a' || s[1] == 'A') && (s[2] == 'n' || s[2] == 'N');
}

// A CSV text: the header row and the rows after it, with the error conventions of the project.
class CsvText {
 public:
  CsvText(std::string_view text, std::string source) : lines_(StripBom(text)), source_(std::move(source)) {}

  Status ReadHeader() {
    std::string_view line;
    if (!lines_.Next(line, header_line_)) {
      return ParseError(source_ + ":" + std::to_string(std::max<int64_t>(lines_.physical_lines(), 1)) +
                        ": expected a header row of column names, found end of file");
    }
    CsvFields fields(line);
    std::string_view name;
    while (fields.Next(name)) {
      if (names_.size() >= kMaxColumns)
        return Error(header_line_, "expected at most " + std::to_string(kMaxColumns) + " columns");
      if (!index_.emplace(name, static_cast<int>(names_.size())).second && !name.empty())
        return Error(header_line_, "expected distinct column names, found " + Quote(name) + " twice");
      names_.push_back(name);
    }
    return Status::Ok();
  }

  bool Has(std::string_view name) const { return index_.count(name) > 0; }
  int Column(std::string_view name) const {
    const auto it = index_.find(name);
    return it == index_.end() ? -1 : it->second;
  }
  Status Require(std::string_view name, std::string_view what, int& column) const {
    column = Column(name);
    if (column >= 0) return Status::Ok();
    return Error(header_line_, "expected a column " + Quote(name) + " (" + std::string(what) + "), found none among " +
                                   std::to_string(names_.size()) + " columns");
  }
  size_t columns() const { return names_.size(); }
  std::string_view name(int column) const { return names_[static_cast<size_t>(column)]; }
  int64_t header_line() const { return header_line_; }

  // The next data row split into exactly columns() fields.
  Result<bool> NextRow(std::vector<std::string_view>& fields, int64_t& number) {
    std::string_view line;
    if (!lines_.Next(line, number)) return false;
    fields.clear();
    CsvFields split(line);
    std::string_view field;
    while (split.Next(field)) {
      if (fields.size() == names_.size()) {
        size_t more = 1;
        while (split.Next(field)) ++more;
        return Error(number, "expected " + std::to_string(names_.size()) + " fields as in the header (line " +
                                 std::to_string(header_line_) + "), found " + std::to_string(names_.size() + more));
      }
      fields.push_back(field);
    }
    if (fields.size() != names_.size()) {
      return Error(number, "expected " + std::to_string(names_.size()) + " fields as in the header (line " +
                               std::to_string(header_line_) + "), found " + std::to_string(fields.size()));
    }
    return true;
  }

  Status Number(const std::vector<std::string_view>& fields, int column, int64_t line, double& out) const {
    const std::string_view cell = fields[static_cast<size_t>(column)];
    if (ParseDouble(cell, out)) return Status::Ok();
    return Error(line, "column " + Quote(name(column)) + ": expected a finite number, found " + Quote(cell));
  }
  // A landmark coordinate: a finite number of a size coordinates have (pixels, mm, model units).
  Status Coordinate(const std::vector<std::string_view>& fields, int column, int64_t line, double& out) const {
    FBA_RETURN_IF_ERROR(Number(fields, column, line, out));
    if (std::fabs(out) <= kMaxCoordinate) return Status::Ok();
    return Error(line, "column " + Quote(name(column)) + ": expected a coordinate within +-1e7, found " +
                           Quote(fields[static_cast<size_t>(column)]));
  }
  Status Integer(const std::vector<std::string_view>& fields, int column, int64_t line, int64_t& out) const {
    const std::string_view cell = fields[static_cast<size_t>(column)];
    bool out_of_range = false;
    if (ParseInt64(cell, out, out_of_range) && !out_of_range) return Status::Ok();
    // Some writers print whole numbers as 12.0.
    double real = 0;
    if (ParseDouble(cell, real) && real == std::floor(real) && std::fabs(real) < 9e15) {
      out = static_cast<int64_t>(real);
      return Status::Ok();
    }
    return Error(line, "column " + Quote(name(column)) + ": expected an integer, found " + Quote(cell));
  }

  Status Error(int64_t line, const std::string& what) const {
    return ParseError(source_ + ":" + std::to_string(line) + ": " + what);
  }
  std::string Where(int64_t line) const { return source_ + ":" + std::to_string(line) + ": "; }

 private:
  static std::string_view StripBom(std::string_view text) {
    if (text.substr(0, kUtf8Bom.size()) == kUtf8Bom) text.remove_prefix(kUtf8Bom.size());
    return text;
  }

  Lines lines_;
  std::string source_;
  int64_t header_line_ = 0;
  std::vector<std::string_view> names_;
  std::unordered_map<std::string_view, int> index_;
};

// The columns of 68 landmarks named prefix + i (x_0 .. x_67), one prefix per axis.
struct IbugColumns {
  int dims = 0;
  std::array<std::array<int, kIbugPointCount>, 3> column{};
};

Status FindIbugColumns(const CsvText& csv, std::string_view prefixes, std::string_view what, IbugColumns& out) {
  out.dims = static_cast<int>(prefixes.size());
  for (int d = 0; d < out.dims; ++d)
    for (int i = 0; i < kIbugPointCount; ++i) {
      const std::string name = std::string(1, prefixes[static_cast<size_t>(d)]) + "_" + std::to_string(i);
      FBA_RETURN_IF_ERROR(csv.Require(name, what, out.column[static_cast<size_t>(d)][static_cast<size_t>(i)]));
    }
  return Status::Ok();
}

// Reads one row's 68 landmarks. 2-D image landmarks are stored as (x, y, 0).
Status ReadIbug(const CsvText& csv, const IbugColumns& cols, const std::vector<std::string_view>& fields, int64_t line,
                FeaturePointSet& points) {
  std::array<Vec3, kIbugPointCount> landmarks{};
  for (int i = 0; i < kIbugPointCount; ++i) {
    double v[3] = {0, 0, 0};
    for (int d = 0; d < cols.dims; ++d)
      FBA_RETURN_IF_ERROR(csv.Coordinate(fields, cols.column[static_cast<size_t>(d)][static_cast<size_t>(i)], line, v[d]));
    landmarks[static_cast<size_t>(i)] = {v[0], v[1], v[2]};
  }
  points = MapIbug68(landmarks);
  return Status::Ok();
}

// True when every landmark cell of the row is empty or NaN: a tracker's "no face here".
bool AllLandmarksMissing(const IbugColumns& cols, const std::vector<std::string_view>& fields) {
  for (int d = 0; d < cols.dims; ++d)
    for (int i = 0; i < kIbugPointCount; ++i) {
      const std::string_view cell = fields[static_cast<size_t>(cols.column[static_cast<size_t>(d)][static_cast<size_t>(i)])];
      if (!cell.empty() && !IsNanText(cell)) return false;
    }
  return true;
}

void AddStandIns(PointTrack& track) {
  track.from_68_points = true;
  for (const IbugFeaturePoint& m : IbugToMpeg4())
    if (m.role == IbugRole::kStandIn) track.stand_ins.push_back(m.point);
}

// Frame rate from the timestamps of consecutive rows: the median step. Irregular steps (a
// variable-rate source, dropped frames) are reported, once.
void SetFrameRateFromTimes(PointTrack& track, const CsvText& csv) {
  std::vector<double> steps;
  int64_t backwards_line = 0;
  for (size_t i = 1; i < track.frames.size(); ++i) {
    const auto& a = track.frames[i - 1].time;
    const auto& b = track.frames[i].time;
    if (!a || !b) continue;
    if (*b > *a) steps.push_back(*b - *a);
    else if (*b < *a && backwards_line == 0) backwards_line = track.frames[i].line;
  }
  if (backwards_line != 0)
    track.warnings.push_back(csv.Where(backwards_line) + "timestamp goes backwards; frames are kept in file order");
  if (steps.empty()) return;
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  // Timestamps printed with few decimals make 1 / step inexact: keep six decimals of the rate.
  track.fps = std::round(1e6 / median) / 1e6;
  const auto irregular = std::count_if(steps.begin(), steps.end(),
                                       [&](double s) { return std::fabs(s - median) > 0.25 * median; });
  if (irregular > 0)
    track.warnings.push_back(track.source + ": " + std::to_string(irregular) + " of " + std::to_string(steps.size()) +
                             " timestamp steps differ from the median step by more than 25 %; frames are timed at " +
                             "the median rate");
}

Status FinishTrack(PointTrack& track, const CsvText& csv) {
  const bool any_valid = std::any_of(track.frames.begin(), track.frames.end(), [](const PointFrame& f) { return f.valid; });
  if (track.frames.empty())
    return csv.Error(csv.header_line(), "expected at least one row of landmarks after the header, found none");
  if (!any_valid) {
    return csv.Error(csv.header_line(), "expected at least one frame with landmarks, found none (all " +
                                            std::to_string(track.frames.size()) +
                                            " rows are marked as failed or have no landmarks)");
  }
  return Status::Ok();
}

// A frame of a one-row-per-frame format: numbered by its `frame` column, or by its position.
Result<PointFrame> StartFrame(const CsvText& csv, const std::vector<std::string_view>& fields, int64_t line,
                              int frame_col, const PointTrack& track) {
  PointFrame frame;
  frame.line = line;
  frame.frame_number = static_cast<int64_t>(track.frames.size());
  if (frame_col >= 0) FBA_RETURN_IF_ERROR(csv.Integer(fields, frame_col, line, frame.frame_number));
  return frame;
}

Status ReadOpenFace(CsvText& csv, const LandmarkReadOptions& options, PointTrack& track) {
  const bool three_d = !options.use_2d && csv.Has("X_0");
  IbugColumns cols;
  FBA_RETURN_IF_ERROR(three_d ? FindIbugColumns(csv, "XYZ", "OpenFace 3-D landmarks X_0..X_67, Y_0..Y_67, Z_0..Z_67", cols)
                              : FindIbugColumns(csv, "xy", "OpenFace 2-D landmarks x_0..x_67, y_0..y_67", cols));
  // The landmark set not read is still checked: a broken cell there means a broken file.
  IbugColumns other;
  const bool check_other = three_d ? csv.Has("x_0") && FindIbugColumns(csv, "xy", "", other).ok()
                                   : csv.Has("X_0") && FindIbugColumns(csv, "XYZ", "", other).ok();
  track.dimensions = three_d ? 3 : 2;
  track.format = three_d ? "OpenFace 2.x CSV, 3-D landmarks X/Y/Z (mm, camera frame)"
                         : "OpenFace 2.x CSV, 2-D landmarks x/y (pixels)";
  if (!three_d && !options.use_2d)
    track.warnings.push_back(csv.Where(csv.header_line()) + "no 3-D landmark columns (X_i); reading the 2-D ones");
  int success = -1;
  FBA_RETURN_IF_ERROR(csv.Require("success", "OpenFace's tracking success flag", success));
  const int frame_col = csv.Column("frame"), time_col = csv.Column("timestamp"), conf_col = csv.Column("confidence");
  const int face_col = csv.Column("face_id");
  std::vector<int> au_cols;
  for (size_t c = 0; c < csv.columns(); ++c) {
    const std::string_view n = csv.name(static_cast<int>(c));
    if (n.size() > 4 && n.substr(0, 2) == "AU" && n.substr(n.size() - 2) == "_r") au_cols.push_back(static_cast<int>(c));
  }
  if (!au_cols.empty()) {
    track.neutral_evidence_threshold = 1.0 - kOpenFaceNeutralAu / kOpenFaceAuScale;
    track.neutral_evidence_name = "OpenFace AU intensities (all below 1 of 5)";
  }
  AddStandIns(track);
  std::vector<std::string_view> fields;
  int64_t line = 0, other_faces = 0, other_face_line = 0;
  for (;;) {
    FBA_ASSIGN_OR_RETURN(const bool more, csv.NextRow(fields, line));
    if (!more) break;
    FBA_ASSIGN_OR_RETURN(PointFrame frame, StartFrame(csv, fields, line, frame_col, track));
    if (face_col >= 0) {
      int64_t face = 0;
      FBA_RETURN_IF_ERROR(csv.Integer(fields, face_col, line, face));
      if (face != 0) {
        if (other_faces++ == 0) other_face_line = line;
        continue;
      }
    }
    int64_t ok = 0;
    FBA_RETURN_IF_ERROR(csv.Integer(fields, success, line, ok));
    if (ok != 0 && ok != 1) return csv.Error(line, "column 'success': expected 0 or 1, found " + Quote(fields[static_cast<size_t>(success)]));
    frame.valid = ok == 1;
    if (time_col >= 0) {
      double t = 0;
      FBA_RETURN_IF_ERROR(csv.Number(fields, time_col, line, t));
      frame.time = t;
    }
    if (conf_col >= 0) {
      double c = 0;
      FBA_RETURN_IF_ERROR(csv.Number(fields, conf_col, line, c));
      frame.confidence = std::clamp(c, 0.0, 1.0);
    }
    if (!au_cols.empty()) {
      double strongest = 0;
      for (int c : au_cols) {
        double v = 0;
        FBA_RETURN_IF_ERROR(csv.Number(fields, c, line, v));
        strongest = std::max(strongest, v);
      }
      frame.neutral_score = std::clamp(1.0 - strongest / kOpenFaceAuScale, 0.0, 1.0);
    }
    FBA_RETURN_IF_ERROR(ReadIbug(csv, cols, fields, line, frame.points));
    if (check_other) {
      FeaturePointSet unused;
      FBA_RETURN_IF_ERROR(ReadIbug(csv, other, fields, line, unused));
    }
    if (!frame.valid) {
      ++track.invalid_rows;
      frame.points = FeaturePointSet{};
    }
    track.frames.push_back(std::move(frame));
  }
  if (other_faces > 0)
    track.warnings.push_back(csv.Where(other_face_line) + std::to_string(other_faces) +
                             " rows of faces other than face_id 0 skipped");
  SetFrameRateFromTimes(track, csv);
  return FinishTrack(track, csv);
}

Status ReadPyFeat(CsvText& csv, const LandmarkReadOptions&, PointTrack& track) {
  IbugColumns cols;
  FBA_RETURN_IF_ERROR(FindIbugColumns(csv, "xy", "py-feat landmarks x_0..x_67, y_0..y_67", cols));
  track.dimensions = 2;
  track.format = "py-feat CSV, 2-D landmarks x/y (pixels)";
  const int frame_col = csv.Column("frame"), score_col = csv.Column("FaceScore"), neutral_col = csv.Column("neutral");
  if (neutral_col >= 0) {
    track.neutral_evidence_threshold = kPyFeatNeutralProbability;
    track.neutral_evidence_name = "py-feat's neutral probability (above 0.5)";
  }
  AddStandIns(track);
  std::vector<std::string_view> fields;
  int64_t line = 0, duplicates = 0, duplicate_line = 0;
  std::map<int64_t, size_t> by_number;
  for (;;) {
    FBA_ASSIGN_OR_RETURN(const bool more, csv.NextRow(fields, line));
    if (!more) break;
    FBA_ASSIGN_OR_RETURN(PointFrame frame, StartFrame(csv, fields, line, frame_col, track));
    if (AllLandmarksMissing(cols, fields)) {
      frame.valid = false;
      ++track.invalid_rows;
    } else {
      FBA_RETURN_IF_ERROR(ReadIbug(csv, cols, fields, line, frame.points));
      if (score_col >= 0) {
        double s = 0;
        FBA_RETURN_IF_ERROR(csv.Number(fields, score_col, line, s));
        frame.confidence = std::clamp(s, 0.0, 1.0);
      }
      if (neutral_col >= 0) {
        double n = 0;
        FBA_RETURN_IF_ERROR(csv.Number(fields, neutral_col, line, n));
        frame.neutral_score = std::clamp(n, 0.0, 1.0);
      }
    }
    // py-feat writes one row per detected face; a frame keeps its most confident face.
    if (const auto it = by_number.find(frame.frame_number); frame_col >= 0 && it != by_number.end()) {
      if (duplicates++ == 0) duplicate_line = line;
      PointFrame& kept = track.frames[it->second];
      if (frame.valid && (!kept.valid || frame.confidence.value_or(0) > kept.confidence.value_or(0))) {
        if (!kept.valid) --track.invalid_rows;
        kept = std::move(frame);
      }
      continue;
    }
    by_number[frame.frame_number] = track.frames.size();
    track.frames.push_back(std::move(frame));
  }
  if (duplicates > 0)
    track.warnings.push_back(csv.Where(duplicate_line) + std::to_string(duplicates) +
                             " rows repeat a frame number (several faces); each frame keeps its most confident face");
  return FinishTrack(track, csv);
}

Status ReadPoints(CsvText& csv, const LandmarkReadOptions& options, PointTrack& track) {
  int frame_col = -1, point_col = -1;
  FBA_RETURN_IF_ERROR(csv.Require("frame", "the frame number", frame_col));
  FBA_RETURN_IF_ERROR(csv.Require("point", "the MPEG-4 feature point G.I", point_col));
  const bool pixels = options.use_2d && csv.Has("px");
  int x_col = -1, y_col = -1, z_col = -1;
  if (pixels) {
    FBA_RETURN_IF_ERROR(csv.Require("px", "image x in pixels", x_col));
    FBA_RETURN_IF_ERROR(csv.Require("py", "image y in pixels", y_col));
  } else {
    FBA_RETURN_IF_ERROR(csv.Require("x", "the point's x", x_col));
    FBA_RETURN_IF_ERROR(csv.Require("y", "the point's y", y_col));
    if (!options.use_2d) z_col = csv.Column("z");
  }
  const int time_col = csv.Column("time"), conf_col = csv.Column("confidence");
  track.dimensions = z_col >= 0 ? 3 : 2;
  track.format = z_col >= 0 ? "feature-point CSV, 3-D (x, y, z; y up)"
                            : pixels ? "feature-point CSV, 2-D image pixels (px, py; y down)"
                                     : "feature-point CSV, 2-D (x, y)";
  std::vector<std::string_view> fields;
  int64_t line = 0;
  std::map<int64_t, int64_t> seen;  // frame number -> line of its first row
  for (;;) {
    FBA_ASSIGN_OR_RETURN(const bool more, csv.NextRow(fields, line));
    if (!more) break;
    int64_t number = 0;
    FBA_RETURN_IF_ERROR(csv.Integer(fields, frame_col, line, number));
    if (track.frames.empty() || track.frames.back().frame_number != number) {
      if (const auto it = seen.find(number); it != seen.end())
        return csv.Error(line, "expected the rows of frame " + std::to_string(number) + " together, found it again after " +
                                   "other frames (first at line " + std::to_string(it->second) + ")");
      seen[number] = line;
      PointFrame frame;
      frame.frame_number = number;
      frame.line = line;
      track.frames.push_back(std::move(frame));
    }
    PointFrame& frame = track.frames.back();
    const std::string_view point_text = fields[static_cast<size_t>(point_col)];
    const auto id = ParseFeaturePoint(point_text);
    if (!id.ok())
      return csv.Error(line, "column 'point': expected an MPEG-4 feature point G.I (2.1 .. 11.6), found " +
                                 Quote(point_text));
    if (frame.points.get(*id))
      return csv.Error(line, "point " + FeaturePointName(*id) + " appears twice in frame " + std::to_string(number));
    Vec3 p;
    FBA_RETURN_IF_ERROR(csv.Coordinate(fields, x_col, line, p.x));
    FBA_RETURN_IF_ERROR(csv.Coordinate(fields, y_col, line, p.y));
    if (z_col >= 0) FBA_RETURN_IF_ERROR(csv.Coordinate(fields, z_col, line, p.z));
    frame.points.set(*id, p);
    if (time_col >= 0) {
      double t = 0;
      FBA_RETURN_IF_ERROR(csv.Number(fields, time_col, line, t));
      if (frame.time && *frame.time != t)
        return csv.Error(line, "column 'time': expected " + std::to_string(*frame.time) + " as on the frame's other rows, found " +
                                   Quote(fields[static_cast<size_t>(time_col)]));
      frame.time = t;
    }
    if (conf_col >= 0) {
      double c = 0;
      FBA_RETURN_IF_ERROR(csv.Number(fields, conf_col, line, c));
      if (c < 0 || c > 1)
        return csv.Error(line, "column 'confidence': expected a number in 0..1, found " + Quote(fields[static_cast<size_t>(conf_col)]));
      frame.confidence = frame.confidence ? std::min(*frame.confidence, c) : c;
    }
  }
  if (time_col >= 0) SetFrameRateFromTimes(track, csv);
  return FinishTrack(track, csv);
}

LandmarkFormat Detect(const CsvText& csv) {
  if (csv.Has("point") && csv.Has("frame")) return LandmarkFormat::kPoints;
  if (csv.Has("success") && (csv.Has("x_0") || csv.Has("X_0"))) return LandmarkFormat::kOpenFace;
  if (csv.Has("x_0") && (csv.Has("FaceScore") || csv.Has("FaceRectX"))) return LandmarkFormat::kPyFeat;
  return LandmarkFormat::kAuto;
}

void AppendNumber(std::string& out, double v) {
  std::array<char, 32> buf{};
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), v).ptr;
  out.append(buf.data(), end);
}

}  // namespace

std::string_view LandmarkFormatName(LandmarkFormat format) {
  switch (format) {
    case LandmarkFormat::kAuto: return "auto";
    case LandmarkFormat::kOpenFace: return "openface";
    case LandmarkFormat::kPyFeat: return "py-feat";
    case LandmarkFormat::kPoints: return "points";
  }
  return "auto";
}

std::optional<LandmarkFormat> LandmarkFormatByName(std::string_view name) {
  for (LandmarkFormat f : {LandmarkFormat::kAuto, LandmarkFormat::kOpenFace, LandmarkFormat::kPyFeat, LandmarkFormat::kPoints})
    if (LandmarkFormatName(f) == name) return f;
  return std::nullopt;
}

Result<PointTrack> ReadLandmarkText(std::string_view text, const LandmarkReadOptions& options) {
  CsvText csv(text, options.source_name);
  FBA_RETURN_IF_ERROR(csv.ReadHeader());
  LandmarkFormat format = options.format;
  if (format == LandmarkFormat::kAuto) format = Detect(csv);
  PointTrack track;
  track.source = options.source_name;
  switch (format) {
    case LandmarkFormat::kOpenFace: FBA_RETURN_IF_ERROR(ReadOpenFace(csv, options, track)); break;
    case LandmarkFormat::kPyFeat: FBA_RETURN_IF_ERROR(ReadPyFeat(csv, options, track)); break;
    case LandmarkFormat::kPoints: FBA_RETURN_IF_ERROR(ReadPoints(csv, options, track)); break;
    case LandmarkFormat::kAuto:
      return csv.Error(csv.header_line(),
                       "expected the header of an OpenFace CSV (success, x_0 ...), a py-feat CSV (FaceScore, x_0 ...) "
                       "or a feature-point CSV (frame, point, x, y), found " +
                           std::to_string(csv.columns()) + " columns starting " +
                           Quote(csv.columns() > 0 ? csv.name(0) : std::string_view()));
  }
  return track;
}

Result<PointTrack> ReadLandmarkFile(const std::string& path, LandmarkReadOptions options) {
  FBA_ASSIGN_OR_RETURN(const std::string text, ReadWholeFile(path));
  options.source_name = path == "-" ? "<stdin>" : path;
  return ReadLandmarkText(text, options);
}

PointCsvWriter::PointCsvWriter(bool with_time, bool three_d, bool with_pixels, bool with_confidence)
    : with_time_(with_time), three_d_(three_d), with_pixels_(with_pixels), with_confidence_(with_confidence) {
  text_ = "frame";
  if (with_time_) text_ += ",time";
  text_ += ",point,x,y";
  if (three_d_) text_ += ",z";
  if (with_pixels_) text_ += ",px,py";
  if (with_confidence_) text_ += ",confidence";
  text_ += '\n';
}

void PointCsvWriter::Add(const PointCsvFrame& frame) {
  for (const FeaturePointId id : AllFeaturePoints()) {
    const auto p = frame.points.get(id);
    if (!p) continue;
    text_ += std::to_string(frame.frame_number);
    if (with_time_) {
      text_ += ',';
      AppendNumber(text_, frame.time.value_or(0));
    }
    text_ += ',' + FeaturePointName(id) + ',';
    AppendNumber(text_, p->x);
    text_ += ',';
    AppendNumber(text_, p->y);
    if (three_d_) {
      text_ += ',';
      AppendNumber(text_, p->z);
    }
    if (with_pixels_) {
      const auto q = frame.pixels ? frame.pixels->get(id) : std::nullopt;
      text_ += ',';
      AppendNumber(text_, q ? q->x : 0);
      text_ += ',';
      AppendNumber(text_, q ? q->y : 0);
    }
    if (with_confidence_) {
      text_ += ',';
      AppendNumber(text_, frame.confidence.value_or(1));
    }
    text_ += '\n';
  }
}

}  // namespace fba::analysis
