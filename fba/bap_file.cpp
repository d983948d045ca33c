// .bap text reader and writer (fba-bap.md §7.6). The reader follows the rules of §7.6: lines
// with any line end, '#' comments anywhere, a header whose frame count is only a hint, then
// mask/value line pairs whose mask length may be 186, 295 or 296 (others with a warning), values
// in BAP-number order. Every failure is one line "file:line: expected ..., found ...". The line
// and token machinery is the .fap reader's (fba/text_lines.h).
//
// Memory is bounded by the text: a frame needs a mask line of at least kMinMaskEntries entries,
// so the frames take at most about 3.6 bytes per byte of input (twice that while the vector
// grows), whatever the header claims.
#include "fba/bap_file.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fba/fap_table.h"
#include "fba/file_io.h"
#include "fba/text_lines.h"

namespace fba {
namespace {

using text::Quote;
using text::Tokens;

// Mask lengths of the known dialects (§7.1). Shorter masks than kMinMaskEntries are refused: no
// BAP layout is that short (the oldest, "version 3.0" of the EPFL 1999 comments, had 169 BAPs),
// a 68/69-entry mask is a .fap file, and a short mask would let a tiny text fill a 1.2 kB frame.
constexpr int kVrengMaskEntries = 186;
constexpr int kGretaMaskEntries = 295;
constexpr int kFullMaskEntries = kNumBaps;
constexpr int kMinMaskEntries = 169;
constexpr size_t kMinBytesPerFrame = 2 * kMinMaskEntries + 2;
// VREng copies the header line, with its line end turned into a space, into an 80-byte buffer.
constexpr size_t kMaxHeaderLength = 78;
// VREng keeps the frame count and each frame number in 16 bits.
constexpr int64_t kVrengMaxFrame = 65535;
constexpr std::string_view kUnitCommentKey = "angle unit:";

bool VersionIs(std::string_view version, double value) {
  double number = 0;
  return text::ParseDouble(version, number) && std::fabs(number - value) < 0.005;
}

// The unit a version implies when nothing else says: VREng reads 3.2 files as 100000 = 180 deg,
// and every 3.2 file seen (VREng's, the EPFL 1999 file) is written that way (§7.3).
BapAngleUnit DefaultUnitOfVersion(std::string_view version) {
  return VersionIs(version, 3.2) ? BapAngleUnit::kHalfTurn1e5 : BapAngleUnit::kRadian1e5;
}

// The value of a comment line "# angle unit: ..." (case-insensitive key), or nullopt.
std::optional<std::string_view> UnitCommentValue(std::string_view comment) {
  comment.remove_prefix(1);  // '#'
  comment = text::Trim(comment);
  if (comment.size() < kUnitCommentKey.size()) return std::nullopt;
  for (size_t i = 0; i < kUnitCommentKey.size(); ++i) {
    const char c = comment[i];
    const char lower = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    if (lower != kUnitCommentKey[i]) return std::nullopt;
  }
  return text::Trim(comment.substr(kUnitCommentKey.size()));
}

class BapParser {
 public:
  BapParser(std::string_view text, const BapReadOptions& options)
      : text_(text), options_(options), diagnostics_(options.source_name, result_.warnings) {}

  Result<BapReadResult> Run() {
    if (text_.substr(0, text::kUtf8Bom.size()) == text::kUtf8Bom) text_.remove_prefix(text::kUtf8Bom.size());
    text::Lines lines(text_);
    text::TextLine first;
    bool have_header = false;
    while (lines.NextWithComments(first)) {
      if (!first.comment) {
        have_header = true;
        break;
      }
      ReadUnitComment(first);
    }
    if (!have_header) {
      return diagnostics_.Error(std::max<int64_t>(lines.physical_lines(), 1),
                                "expected a header 'version name fps nframes', found end of file");
    }
    if (text::LooksLikeMaskLine(first.text)) {
      return diagnostics_.Error(first.number,
                                "expected a header 'version name fps nframes', found a mask line "
                                "(a .bap file starts with its header)");
    }
    FBA_RETURN_IF_ERROR(ParseHeader(first.text, first.number));
    ChooseUnit();
    result_.track.frames.reserve(static_cast<size_t>(
        std::min<int64_t>(result_.declared_frames, static_cast<int64_t>(text_.size() / kMinBytesPerFrame) + 1)));

    std::string_view line;
    int64_t number = 0;
    while (lines.Next(line, number)) {
      BapFrame frame;
      const int64_t mask_line = number;
      if (result_.track.frames.empty()) result_.layout.trailing_blank = lines.last_had_trailing_blank();
      FBA_RETURN_IF_ERROR(ParseMask(line, number, frame.mask));
      if (!lines.Next(line, number)) {
        return diagnostics_.Error(mask_line, "expected a value line after this mask line, found end of file");
      }
      FBA_RETURN_IF_ERROR(ParseValues(line, number, mask_line, frame));
      result_.track.frames.push_back(frame);
    }
    return Finish();
  }

 private:
  void ReadUnitComment(const text::TextLine& line) {
    const std::optional<std::string_view> value = UnitCommentValue(line.text);
    if (!value) return;
    const std::optional<BapAngleUnit> unit = BapAngleUnitByName(*value);
    if (!unit) {
      diagnostics_.Warn(line.number, "unknown angle unit " + Quote(*value) +
                                         " (known: '1e-5 rad', '100000 = 180 deg'); comment ignored");
      return;
    }
    if (comment_unit_) {
      if (*comment_unit_ != *unit) {
        diagnostics_.Warn(line.number, "a second angle unit comment disagrees with the one on line " +
                                           std::to_string(comment_line_) + "; keeping the first");
      }
      return;
    }
    comment_unit_ = unit;
    comment_line_ = line.number;
  }

  Status ParseHeader(std::string_view line, int64_t number) {
    text::TextHeader header;
    FBA_RETURN_IF_ERROR(text::ParseTextHeader(line, number, diagnostics_, header));
    const std::string_view v = header.version;
    const bool known = VersionIs(v, 3.1) || VersionIs(v, 3.2) || VersionIs(v, 2.1);
    if (!known) {
      diagnostics_.Warn(number, "unknown .bap version " + Quote(header.version) +
                                    " (known: 3.1, 3.2, 2.1); mask lengths are taken from each mask line");
    }
    result_.layout.version = std::string(header.version);
    result_.layout.mask_entries = VersionIs(header.version, 2.1) ? kGretaMaskEntries : kVrengMaskEntries;
    result_.track.name = std::string(header.name);
    result_.track.fps = header.fps;
    result_.declared_frames = header.declared_frames;
    header_line_ = number;
    return Status::Ok();
  }

  void ChooseUnit() {
    BapLayout& layout = result_.layout;
    layout.unit_comment = comment_unit_.has_value();
    if (options_.angle_unit) {
      layout.angle_unit = *options_.angle_unit;
      result_.angle_unit_source = "option";
    } else if (comment_unit_) {
      layout.angle_unit = *comment_unit_;
      result_.angle_unit_source = "comment on line " + std::to_string(comment_line_);
    } else {
      layout.angle_unit = DefaultUnitOfVersion(layout.version);
      result_.angle_unit_source = "version " + layout.version +
                                  (layout.angle_unit == BapAngleUnit::kHalfTurn1e5 ? ", VREng's convention" : "");
    }
    result_.track.angle_unit = layout.angle_unit;
  }

  Status ParseMask(std::string_view line, int64_t number, BapMask& mask) {
    Tokens tokens(line);
    std::string_view token;
    int64_t entries = 0;
    while (tokens.Next(token)) {
      ++entries;
      if (entries > kFullMaskEntries) break;
      if (!text::IsMaskEntry(token)) {
        return diagnostics_.Error(number, "expected mask entry " + std::to_string(entries) + " to be 0 or 1, found " +
                                              Quote(token));
      }
      if (token == "1") mask.set(static_cast<size_t>(entries - 1));
    }
    if (entries > kFullMaskEntries) entries += tokens.CountRemaining();
    if (entries < kMinMaskEntries || entries > kFullMaskEntries) {
      const bool fap_like = entries == kNumFaps || entries == kNumFaps + 1;
      return diagnostics_.Error(number, "expected a mask line of 186, 295 or 296 entries (0 or 1), found " +
                                            std::to_string(entries) + (entries == 1 ? " entry" : " entries") +
                                            (fap_like ? " (a .fap mask line?)" : ""));
    }
    const int n = static_cast<int>(entries);
    if (n != kVrengMaskEntries && n != kGretaMaskEntries && n != kFullMaskEntries) {
      diagnostics_.WarnOnce(warned_unusual_length_, number,
                            std::to_string(n) + "-entry mask line (known: 186, 295, 296); entry k is taken as BAP k");
    }
    if (!result_.track.frames.empty() && n != previous_entries_) {
      diagnostics_.WarnOnce(warned_length_change_, number,
                            "mask lines change from " + std::to_string(previous_entries_) + " to " +
                                std::to_string(n) + " entries");
    }
    if (result_.track.frames.empty() || n > result_.layout.mask_entries) result_.layout.mask_entries = n;
    previous_entries_ = n;
    return Status::Ok();
  }

  // One BAP value: an integer within int32, kept as written.
  Status ParseValue(std::string_view token, int64_t number, int bap, int32_t& out) {
    const auto what = [&] { return "BAP " + std::to_string(bap) + " (" + std::string(Bap(bap).name) + ")"; };
    int64_t value = 0;
    bool out_of_range = false;
    if (!text::ParseInt64(token, value, out_of_range)) {
      double real = 0;
      const bool is_real = text::ParseDouble(token, real);
      return diagnostics_.Error(number, "expected an integer for " + what() + ", found " + Quote(token) +
                                            (is_real ? " (.bap values are integers)" : ""));
    }
    if (out_of_range || value < std::numeric_limits<int32_t>::min() || value > std::numeric_limits<int32_t>::max()) {
      return diagnostics_.Error(number, "expected " + what() + " within int32, found " + Quote(token));
    }
    out = static_cast<int32_t>(value);
    return Status::Ok();
  }

  Status ParseValues(std::string_view line, int64_t number, int64_t mask_line, BapFrame& frame) {
    Tokens tokens(line);
    std::string_view token;
    tokens.Next(token);  // a meaningful line has at least one token
    bool out_of_range = false;
    if (!text::ParseInt64(token, frame.frame_number, out_of_range) || out_of_range) {
      return diagnostics_.Error(number, "expected an integer frame number at the start of the value line, found " +
                                            Quote(token));
    }
    const auto expected = static_cast<int64_t>(frame.mask.count());
    const int64_t found = tokens.CountRemaining();
    if (found != expected) {
      return diagnostics_.Error(number, text::ValueCountMismatch(expected, frame.frame_number, mask_line, found));
    }
    for (int bap = 1; bap <= kNumBaps; ++bap) {
      if (!frame.has(bap)) continue;
      tokens.Next(token);
      FBA_RETURN_IF_ERROR(ParseValue(token, number, bap, frame.values[static_cast<size_t>(bap - 1)]));
    }
    if (!result_.track.frames.empty() && frame.frame_number <= result_.track.frames.back().frame_number) {
      diagnostics_.WarnOnce(warned_order_, number,
                            "frame number " + std::to_string(frame.frame_number) + " does not follow " +
                                std::to_string(result_.track.frames.back().frame_number) +
                                "; frames are kept in file order");
    }
    return Status::Ok();
  }

  Result<BapReadResult> Finish() {
    const auto present = static_cast<int64_t>(result_.track.frames.size());
    if (present == 0 && result_.declared_frames > 0) {
      return diagnostics_.Error(header_line_, "header declares " + std::to_string(result_.declared_frames) +
                                                  " frames; expected mask and value lines, found end of file");
    }
    if (present != result_.declared_frames) {
      diagnostics_.Warn(header_line_, text::DeclaredFramesMismatch(result_.declared_frames, present));
    }
    return std::move(result_);
  }

  std::string_view text_;
  const BapReadOptions& options_;
  BapReadResult result_;
  text::Diagnostics diagnostics_;
  int64_t header_line_ = 1;
  std::optional<BapAngleUnit> comment_unit_;
  int64_t comment_line_ = 0;
  int previous_entries_ = 0;
  bool warned_unusual_length_ = false;
  bool warned_length_change_ = false;
  bool warned_order_ = false;
};

// --- writer --------------------------------------------------------------------------------

bool IsGretaLayout(const BapLayout& layout) { return VersionIs(layout.version, 2.1); }
bool IsVrengReadable(const BapLayout& layout) { return layout.mask_entries == kVrengMaskEntries; }

Status CheckLayout(const BapLayout& layout) {
  double number = 0;
  bool one_token = !layout.version.empty();
  for (char c : layout.version) one_token = one_token && !text::IsBlank(c) && c != '\n' && c != '#';
  if (!one_token || !text::ParseDouble(layout.version, number)) {
    return InvalidArgument(".bap layout: the version must be one number such as 3.1, got " + Quote(layout.version));
  }
  if (layout.mask_entries < kMinMaskEntries || layout.mask_entries > kFullMaskEntries) {
    return InvalidArgument(".bap layout: mask length " + std::to_string(layout.mask_entries) + " is outside " +
                           std::to_string(kMinMaskEntries) + ".." + std::to_string(kFullMaskEntries));
  }
  return Status::Ok();
}

// The header name as every player reads it: one token (VREng and Greta split the header on
// blanks; VREng takes the 4th token as the frame count), short enough that the whole header
// fits VREng's buffer, never empty.
std::string HeaderName(const std::string& name, size_t max_length) {
  std::string out;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    out += (u <= 0x20 || u == 0x7F) ? '_' : c;
  }
  if (out.size() > max_length) out.resize(max_length);
  if (out.empty()) out = "fba";
  return out;
}

}  // namespace

std::string DescribeBapLayout(const BapLayout& layout) {
  const int n = layout.mask_entries;
  std::string family = "version " + layout.version;
  if (VersionIs(layout.version, 2.1) && n == kGretaMaskEntries) family = "Greta 2.1";
  if (VersionIs(layout.version, 3.2) && n == kVrengMaskEntries) family = "VREng 3.2";
  if (VersionIs(layout.version, 3.1) && n == kVrengMaskEntries) family = "Visage/VREng 3.1";
  if (VersionIs(layout.version, 3.2) && n == kFullMaskEntries) family = "Visage 3.2";
  std::string out = family + ", " + std::to_string(n) + " mask entries, angles in " +
                    std::string(BapAngleUnitName(layout.angle_unit));
  if (layout.trailing_blank) out += ", trailing blanks";
  if (layout.unit_comment) out += ", unit comment";
  return out;
}

std::string_view BapDialectName(BapDialect dialect) {
  switch (dialect) {
    case BapDialect::kCanonical: return "canonical";
    case BapDialect::kVisage: return "visage";
    case BapDialect::kVreng: return "vreng";
    case BapDialect::kGreta: return "greta";
  }
  return "?";
}

std::optional<BapDialect> BapDialectByName(std::string_view name) {
  for (BapDialect d : {BapDialect::kCanonical, BapDialect::kVisage, BapDialect::kVreng, BapDialect::kGreta})
    if (BapDialectName(d) == name) return d;
  return std::nullopt;
}

std::string BapDialectNames() { return "canonical, visage, vreng, greta"; }

BapLayout LayoutForDialect(BapDialect dialect, const BapTrack& track) {
  switch (dialect) {
    case BapDialect::kCanonical: {
      bool extension = false;
      for (const BapFrame& f : track.frames)
        for (int bap = kNumStandardBaps + 1; bap <= kNumBaps && !extension; ++bap) extension = f.has(bap);
      if (extension) return {"3.2", kFullMaskEntries, track.angle_unit, false, true};
      if (track.angle_unit == BapAngleUnit::kHalfTurn1e5)
        return {"3.2", kVrengMaskEntries, BapAngleUnit::kHalfTurn1e5, false, false};
      return {"3.1", kVrengMaskEntries, BapAngleUnit::kRadian1e5, false, false};
    }
    case BapDialect::kVisage: return {"3.2", kFullMaskEntries, track.angle_unit, false, true};
    case BapDialect::kVreng: return {"3.2", kVrengMaskEntries, BapAngleUnit::kHalfTurn1e5, false, false};
    case BapDialect::kGreta: return {"2.1", kGretaMaskEntries, BapAngleUnit::kRadian1e5, true, false};
  }
  return {};
}

Result<BapReadResult> ReadBapText(std::string_view text, const BapReadOptions& options) {
  return BapParser(text, options).Run();
}

bool LooksLikeBapText(std::string_view text) {
  constexpr int64_t kLongestFapMask = kNumFaps + 1;
  const auto is_long_mask = [&](std::string_view line) {
    Tokens tokens(line);
    std::string_view token;
    int64_t n = 0;
    while (tokens.Next(token) && n <= kLongestFapMask) {
      if (!text::IsMaskEntry(token)) return false;
      ++n;
    }
    return n > kLongestFapMask;
  };
  text::Lines lines(text);
  std::string_view line;
  int64_t number = 0;
  if (!lines.Next(line, number)) return false;
  if (text::LooksLikeMaskLine(line)) return is_long_mask(line);  // no header (a headerless .fap message?)
  return lines.Next(line, number) && is_long_mask(line);
}

Result<BapReadResult> ReadBapFile(const std::string& path, BapReadOptions options) {
  FBA_ASSIGN_OR_RETURN(std::string text, ReadWholeFile(path));
  options.source_name = path;
  return ReadBapText(text, options);
}

Result<BapWriteResult> WriteBapText(const BapTrack& track, const BapWriteOptions& options) {
  const BapLayout layout = options.layout ? *options.layout : LayoutForDialect(options.dialect, track);
  FBA_RETURN_IF_ERROR(CheckLayout(layout));
  const std::string what = options.layout ? std::string("this .bap layout") :
                                            "the " + std::string(BapDialectName(options.dialect)) + " dialect";
  BapWriteResult result;
  std::string& out = result.text;

  // Find what cannot be written before writing anything.
  int64_t dropped = 0;
  for (size_t i = 0; i < track.frames.size(); ++i) {
    const BapFrame& frame = track.frames[i];
    for (int bap = layout.mask_entries + 1; bap <= kNumBaps; ++bap) {
      if (!frame.has(bap)) continue;
      if (!options.drop_unwritable) {
        return OutOfRange("frame " + std::to_string(i) + " (number " + std::to_string(frame.frame_number) +
                          "): BAP " + std::to_string(bap) + " (" + std::string(Bap(bap).name) +
                          ") is masked, but " + what + " holds BAPs 1.." + std::to_string(layout.mask_entries) +
                          " only");
      }
      ++dropped;
    }
  }
  if (dropped > 0) {
    result.warnings.push_back(std::to_string(dropped) + " values of BAPs above " +
                              std::to_string(layout.mask_entries) + " left out: " + what + " cannot hold them");
  }
  // The values in the layout's unit, all converted before anything is written.
  std::vector<BapFrame> converted;
  const std::vector<BapFrame>* frames = &track.frames;
  if (layout.angle_unit != track.angle_unit) {
    converted = track.frames;
    for (size_t i = 0; i < converted.size(); ++i) {
      BapFrame& frame = converted[i];
      for (int bap = 1; bap <= layout.mask_entries; ++bap) {
        if (!frame.has(bap)) continue;
        const std::optional<int32_t> v = ConvertBapValue(bap, frame.value(bap), track.angle_unit, layout.angle_unit);
        if (!v) {
          return OutOfRange("frame " + std::to_string(i) + " (number " + std::to_string(frame.frame_number) +
                            "): BAP " + std::to_string(bap) + " (" + std::string(Bap(bap).name) + ") = " +
                            std::to_string(frame.value(bap)) + " in " + std::string(BapAngleUnitName(track.angle_unit)) +
                            " leaves int32 in " + std::string(BapAngleUnitName(layout.angle_unit)));
        }
        frame.values[static_cast<size_t>(bap - 1)] = *v;
      }
    }
    frames = &converted;
  }

  // A unit the version does not imply must be stated, or the file would read back wrong.
  if (layout.unit_comment || layout.angle_unit != DefaultUnitOfVersion(layout.version)) {
    out += "# " + std::string(kUnitCommentKey) + " " + std::string(BapAngleUnitName(layout.angle_unit)) + "\n";
  }
  const std::string fps = text::ShortestDouble(track.fps);
  std::string count;
  text::AppendInt(count, static_cast<int64_t>(track.frames.size()));
  const size_t fixed = layout.version.size() + fps.size() + count.size() + 3;
  const std::string name = HeaderName(track.name, kMaxHeaderLength > fixed + 1 ? kMaxHeaderLength - fixed : 1);
  if (!track.name.empty() && name != track.name) {
    result.warnings.push_back("header name written as " + Quote(name) +
                              " (one token, and a header of at most 78 characters, as VREng and Greta read it)");
  }
  out += layout.version + " " + name + " " + fps + " " + count + "\n";

  if (IsGretaLayout(layout) && track.fps != 25.0) {
    result.warnings.push_back("Greta plays every .bap file at 25 fps; this track is " + fps + " fps");
  } else if (!IsGretaLayout(layout) && track.fps != std::floor(track.fps)) {
    result.warnings.push_back("the frame rate " + fps + " is not an integer: VREng and the reference encoder read " +
                              std::to_string(static_cast<int64_t>(track.fps)) + " fps");
  }
  if (IsVrengReadable(layout)) {
    const bool too_long = static_cast<int64_t>(track.frames.size()) > kVrengMaxFrame + 1;
    const bool big_number = std::any_of(track.frames.begin(), track.frames.end(), [](const BapFrame& f) {
      return f.frame_number < 0 || f.frame_number > kVrengMaxFrame;
    });
    if (too_long || big_number) {
      result.warnings.push_back("VREng keeps the frame count and frame numbers in 16 bits (0..65535); this track "
                                "goes beyond");
    }
  }

  const char* const separator = " ";
  out.reserve(out.size() + track.frames.size() * static_cast<size_t>(2 * layout.mask_entries + 64));
  for (const BapFrame& frame : *frames) {
    for (int bap = 1; bap <= layout.mask_entries; ++bap) {
      if (bap > 1 && !layout.trailing_blank) out += separator;
      out += frame.has(bap) ? '1' : '0';
      if (layout.trailing_blank) out += separator;
    }
    out += '\n';
    text::AppendInt(out, frame.frame_number);
    if (layout.trailing_blank) out += separator;
    for (int bap = 1; bap <= layout.mask_entries; ++bap) {
      if (!frame.has(bap)) continue;
      if (!layout.trailing_blank) out += separator;
      text::AppendInt(out, frame.value(bap));
      if (layout.trailing_blank) out += separator;
    }
    out += '\n';
  }
  return result;
}

}  // namespace fba
