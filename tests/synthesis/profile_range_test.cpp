// ProfileFapRange: the values the synthesis profiles allow a FAP (what `fba analyze` limits its
// estimates to by default). It holds +-3 x Table 3's largest std and every built-in profile's
// range, the top lids reach a closed blink, and FAPs without Table 3 numbers have none.
#include <gtest/gtest.h>

#include "fba/fap_table.h"
#include "synthesis/profile.h"
#include "synthesis/synthesize.h"

namespace fba::synthesis {
namespace {

TEST(ProfileFapRange, HoldsThreeStdAndEveryBuiltInProfile) {
  int with_range = 0;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    const auto stddev = Table3StddevSpan(fap);
    const auto range = ProfileFapRange(fap);
    ASSERT_EQ(stddev.has_value(), range.has_value()) << fap;
    if (!range) continue;
    ++with_range;
    EXPECT_EQ(range->fap, fap);
    EXPECT_LE(range->low, -3 * stddev->max) << fap;
    EXPECT_GE(range->high, 3 * stddev->max) << fap;
  }
  EXPECT_GE(with_range, 19);  // every FAP Table 2 measures
  for (LowerLipReading reading : {LowerLipReading::kAsPrinted, LowerLipReading::kPhysical}) {
    const ProfileSet profiles(reading);
    for (const Profile& profile : profiles.all())
      for (const FapRange& r : profile.ranges) {
        const auto range = ProfileFapRange(r.fap);
        if (!range) continue;
        EXPECT_LE(range->low, r.low) << profile.name << " FAP " << r.fap;
        EXPECT_GE(range->high, r.high) << profile.name << " FAP " << r.fap;
      }
  }
}

TEST(ProfileFapRange, TheFiguresTheReadmeNames) {
  // 3 x the largest std where no profile reaches further; the profiles where they do.
  EXPECT_DOUBLE_EQ(ProfileFapRange(35)->high, 105);   // raise_l_o_eyebrow: 3 x 35 ENS
  EXPECT_DOUBLE_EQ(ProfileFapRange(3)->high, 1252);   // open_jaw: the published surprise
  EXPECT_DOUBLE_EQ(ProfileFapRange(4)->low, -381);    // lower_t_midlip: joy (3 std: 330)
  EXPECT_DOUBLE_EQ(ProfileFapRange(19)->high, kBlinkClosedValue);
  EXPECT_DOUBLE_EQ(ProfileFapRange(21)->high, 3 * Table3StddevSpan(21)->max);  // the bottom lids do not blink
  EXPECT_FALSE(ProfileFapRange(48).has_value());  // head pitch: no Table 3 numbers
  EXPECT_FALSE(ProfileFapRange(1).has_value());
  EXPECT_FALSE(ProfileFapRange(kNumFaps + 1).has_value());
}

}  // namespace
}  // namespace fba::synthesis
