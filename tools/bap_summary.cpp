#include "tools/bap_summary.h"

#include <array>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "fba/bap_table.h"

namespace fba::cli {
namespace {

std::string Degrees(int bap, int32_t value, BapAngleUnit unit) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", BapDegrees(bap, value, unit));
  return text;
}

std::string_view ShortKind(BapKind kind) {
  switch (kind) {
    case BapKind::kRotation: return "rot";
    case BapKind::kTranslation: return "trans";
    case BapKind::kExtension: return "ext";
  }
  return "?";
}

}  // namespace

BapTrackSummary SummarizeBapTrack(const BapTrack& track) {
  BapTrackSummary s;
  s.frames = track.frames.size();
  s.fps = track.fps;
  s.duration_s = track.duration();
  s.sequence = SummarizeFrameSequence(track.frames);
  if (track.frames.empty()) return s;
  if (track.fps > 0) {
    const int64_t numbered = s.sequence.last_frame_number - s.sequence.first_frame_number + 1;
    s.numbered_duration_s = static_cast<double>(numbered) / track.fps;
  }

  std::array<BapStats, kNumBaps> stats{};
  for (const BapFrame& frame : track.frames) {
    for (int bap = 1; bap <= kNumBaps; ++bap) {
      if (!frame.has(bap)) continue;
      BapStats& st = stats[static_cast<size_t>(bap - 1)];
      const int32_t v = frame.value(bap);
      if (st.frames == 0 || v < st.min) st.min = v;
      if (st.frames == 0 || v > st.max) st.max = v;
      st.bap = bap;
      ++st.frames;
    }
  }
  int last_group = 0;
  for (uint16_t bap : BapCodingOrder()) {
    const BapStats& st = stats[bap - 1u];
    if (st.frames == 0) continue;
    s.active.push_back(st);
    if (Bap(bap).group != last_group) ++s.active_groups;
    last_group = Bap(bap).group;
  }
  return s;
}

void PrintBapTrackSummary(std::ostream& out, const BapTrack& track, const BapTrackSummary& s,
                          const TrackOrigin& origin, const std::string& units) {
  auto row = [&](const std::string& label, const std::string& value) {
    out << label << std::string(label.size() < 12 ? 12 - label.size() : 1, ' ') << value << '\n';
  };
  row("file", origin.source);
  row("format", origin.format);
  row("units", units);
  row("name", track.name.empty() ? "(none)" : track.name);
  row("fps", FormatNumber(s.fps));
  const FrameSequenceStats& seq = s.sequence;
  std::string frames = std::to_string(s.frames);
  if (s.frames > 0) {
    frames += " (numbered " + std::to_string(seq.first_frame_number) + ".." + std::to_string(seq.last_frame_number);
    if (s.frames > 1 && !seq.frame_number_step) frames += ", with gaps";
    else if (seq.frame_number_step && *seq.frame_number_step != 1)
      frames += ", step " + std::to_string(*seq.frame_number_step);
    frames += ")";
  }
  if (origin.declared_frames >= 0 && origin.declared_frames != static_cast<int64_t>(s.frames)) {
    frames += "; header declares " + std::to_string(origin.declared_frames);
  }
  row("frames", frames);
  char duration[96];
  if (s.frames > 1 && !seq.frame_number_step) {
    std::snprintf(duration, sizeof duration, "%.3f s (%.3f s by frame numbers)", s.duration_s, s.numbered_duration_s);
  } else {
    std::snprintf(duration, sizeof duration, "%.3f s", s.duration_s);
  }
  row("duration", duration);
  row("masks", std::to_string(seq.distinct_masks) + " distinct, " + std::to_string(seq.mask_changes) +
                   (seq.mask_changes == 1 ? " change" : " changes") +
                   (seq.empty_frames > 0 ? ", " + std::to_string(seq.empty_frames) + " empty frames" : ""));
  row("active BAPs", std::to_string(s.active.size()) + " in " + std::to_string(s.active_groups) +
                         (s.active_groups == 1 ? " group" : " groups"));
  if (s.active.empty()) return;
  out << "    BAP  name                          kind  frames        min        max    min deg    max deg\n";
  int group = 0;
  for (const BapStats& st : s.active) {
    const BapInfo& info = Bap(st.bap);
    if (info.group != group) {
      group = info.group;
      const BapGroupInfo& g = BapGroup(group);
      int present = 0;
      for (const BapStats& other : s.active) present += Bap(other.bap).group == group;
      out << "  group " << group << ": " << g.label << " (" << present << " of " << g.size() << ")\n";
    }
    const bool rotation = info.kind == BapKind::kRotation;
    std::ostringstream line;
    line << std::right << std::setw(7) << st.bap << "  " << std::left << std::setw(29) << info.name << ' '
         << std::setw(5) << ShortKind(info.kind) << std::right << std::setw(7) << st.frames << std::setw(11) << st.min
         << std::setw(11) << st.max;
    if (rotation)
      line << std::setw(11) << Degrees(st.bap, st.min, track.angle_unit) << std::setw(11)
           << Degrees(st.bap, st.max, track.angle_unit);
    out << line.str() << '\n';
  }
}

}  // namespace fba::cli
