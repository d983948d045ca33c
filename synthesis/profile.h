// Expression profiles (paper §3.3): a set of FAPs, each with a range of variation, which if
// animated gives the impression of an expression. The six default profiles come from Table 3
// through eqs. (1)/(2); users add their own (several per archetype) from a text file.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fba/status.h"
#include "synthesis/archetype_data.h"

namespace fba::synthesis {

// A FAP's range of variation, in FAP units and the FAP's own sign (fba/fap_table.h).
struct FapRange {
  int fap = 0;
  double low = 0;
  double high = 0;
  double mid() const { return 0.5 * (low + high); }
  double length() const { return high - low; }
  bool operator==(const FapRange&) const = default;
};

struct Profile {
  std::string name;              // "anger" for a default, the user's name otherwise
  int archetype = 0;             // 1..6; 0 for a derived profile that mixes two archetypes
  double activation = 0;         // the activation its ranges stand for (Whissell scale)
  std::string source;            // where it came from, for `fba profiles`
  std::vector<FapRange> ranges;  // ascending FAP number, at most one per FAP

  const FapRange* find(int fap) const;
};

// Table 3's statistic of a FAP converted to the FAP's sign convention.
struct FapStatistic {
  double mean = 0;
  double stddev = 0;
};

// How to read Table 3's raise_b_midlip (F5) column. Table 2 defines its feature f4 = D4neutral - D4
// (nose to lower lip), which is positive when the lip rises, FAP 5's own direction; but the printed
// numbers behave like the opposite: surprise +543 beside a jaw dropped by 885, fear +218 beside 291,
// disgust -177 where disgust raises the lower lip. The same group's second surprise profile
// (PublishedProfiles) has F5 = [-792, -700], and the real labelled tracks agree (README §7).
//  * kAsPrinted: the numbers as printed (the default; what `fba synth` has always animated);
//  * kPhysical: F5's mean negated (the lip moves down with the jaw in fear and surprise).
enum class LowerLipReading { kAsPrinted, kPhysical };

// Converts a Table 3 feature statistic (the paper's f_i of Table 2) to the FAP's own sign.
// Every row follows its FAP's positive direction except the eyelids, see profile.cpp (and F5
// under LowerLipReading::kPhysical).
FapStatistic FeatureToFapStatistic(int fap, double feature_mean, double feature_stddev,
                                   LowerLipReading lower_lip = LowerLipReading::kAsPrinted);

// Table 3's standard deviations of a FAP in the FAP's own units and sign (FeatureToFapStatistic):
// the smallest and the largest over the archetypes with numbers; nullopt where Table 3 has none.
struct StddevSpan {
  double min = 0;
  double max = 0;
};
std::optional<StddevSpan> Table3StddevSpan(int fap);

// The values the synthesis profiles allow a FAP: what `fba analyze` limits its estimates to by
// default (issue 15), and what the analysis benchmark judges real tracker output by. For a FAP
// with Table 3 numbers: +-3 x its largest Table 3 std, widened to every built-in profile's range
// at the profile's own activation (the six defaults under either reading of F5, and the published
// ones): the default surprise opens the jaw to 1201 MNS and raises the lower lip to 746 where
// 3 std are 948 and 609, joy lowers the upper lip to -381 (3 std: 330) and stretches the corners
// to 332 MW (294). The top lids reach a closed blink (kBlinkClosedValue). nullopt for FAPs
// without Table 3 numbers (head pose, tongue, ...): the profiles say nothing about them.
std::optional<FapRange> ProfileFapRange(int fap);

// Eqs. (1)/(2): [m - s, m + s] for a bidirectional FAP; [0, m + s] (m > 0) or [m - s, 0]
// (m < 0) for a unidirectional one (fba::Fap(n).bidirectional).
FapRange InitialRange(int fap, FapStatistic statistic);

// The default profile of an archetype: every FAP with numbers in Table 3, at its initial range,
// with the archetype's activation.
Profile DefaultProfile(int archetype, LowerLipReading lower_lip = LowerLipReading::kAsPrinted);

// Every range multiplied by factor (> 0): the paper's same-category rule X_Y = (a_Y / a_X) X_X.
Profile ScaleProfile(const Profile& profile, double factor);

// The wheel blend (synthesis.md §3): FAP by FAP, midpoint = sum w mid, length = sum w len,
// a FAP missing from one profile counted as [0, 0].
Profile BlendProfiles(const Profile& a, double weight_a, const Profile& b, double weight_b);

// All profiles known to a run: the six defaults, the published alternatives (PublishedProfiles:
// the second surprise profile), then the user's. Each archetype has a primary profile (the default
// unless a user profile is marked `default`), which is the one intermediate expressions are derived
// from. Synthesis animates the primary; recognition matches every profile of an archetype.
class ProfileSet {
 public:
  explicit ProfileSet(LowerLipReading lower_lip = LowerLipReading::kAsPrinted);

  // Adds the profiles of a profile file (format in synthesis/README.md); a profile marked
  // `replace` changes the known profile of that name (a Table 3 default included) in place.
  Status LoadText(std::string_view text, std::string_view source_name);

  const Profile& Primary(int archetype) const;
  const Profile* Find(std::string_view name) const;
  std::vector<const Profile*> OfArchetype(int archetype) const;
  const std::vector<Profile>& all() const { return profiles_; }

 private:
  std::vector<Profile> profiles_;
  std::array<size_t, kNumArchetypes + 1> primary_{};
};

inline constexpr size_t kMaxProfiles = 1000;

}  // namespace fba::synthesis
