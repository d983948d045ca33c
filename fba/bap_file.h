// The ASCII .bap formats (fba-bap.md §7): a tolerant reader of every dialect seen in real files
// (Visage/reference encoder 3.1 and 3.2, VREng 3.1/3.2, Greta 2.1, the EPFL 1999 file) and a
// writer of a canonical dialect or, on request, of the dialect a given player reads.
//
// Units. The reader keeps every value exactly as written and records the unit of the rotations
// in BapTrack::angle_unit: a "# angle unit:" comment before the header, else the caller's
// option, else VREng's convention (version 3.2: 100000 = 180 degrees; every other version:
// 1e-5 rad). The version itself selects nothing else (§7.6 rule 7). The writer converts
// rotations only when the dialect asked for fixes a unit other than the track's (vreng: half
// turns; greta: 1e-5 rad). Translations (181-183) and extension BAPs are never converted: no
// source states their unit.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fba/bap_track.h"
#include "fba/status.h"

namespace fba {

// How a .bap file is spelled. The reader reports the layout it found; the writer takes one, so
// a file read and written with its own layout comes back in its own dialect.
struct BapLayout {
  std::string version = "3.1";  // header version string
  int mask_entries = 186;       // mask tokens per frame: 186, 295 or 296 (BAPs above it cannot be written)
  BapAngleUnit angle_unit = BapAngleUnit::kRadian1e5;
  bool trailing_blank = false;  // each mask entry and value followed by a space (Greta, EPFL 1999)
  bool unit_comment = false;    // a "# angle unit: ..." line before the header
  bool operator==(const BapLayout&) const = default;
};

// A plain description such as "VREng 3.2, 186 mask entries, angles in 100000 = 180 deg".
std::string DescribeBapLayout(const BapLayout& layout);

// The dialects the writer offers (the CLI's --bap-dialect).
enum class BapDialect : uint8_t {
  // The values as they are, in a version that implies the track's unit. A track in 1e-5 rad:
  // 3.1 with 186 entries, which the reference encoder, VREng and Greta all read; or, when an
  // extension BAP is masked, 3.2 with 296 entries (the reference encoder's layout) and a
  // "# angle unit: 1e-5 rad" comment so that 3.2's other convention does not apply. A track in
  // half turns: 3.2 with 186 entries (VREng's own files), or 296 with the unit comment. Never
  // converts; read -> write -> read is the identity.
  kCanonical,
  // Always 3.2 with 296 entries and the unit comment (the track's unit, unconverted): the full
  // layout of the reference encoder, which attaches no unit to the numbers.
  kVisage,
  // VREng's current files: 3.2 with 186 entries, angles in 100000 = 180 deg (a track in 1e-5 rad
  // is converted, rounded: about 1.6e-5 rad of precision is lost). Extension BAPs cannot be
  // written.
  kVreng,
  // Greta's BAPFileWriter: 2.1 with 295 entries, a space after every entry and value, angles in
  // 1e-5 rad (a track in half turns is converted). BAP 296 cannot be written; Greta plays every
  // file at 25 fps.
  kGreta,
};
std::string_view BapDialectName(BapDialect dialect);  // "canonical", "visage", "vreng", "greta"
std::optional<BapDialect> BapDialectByName(std::string_view name);
std::string BapDialectNames();                          // "canonical, visage, vreng, greta"
// The layout a dialect writes for this track.
BapLayout LayoutForDialect(BapDialect dialect, const BapTrack& track);

struct BapReadOptions {
  // Name used in error messages ("file:line: ...").
  std::string source_name = "<input>";
  // The unit of the file's rotations (recorded in the track, values are not converted); unset: a
  // "# angle unit:" comment before the header, else 100000 = 180 deg for version 3.2 and 1e-5
  // rad for every other version.
  std::optional<BapAngleUnit> angle_unit;
};

struct BapReadResult {
  BapTrack track;
  std::vector<std::string> warnings;  // each a one-line message naming file:line
  int64_t declared_frames = 0;        // nframes of the header (a hint: Greta's is the first batch only)
  BapLayout layout;                   // as found: version, largest mask length, unit (= track.angle_unit), trailing blanks
  std::string angle_unit_source;      // why that unit: "version 3.2, VREng's convention", "comment on line 1", "option"
};

Result<BapReadResult> ReadBapText(std::string_view text, const BapReadOptions& options = {});

// Whether a text is .bap rather than .fap, for callers that get no file name: its first mask
// line has more than 69 entries (a .fap mask has 68, Greta's 69). Reads at most two lines.
bool LooksLikeBapText(std::string_view text);
Result<BapReadResult> ReadBapFile(const std::string& path, BapReadOptions options = {});

struct BapWriteOptions {
  BapDialect dialect = BapDialect::kCanonical;
  // Overrides the dialect (e.g. a read file's own layout). Rotations are converted from the
  // track's unit to layout->angle_unit when they differ.
  std::optional<BapLayout> layout;
  // BAPs the layout cannot hold (above its mask length) are an error, or with this set, left out
  // with one warning.
  bool drop_unwritable = false;
};

struct BapWriteResult {
  std::string text;
  std::vector<std::string> warnings;  // what a player of the dialect will do differently
};

// Fails (kOutOfRange) for a BAP the layout cannot hold (unless drop_unwritable) and for a
// rotation that leaves int32 once converted to the layout's unit.
Result<BapWriteResult> WriteBapText(const BapTrack& track, const BapWriteOptions& options = {});

}  // namespace fba
