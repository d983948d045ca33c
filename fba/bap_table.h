// The one table of the 296 MPEG-4 body animation parameters (186 standard BAPs and 110
// extension BAPs), their 24 groups and coding order, and both step-size (BQP) tables. The codec,
// the .bap files and the CLI read BAP facts from here; nothing repeats them.
// Source: the team's fba-bap.md §3.3 (pred scale), §4 (the BAPs), §5 (groups), §6 (BQP tables).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace fba {

inline constexpr int kNumBaps = 296;          // BAP numbers 1..296
inline constexpr int kNumStandardBaps = 186;  // 1..186 are joints and root; 187..296 are extension BAPs
inline constexpr int kNumBapGroups = 24;      // bitstream groups 1..24
inline constexpr int kMaxBapQuant = 31;       // bap_quant is a 5-bit field

enum class BapKind : uint8_t {
  kRotation,     // a joint angle
  kTranslation,  // HumanoidRoot translations, BAPs 181-183
  kExtension,    // 187-296: meaning defined by the application
};
std::string_view BapKindName(BapKind kind);  // "rotation", "translation", "extension"

// What kind of quantity a BAP value is. The bitstream is unit-free (units matter only through the
// step sizes, fba-bap.md §4) and a BapTrack keeps values exactly as its source wrote them, so the
// unit of an angle is the track's (BapTrack::angle_unit, fba/bap_track.h), not the table's.
enum class BapUnit : uint8_t {
  kAngle,   // rotations: in the track's angle unit (1e-5 rad in Greta, VREng 3.1 files and [memory] ISO)
  kLength,  // translations: no source states the unit [uncertain]; values are kept as written
  kNone,    // extension BAPs: application-defined
};
std::string_view BapUnitName(BapUnit unit);  // "angle", "length", "app"

// The two 296-entry step tables of the reference sources (fba-bap.md §6). Nothing in a stream
// says which one was used, so a stream is only decodable as intended with the encoder's table.
enum class BqpTable : uint8_t {
  kReference,  // the table the reference encoder and decoder compile ("experiment"); the default
  kStandard,   // the disabled branch labelled "standard" (64/128 where the reference has 170 or 2)
};
inline constexpr std::array<BqpTable, 2> kBqpTables = {BqpTable::kReference, BqpTable::kStandard};
std::string_view BqpTableName(BqpTable table);  // "reference", "standard"
std::optional<BqpTable> BqpTableByName(std::string_view name);

struct BapInfo {
  int number;             // 1..296
  std::string_view name;  // Visage FBAPs.h / Greta BAPType names; extensionBap187.. as in GPAC's BIFS node
  int group;              // 1..24
  int position;           // 0-based place in its group's coding order (a min/max marker precedes 0, 4, 8, ...)
  int coding_index;       // 0..295: place in the whole coding order (mask bits, min/max codes, AC symbols)
  int bqp_reference;      // BQP of BqpTable::kReference
  int bqp_standard;       // BQP of BqpTable::kStandard
  int axis;               // Visage BAPRotationAxis code: |1| x, |2| y, |3| z rotation, 4..6 translation
                          // along x/y/z, 0 none; the reading of the codes is inferred [uncertain]
  BapKind kind;
  BapUnit unit;

  constexpr int bqp(BqpTable table) const { return table == BqpTable::kReference ? bqp_reference : bqp_standard; }
  constexpr bool is_extension() const { return kind == BapKind::kExtension; }
};

// BAP facts by number. Precondition: 1 <= number <= 296.
const BapInfo& Bap(int number);
std::span<const BapInfo, kNumBaps> AllBaps();
std::optional<int> BapNumberByName(std::string_view name);

struct BapGroupInfo {
  int number;                         // 1..24
  std::string_view label;             // descriptive [memory]; the member lists are exact
  int first_coding_index;             // coding index of members[0]
  std::span<const uint16_t> members;  // BAP numbers in the group's coding order
  constexpr int size() const { return static_cast<int>(members.size()); }
  // Marker bits per min/max set in this group: one before positions 0, 4, 8, ... (fba-bap.md §2.4).
  constexpr int markers_per_minmax_set() const { return (size() + 3) / 4; }
};
const BapGroupInfo& BapGroup(int group);  // 1..24
std::span<const BapGroupInfo, kNumBapGroups> AllBapGroups();

// All 296 BAP numbers in coding order: group 1 to 24, each in its listed order. Not BAP-number
// order: the groups interleave (group 2 is 4, 6, 10, 14).
std::span<const uint16_t, kNumBaps> BapCodingOrder();

// Marker bits of one full min/max set: the sum of markers_per_minmax_set() over the 24 groups.
inline constexpr int kBapMinMaxMarkersPerSet = 83;

// bap_pred_scale[bap_quant] (fba-bap.md §3.3), the same in encoder and decoder. 0 at bap_quant 0
// (values coded unquantised); the min/max scaler is this value, or 1 at bap_quant 0.
int BapPredScale(int bap_quant);  // Precondition: 0 <= bap_quant <= 31
// qstep = BQP * bap_pred_scale[bap_quant]; 0 means unquantised.
inline int BapStep(int bap, int bap_quant, BqpTable table) { return Bap(bap).bqp(table) * BapPredScale(bap_quant); }

}  // namespace fba
