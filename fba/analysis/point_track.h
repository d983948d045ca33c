// A feature-point track: the MPEG-4 feature points of a face, frame by frame, as a landmark
// tracker (OpenFace, py-feat), the rasterizer (`fba render --points-out`) or a user's own tool
// produced them. This is what the analysis reads (landmark_csv.h) and turns into FAPs
// (analyze.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fba/fap_table.h"
#include "fba/fapu.h"

namespace fba::analysis {

struct PointFrame {
  int64_t frame_number = 0;          // as the source numbers it
  int64_t line = 0;                  // where it starts in the source text (for messages)
  std::optional<double> time;        // seconds, when the source gives a timestamp
  std::optional<double> confidence;  // the tracker's own, 0..1, when it gives one
  // False for a row the tracker marked as failed (OpenFace success = 0): no landmarks.
  bool valid = true;
  // How neutral the tracker judged the face, 0..1 (OpenFace: from its AU intensities; py-feat:
  // its "neutral" probability), when the format carries such a judgement.
  std::optional<double> neutral_score;
  FeaturePointSet points;
};

struct PointTrack {
  std::string source = "<input>";  // names the input in messages
  std::string format;              // e.g. "OpenFace 2.x CSV, 3-D landmarks X/Y/Z (mm)"
  int dimensions = 3;              // 3: x, y, z; 2: image-plane x, y (z = 0)
  bool from_68_points = false;     // read from a 68-point layout (ibug68.h)
  // The frame rate the source implies (OpenFace: from its timestamps); 0 when it gives none.
  double fps = 0;
  std::vector<PointFrame> frames;
  // Points that are not tracked but stand in for one (pupils as eye centroids): used for the
  // FAP units only, never to measure a FAP.
  std::vector<FeaturePointId> stand_ins;
  // Score above which a frame's neutral_score counts as evidence of a neutral face.
  std::optional<double> neutral_evidence_threshold;
  std::string neutral_evidence_name;  // what the score is, for messages
  int64_t invalid_rows = 0;           // frames with valid = false
  std::vector<std::string> warnings;  // one line each, naming source:line

  bool is_stand_in(FeaturePointId id) const;
  // The points tracked in every valid frame (stand-ins included), in group/index order.
  std::vector<FeaturePointId> common_points() const;
};

}  // namespace fba::analysis
