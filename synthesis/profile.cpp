#include "synthesis/profile.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "fba/fap_table.h"
#include "synthesis/synthesize.h"
#include "synthesis/text_lines.h"

namespace fba::synthesis {
namespace {

constexpr double kMaxRangeMagnitude = 100000;  // far beyond any real FAP, small enough for int32

bool IsEyelid(int fap) { return fap >= 19 && fap <= 22; }

// Normalises a user-facing name: lowercase, letters, digits, '_', '-', '.'.
bool IsValidProfileName(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

std::optional<int> ParseArchetype(std::string_view field) {
  const std::string lower = Lowercase(field);
  if (const auto number = ExpressionByName(lower); number && IsArchetype(*number)) return *number;
  if (const auto number = ParseInteger(field); number && IsArchetype(static_cast<int>(*number)))
    return static_cast<int>(*number);
  return std::nullopt;
}

std::optional<int> ParseLowLevelFap(std::string_view field) {
  if (const auto number = ParseInteger(field))
    return (*number >= kFirstLowLevelFap && *number <= kNumFaps) ? std::optional<int>(static_cast<int>(*number))
                                                                 : std::nullopt;
  const auto number = FapNumberByName(Lowercase(field));
  if (number && *number >= kFirstLowLevelFap) return number;
  return std::nullopt;
}

}  // namespace

const FapRange* Profile::find(int fap) const {
  const auto it =
      std::lower_bound(ranges.begin(), ranges.end(), fap, [](const FapRange& r, int f) { return r.fap < f; });
  return (it != ranges.end() && it->fap == fap) ? &*it : nullptr;
}

// The eyelid convention, decided once for the whole project:
// Table 3's eyelid rows are the features f12 (left eye, s(9,10)) and f13 (right eye, s(13,14)):
// the change of the eye's opening, positive when the eye opens wider. MPEG-4's eyelid FAPs are
// positive when the lid closes (close_t_*: top lid moves down, close_b_*: bottom lid moves up).
// Both lids share the change of opening equally, so each lid FAP is minus half the feature:
//     F19 = F21 = -f12 / 2,   F20 = F22 = -f13 / 2   (IRISD units; the spread halves too).
// So surprise (f12 = +254) opens both lids by 127 (F19 = -127), sadness (f12 = -153) closes
// them slightly (F19 = +76.5). Every other row of Table 3 is already in its FAP's positive
// direction: e.g. f3 = D3 - D3neutral grows as the upper lip moves down (lower_t_midlip: down),
// f1 = D1neutral - D1 grows as the brows move together (squeeze_l_eyebrow: toward the centre),
// f14 grows as the mouth widens, which both stretch_l (left) and stretch_r (right) mean.
FapStatistic FeatureToFapStatistic(int fap, double feature_mean, double feature_stddev, LowerLipReading lower_lip) {
  if (IsEyelid(fap)) return {-0.5 * feature_mean, 0.5 * feature_stddev};
  if (fap == 5 && lower_lip == LowerLipReading::kPhysical) return {-feature_mean, feature_stddev};
  return {feature_mean, feature_stddev};
}

FapRange InitialRange(int fap, FapStatistic statistic) {
  const double m = statistic.mean, s = statistic.stddev;
  if (Fap(fap).bidirectional) return {fap, m - s, m + s};
  return m >= 0 ? FapRange{fap, 0.0, m + s} : FapRange{fap, m - s, 0.0};
}

Profile DefaultProfile(int archetype, LowerLipReading lower_lip) {
  Profile profile;
  if (!IsArchetype(archetype)) return profile;
  profile.name = std::string(ExpressionName(archetype));
  profile.archetype = archetype;
  profile.activation = ArchetypeActivation(archetype);
  profile.source = lower_lip == LowerLipReading::kPhysical
                       ? "Raouzaiou et al., Table 3 via eqs. (1)/(2), F5 read physically"
                       : "Raouzaiou et al., Table 3 via eqs. (1)/(2)";
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    const Table3Cell cell = Table3CellFor(archetype, fap);
    if (cell.kind != CellKind::kMeasured) continue;
    profile.ranges.push_back(InitialRange(fap, FeatureToFapStatistic(fap, cell.mean, cell.stddev, lower_lip)));
  }
  return profile;
}

Profile ScaleProfile(const Profile& profile, double factor) {
  Profile scaled = profile;
  scaled.activation = profile.activation * factor;
  for (FapRange& range : scaled.ranges) {
    range.low *= factor;
    range.high *= factor;
  }
  return scaled;
}

Profile BlendProfiles(const Profile& a, double weight_a, const Profile& b, double weight_b) {
  Profile blend;
  blend.archetype = 0;
  blend.activation = weight_a * a.activation + weight_b * b.activation;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
    const FapRange* ra = a.find(fap);
    const FapRange* rb = b.find(fap);
    if (!ra && !rb) continue;
    const FapRange zero{fap, 0, 0};
    const FapRange& x = ra ? *ra : zero;
    const FapRange& y = rb ? *rb : zero;
    const double mid = weight_a * x.mid() + weight_b * y.mid();
    const double half = 0.5 * (weight_a * x.length() + weight_b * y.length());
    blend.ranges.push_back({fap, mid - half, mid + half});
  }
  return blend;
}

ProfileSet::ProfileSet(LowerLipReading lower_lip) {
  for (int archetype = 1; archetype <= kNumArchetypes; ++archetype) {
    primary_[static_cast<size_t>(archetype)] = profiles_.size();
    profiles_.push_back(DefaultProfile(archetype, lower_lip));
  }
  for (const PublishedProfile& published : PublishedProfiles()) {
    Profile profile;
    profile.name = std::string(published.name);
    profile.archetype = published.archetype;
    profile.activation = ArchetypeActivation(published.archetype);
    profile.source = std::string(published.source);
    for (const PublishedRange& r : published.ranges) profile.ranges.push_back({r.fap, r.low, r.high});
    profiles_.push_back(std::move(profile));
  }
}

const Profile& ProfileSet::Primary(int archetype) const {
  return profiles_[primary_[static_cast<size_t>(std::clamp(archetype, 1, kNumArchetypes))]];
}

const Profile* ProfileSet::Find(std::string_view name) const {
  for (const Profile& profile : profiles_)
    if (profile.name == name) return &profile;
  return nullptr;
}

std::vector<const Profile*> ProfileSet::OfArchetype(int archetype) const {
  std::vector<const Profile*> out;
  for (const Profile& profile : profiles_)
    if (profile.archetype == archetype) out.push_back(&profile);
  return out;
}

Status ProfileSet::LoadText(std::string_view text, std::string_view source_name) {
  FBA_ASSIGN_OR_RETURN(std::vector<TextLine> lines, SplitTextLines(text, source_name));
  // Parse into a copy so that a bad file leaves the set as it was.
  struct Parsed {
    Profile profile;
    bool make_primary = false;
    std::optional<size_t> replaces;  // index in profiles_ of the profile it replaces
  };
  std::vector<Parsed> parsed;
  std::map<std::string, int> defined_at;  // name -> line in this file
  auto error = [&](int line, const std::string& message) { return LineError(source_name, line, message); };
  auto existing_index = [&](const std::string& name) -> std::optional<size_t> {
    for (size_t i = 0; i < profiles_.size(); ++i)
      if (profiles_[i].name == name) return i;
    return std::nullopt;
  };

  for (const TextLine& line : lines) {
    const auto& f = line.fields;
    if (Lowercase(f[0]) == "profile") {
      if (f.size() < 3)
        return error(line.number, "expected 'profile NAME ARCHETYPE [activation=A] [default] [replace]', found " +
                                      std::to_string(f.size()) + " field(s)");
      const std::string name = Lowercase(f[1]);
      if (!IsValidProfileName(name))
        return error(line.number, "profile name '" + std::string(f[1]) +
                                      "' must be 1-64 characters of a-z, 0-9, '_', '-', '.'");
      const auto archetype = ParseArchetype(f[2]);
      if (!archetype)
        return error(line.number, "unknown archetype '" + std::string(f[2]) +
                                      "' (expected joy, sadness, anger, fear, disgust, surprise or 1..6)");
      Parsed entry;
      entry.profile.name = name;
      entry.profile.archetype = *archetype;
      entry.profile.activation = ArchetypeActivation(*archetype);
      entry.profile.source = std::string(source_name) + ":" + std::to_string(line.number);
      bool replace = false;
      for (size_t i = 3; i < f.size(); ++i) {
        const KeyValue kv = SplitKeyValue(f[i]);
        if (kv.key == "default" && !kv.has_value) {
          entry.make_primary = true;
        } else if (kv.key == "replace" && !kv.has_value) {
          replace = true;
        } else if (kv.key == "activation" && kv.has_value) {
          const auto a = ParseDouble(kv.value);
          if (!a || *a <= 0 || *a > 10)
            return error(line.number, "activation '" + std::string(kv.value) + "' is not a number in (0, 10]");
          entry.profile.activation = *a;
        } else {
          return error(line.number, "expected activation=A, default or replace, found '" + std::string(f[i]) + "'");
        }
      }
      if (const auto it = defined_at.find(name); it != defined_at.end())
        return error(line.number, "profile '" + name + "' is already defined at line " + std::to_string(it->second));
      const std::optional<size_t> existing = existing_index(name);
      if (replace) {
        if (!existing)
          return error(line.number, "expected the name of a known profile after 'replace', found '" + name + "'");
        if (profiles_[*existing].archetype != *archetype)
          return error(line.number, "profile '" + name + "' is of archetype " +
                                        std::string(ExpressionName(profiles_[*existing].archetype)) +
                                        "; a replacement must keep it, found " +
                                        std::string(ExpressionName(*archetype)));
        entry.replaces = existing;
      } else {
        if (ExpressionByName(name) || name == "neutral")
          return error(line.number, "profile name '" + name +
                                        "' is an archetype's name; choose another, or add 'replace' to change it");
        if (existing)
          return error(line.number, "profile '" + name + "' is already defined (" + profiles_[*existing].source +
                                        "); add 'replace' to change it");
      }
      if (parsed.size() + profiles_.size() >= kMaxProfiles)
        return error(line.number, "more than " + std::to_string(kMaxProfiles) + " profiles");
      defined_at[name] = line.number;
      parsed.push_back(std::move(entry));
      continue;
    }
    if (parsed.empty())
      return error(line.number, "FAP range before any 'profile NAME ARCHETYPE' line (expected a profile line, found '" +
                                    std::string(f[0]) + "')");
    if (f.size() != 3)
      return error(line.number, "expected 'FAP LOW HIGH' (FAP number 3..68 or name), found " +
                                    std::to_string(f.size()) + " field(s)");
    const auto fap = ParseLowLevelFap(f[0]);
    if (!fap)
      return error(line.number, "'" + std::string(f[0]) + "' is not a low-level FAP (expected 3..68 or its name)");
    const auto low = ParseDouble(f[1]);
    const auto high = ParseDouble(f[2]);
    if (!low || !high)
      return error(line.number, "LOW and HIGH must be numbers (expected 'FAP LOW HIGH', found '" +
                                    std::string(f[1]) + " " + std::string(f[2]) + "')");
    if (*low > *high)
      return error(line.number, "LOW is greater than HIGH (expected LOW <= HIGH, found " + std::string(f[1]) + " > " +
                                    std::string(f[2]) + ")");
    if (std::abs(*low) > kMaxRangeMagnitude || std::abs(*high) > kMaxRangeMagnitude)
      return error(line.number, "range beyond +-100000 FAP units");
    if (!Fap(*fap).bidirectional && *low < 0 && *high > 0)
      return error(line.number,
                   std::string(Fap(*fap).name) + " is unidirectional: its range must not contain both signs");
    Profile& profile = parsed.back().profile;
    if (profile.find(*fap))
      return error(line.number, std::string(Fap(*fap).name) + " appears twice in profile '" + profile.name + "'");
    profile.ranges.push_back({*fap, *low, *high});
    std::sort(profile.ranges.begin(), profile.ranges.end(),
              [](const FapRange& x, const FapRange& y) { return x.fap < y.fap; });
  }
  for (const Parsed& entry : parsed)
    if (entry.profile.ranges.empty())
      return ParseError(entry.profile.source + ": profile '" + entry.profile.name +
                        "' has no FAP ranges (expected 'FAP LOW HIGH' lines after it)");

  for (Parsed& entry : parsed) {
    size_t index = profiles_.size();
    if (entry.replaces) {
      index = *entry.replaces;
      profiles_[index] = std::move(entry.profile);
    } else {
      profiles_.push_back(std::move(entry.profile));
    }
    if (entry.make_primary) primary_[static_cast<size_t>(profiles_[index].archetype)] = index;
  }
  return Status::Ok();
}

std::optional<StddevSpan> Table3StddevSpan(int fap) {
  std::optional<StddevSpan> out;
  for (int archetype = 1; archetype <= kNumArchetypes; ++archetype) {
    const Table3Cell cell = Table3CellFor(archetype, fap);
    if (cell.kind != CellKind::kMeasured) continue;
    const double s = FeatureToFapStatistic(fap, cell.mean, cell.stddev).stddev;
    if (!out) out = StddevSpan{s, s};
    out->min = std::min(out->min, s);
    out->max = std::max(out->max, s);
  }
  return out;
}

std::optional<FapRange> ProfileFapRange(int fap) {
  // Computed once: every built-in profile under both readings of F5.
  static const std::array<std::optional<FapRange>, kNumFaps + 1> ranges = [] {
    std::array<std::optional<FapRange>, kNumFaps + 1> out{};
    for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
      const auto stddev = Table3StddevSpan(n);
      if (!stddev) continue;
      const double b = 3 * stddev->max;
      FapRange r{n, -b, b};
      if (n == 19 || n == 20) r.high = std::max(r.high, static_cast<double>(kBlinkClosedValue));
      out[static_cast<size_t>(n)] = r;
    }
    for (LowerLipReading reading : {LowerLipReading::kAsPrinted, LowerLipReading::kPhysical}) {
      const ProfileSet profiles(reading);
      for (const Profile& profile : profiles.all()) {
        for (const FapRange& p : profile.ranges) {
          auto& r = out[static_cast<size_t>(p.fap)];
          if (!r) continue;
          r->low = std::min(r->low, p.low);
          r->high = std::max(r->high, p.high);
        }
      }
    }
    return out;
  }();
  if (fap < kFirstLowLevelFap || fap > kNumFaps) return std::nullopt;
  return ranges[static_cast<size_t>(fap)];
}

}  // namespace fba::synthesis
