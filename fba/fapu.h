// FAP units and the MPEG-4 feature points they are measured between (fba-bitstream.md §3).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fba/fap_table.h"
#include "fba/status.h"

namespace fba {

// MPEG-4 feature point groups 2..11 and their sizes ([memory] 14496-2 Annex C, Figure C-1).
inline constexpr int kFirstFeaturePointGroup = 2;
inline constexpr int kLastFeaturePointGroup = 11;
int FeaturePointGroupSize(int group);  // 0 for groups outside 2..11
bool IsValidFeaturePoint(FeaturePointId id);
std::string FeaturePointName(FeaturePointId id);             // "3.5"
Result<FeaturePointId> ParseFeaturePoint(std::string_view text);  // "3.5" -> {3, 5}
const std::vector<FeaturePointId>& AllFeaturePoints();       // in group/index order (one static list)

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

// Positions of the neutral face's feature points, as a face model provides them.
class FeaturePointSet {
 public:
  void set(FeaturePointId id, Vec3 p);
  std::optional<Vec3> get(FeaturePointId id) const;

 private:
  // [group - 2][index - 1]; sized for the largest group.
  std::array<std::array<std::optional<Vec3>, 15>, 10> points_{};
};

// The five distance units of a neutral face, already divided by 1024. AU is fixed at 1e-5 rad.
struct FapUnits {
  double irisd = 0, es = 0, ens = 0, mns = 0, mw = 0;
  static constexpr double kAngleUnit = 1e-5;  // radians per AU

  // Size of one unit of `unit` (radians for kAU, 0 for kNone).
  double of(FapUnit unit) const;
};

// Computes FAPU from neutral feature points: IRISD0 = 3.1.y - 3.3.y, ES0 = 3.5.x - 3.6.x,
// ENS0 = 3.5.y - 9.15.y, MNS0 = 9.15.y - 2.2.y, MW0 = 8.3.x - 8.4.x; each /1024.
// Magnitudes are taken, so a model with mirrored axes still gets positive units.
Result<FapUnits> ComputeFapUnits(const FeaturePointSet& neutral);

}  // namespace fba
