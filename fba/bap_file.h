// The ASCII .bap formats (fba-bap.md §7): a tolerant reader of every dialect seen in real files
// (Visage/reference encoder 3.1 and 3.2, VREng 3.1/3.2, Greta 2.1, the EPFL 1999 file) and a
// writer of a canonical dialect or, on request, of the dialect a given player reads.
//
// Units. A BapTrack holds rotations in 1e-5 rad whatever the file said. Files of version 3.2
// (VREng's and the EPFL 1999 file, every 3.2 file seen) use 100000 = 180 degrees, VREng's own
// convention; the reader converts them (x pi, rounded) unless a "# angle unit:" comment before
// the header or the caller says otherwise. Translations (181-183) and extension BAPs are never
// converted: no source states their unit.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fba/bap_track.h"
#include "fba/status.h"

namespace fba {

// The unit of rotation values in a file.
enum class BapAngleUnit : uint8_t {
  kRadian1e5,    // 1e-5 rad: 314159 = 180 degrees (3.1 and 2.1 files, the bitstream)
  kHalfTurn1e5,  // 100000 = 180 degrees, i.e. pi * 1e-5 rad (VREng's 3.2 files, the EPFL 1999 file)
};
std::string_view BapAngleUnitName(BapAngleUnit unit);  // "1e-5 rad", "100000 = 180 deg"
std::optional<BapAngleUnit> BapAngleUnitByName(std::string_view name);  // also "rad1e5", "halfturn"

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
  // 3.1 with 186 entries in 1e-5 rad, which the reference encoder, VREng and Greta all read; or,
  // when an extension BAP is masked, 3.2 with 296 entries (the reference encoder's layout) and a
  // "# angle unit: 1e-5 rad" comment so that 3.2's other convention does not apply. Read -> write
  // -> read is the identity.
  kCanonical,
  // Always 3.2 with 296 entries and the unit comment: the full layout of the reference encoder.
  kVisage,
  // VREng's current files: 3.2 with 186 entries, angles in 100000 = 180 deg (rounded, so about
  // 1.6e-5 rad of precision is lost). Extension BAPs cannot be written.
  kVreng,
  // Greta's BAPFileWriter: 2.1 with 295 entries, a space after every entry and value. BAP 296
  // cannot be written; Greta plays every file at 25 fps.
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
  // The unit of the file's rotations; unset: a "# angle unit:" comment before the header, else
  // 100000 = 180 deg for version 3.2 and 1e-5 rad for every other version.
  std::optional<BapAngleUnit> angle_unit;
};

struct BapReadResult {
  BapTrack track;
  std::vector<std::string> warnings;  // each a one-line message naming file:line
  int64_t declared_frames = 0;        // nframes of the header (a hint: Greta's is the first batch only)
  BapLayout layout;                   // as found: version, largest mask length, unit, trailing blanks
  std::string angle_unit_source;      // why that unit: "version 3.2, VREng's convention", "comment on line 1", "option"
};

Result<BapReadResult> ReadBapText(std::string_view text, const BapReadOptions& options = {});

// Whether a text is .bap rather than .fap, for callers that get no file name: its first mask
// line has more than 69 entries (a .fap mask has 68, Greta's 69). Reads at most two lines.
bool LooksLikeBapText(std::string_view text);
Result<BapReadResult> ReadBapFile(const std::string& path, BapReadOptions options = {});

struct BapWriteOptions {
  BapDialect dialect = BapDialect::kCanonical;
  std::optional<BapLayout> layout;  // overrides the dialect (e.g. a read file's own layout)
  // BAPs the layout cannot hold (above its mask length) are an error, or with this set, left out
  // with one warning.
  bool drop_unwritable = false;
};

struct BapWriteResult {
  std::string text;
  std::vector<std::string> warnings;  // what a player of the dialect will do differently
};

Result<BapWriteResult> WriteBapText(const BapTrack& track, const BapWriteOptions& options = {});

}  // namespace fba
