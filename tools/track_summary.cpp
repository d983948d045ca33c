#include "tools/track_summary.h"

#include <array>
#include <charconv>
#include <cstdio>
#include <iostream>
#include <ostream>
#include <string>

#include "fba/fap_table.h"

namespace fba::cli {
namespace {

int32_t SummaryValue(const FapFrame& frame, int fap) {
  if (fap == 1) return frame.viseme.select1;
  if (fap == 2) return frame.expression.select1;
  return frame.value(fap);
}

std::string Padded(std::string text, size_t width, bool right_align) {
  if (text.size() >= width) return text;
  const std::string pad(width - text.size(), ' ');
  return right_align ? pad + text : text + pad;
}

}  // namespace

std::string FormatNumber(double value) {
  std::array<char, 32> buf{};
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), value).ptr;
  return std::string(buf.data(), end);
}

TrackSummary SummarizeTrack(const FapTrack& track) {
  TrackSummary s;
  s.frames = track.frames.size();
  s.fps = track.fps;
  s.duration_s = track.duration();
  const FrameSequenceStats sequence = SummarizeFrameSequence(track.frames);
  s.first_frame_number = sequence.first_frame_number;
  s.last_frame_number = sequence.last_frame_number;
  s.frame_number_step = sequence.frame_number_step;
  s.distinct_masks = sequence.distinct_masks;
  s.mask_changes = sequence.mask_changes;

  std::array<FapStats, kNumFaps> stats{};
  for (const FapFrame& frame : track.frames) {
    for (int fap = 1; fap <= kNumFaps; ++fap) {
      if (!frame.has(fap)) continue;
      FapStats& st = stats[static_cast<size_t>(fap - 1)];
      const int32_t v = SummaryValue(frame, fap);
      if (st.frames == 0 || v < st.min) st.min = v;
      if (st.frames == 0 || v > st.max) st.max = v;
      st.fap = fap;
      ++st.frames;
    }
  }
  // Numbers that rise with gaps (a stream's frame slots written with `fba decode --keep-gaps`)
  // time the frames: the track lasts from its first number to one frame past its last. Numbers
  // stepping by exactly 1000/fps are a millisecond clock (SEMAINE's messages), one frame a step.
  bool rising = true;
  for (size_t i = 1; i < track.frames.size(); ++i) rising &= track.frames[i].frame_number > track.frames[i - 1].frame_number;
  const bool milliseconds = s.frame_number_step && track.fps > 0 && *s.frame_number_step > 1 &&
                            static_cast<double>(*s.frame_number_step) == 1000.0 / track.fps;
  const int64_t span = s.last_frame_number - s.first_frame_number + 1;
  if (!track.frames.empty() && rising && !milliseconds && span > static_cast<int64_t>(s.frames) && track.fps > 0) {
    s.missing_frames = span - static_cast<int64_t>(s.frames);
    s.duration_s = static_cast<double>(span) / track.fps;
  }
  for (const FapStats& st : stats) {
    if (st.frames > 0) s.active.push_back(st);
  }
  return s;
}

void PrintTrackSummary(std::ostream& out, const FapTrack& track, const TrackSummary& s, const TrackOrigin& origin) {
  auto row = [&](const char* label, const std::string& value) {
    out << Padded(label, 12, false) << value << '\n';
  };
  row("file", origin.source);
  row("format", origin.format);
  row("name", track.name.empty() ? "(none)" : track.name);
  row("fps", FormatNumber(s.fps));
  std::string frames = std::to_string(s.frames);
  if (s.frames > 0) {
    frames += " (numbered " + std::to_string(s.first_frame_number) + ".." + std::to_string(s.last_frame_number);
    if (s.frame_number_step && *s.frame_number_step != 1) frames += ", step " + std::to_string(*s.frame_number_step);
    frames += ")";
  }
  if (origin.declared_frames >= 0 && origin.declared_frames != static_cast<int64_t>(s.frames)) {
    frames += "; header declares " + std::to_string(origin.declared_frames);
  }
  row("frames", frames);
  char duration[48];
  std::snprintf(duration, sizeof duration, "%.3f s", s.duration_s);
  row("duration", s.missing_frames == 0 ? std::string(duration)
                                        : std::string(duration) + " (from the frame numbers; " +
                                              std::to_string(s.missing_frames) + " numbers skipped)");
  row("masks", std::to_string(s.distinct_masks) + " distinct, " + std::to_string(s.mask_changes) +
                   (s.mask_changes == 1 ? " change" : " changes"));
  row("active FAPs", std::to_string(s.active.size()));
  if (s.active.empty()) return;
  out << "    FAP  name                     unit   frames      min      max\n";
  for (const FapStats& st : s.active) {
    const FapInfo& info = Fap(st.fap);
    const std::string unit = st.fap <= 2 ? std::string("sel1") : std::string(FapUnitName(info.unit));
    out << Padded(std::to_string(st.fap), 7, true) << "  " << Padded(std::string(info.name), 24, false) << " "
        << Padded(unit, 5, false) << Padded(std::to_string(st.frames), 8, true)
        << Padded(std::to_string(st.min), 9, true) << Padded(std::to_string(st.max), 9, true) << '\n';
  }
}

void PrintWarnings(std::ostream& err, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) err << "fba: warning: " << w << '\n';
}

void PrintWarnings(const std::vector<std::string>& warnings) { PrintWarnings(std::cerr, warnings); }

}  // namespace fba::cli
