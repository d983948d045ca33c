// Fuzz target: the landmark CSV readers and the analysis behind them. Any bytes must give a
// track or a clean error; a track that was read must analyse (or fail cleanly) with both
// methods, into finite values.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fba/analysis/analyze.h"
#include "fba/analysis/landmark_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fba::render::FaceModel model = fba::render::DefaultFace();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const bool two_d : {false, true}) {
    fba::analysis::LandmarkReadOptions read;
    read.use_2d = two_d;
    const auto track = fba::analysis::ReadLandmarkText(text, read);
    if (!track.ok()) {
      const std::string& m = track.status().message();
      if (m.empty() || m.find('\n') != std::string::npos) std::abort();  // one line, saying something
      continue;
    }
    if (track->frames.size() > 400) continue;  // keep each input fast; the readers were exercised
    for (const auto method : {fba::analysis::Method::kFit, fba::analysis::Method::kTable2}) {
      fba::analysis::AnalysisOptions options;
      options.method = method;
      options.model = &model;
      const auto result = fba::analysis::AnalyzeTrack(*track, options);
      if (!result.ok()) {
        if (result.status().message().empty()) std::abort();
        continue;
      }
      if (result->track.frames.size() != track->frames.size()) std::abort();
      for (const auto& values : result->values)
        for (double v : values)
          if (!std::isfinite(v)) std::abort();
    }
    // A neutral averaged over the track's first frames (as numbered): a track or a clean error.
    if (!track->frames.empty()) {
      fba::analysis::AnalysisOptions options;
      options.model = &model;
      options.neutral_frame = track->frames.front().frame_number;
      options.neutral_last_frame = track->frames[std::min<size_t>(track->frames.size(), 3) - 1].frame_number;
      const auto result = fba::analysis::AnalyzeTrack(*track, options);
      if (!result.ok()) {
        const std::string& m = result.status().message();
        if (m.empty() || m.find('\n') != std::string::npos) std::abort();
      } else {
        if (result->neutral.measured_frames < 1) std::abort();
        for (const auto& values : result->values)
          for (double v : values)
            if (!std::isfinite(v)) std::abort();
      }
    }
  }
  return 0;
}
