// The transcribed paper data (Tables 1 and 3), eqs. (1)/(2), the eyelid sign convention and
// user profile files.
#include "synthesis/profile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "fba/fap_table.h"
#include "synthesis/archetype_data.h"

namespace fba::synthesis {
namespace {

const FapRange& RangeOf(const Profile& profile, int fap) {
  const FapRange* range = profile.find(fap);
  EXPECT_NE(range, nullptr) << profile.name << " has no FAP " << fap;
  static const FapRange kNone{};
  return range ? *range : kNone;
}

TEST(Table3, EveryDefaultRangeFollowsEquationsOneAndTwo) {
  for (int archetype = 1; archetype <= kNumArchetypes; ++archetype) {
    const Profile profile = DefaultProfile(archetype);
    std::set<int> expected_faps;
    for (const Table3Row& row : Table3Rows()) {
      const Table3Cell& cell = row.cell(archetype);
      if (cell.kind != CellKind::kMeasured) continue;
      for (int fap : row.faps) {
        if (fap == 0) continue;
        expected_faps.insert(fap);
        // The stated eyelid convention: F19..F22 = -f / 2 (opening shared by both lids).
        const bool eyelid = fap >= 19 && fap <= 22;
        const double m = eyelid ? -cell.mean / 2 : cell.mean;
        const double s = eyelid ? cell.stddev / 2 : cell.stddev;
        double low = m - s, high = m + s;  // eq. (1)
        if (!Fap(fap).bidirectional) {     // eq. (2)
          low = m > 0 ? 0 : m - s;
          high = m > 0 ? m + s : 0;
        }
        const FapRange& range = RangeOf(profile, fap);
        EXPECT_DOUBLE_EQ(range.low, low) << ExpressionName(archetype) << " FAP " << fap;
        EXPECT_DOUBLE_EQ(range.high, high) << ExpressionName(archetype) << " FAP " << fap;
      }
    }
    std::set<int> got;
    for (const FapRange& r : profile.ranges) got.insert(r.fap);
    EXPECT_EQ(got, expected_faps) << ExpressionName(archetype);
    EXPECT_DOUBLE_EQ(profile.activation, ArchetypeActivation(archetype));
  }
}

TEST(Table3, HandCheckedCellsOfThePaper) {
  // A few ranges worked out by hand from the printed table.
  EXPECT_EQ(RangeOf(DefaultProfile(kSurprise), 3), (FapRange{3, 0, 885 + 316}));  // unidirectional
  EXPECT_EQ(RangeOf(DefaultProfile(kFear), 3), (FapRange{3, 0, 291 + 189}));
  EXPECT_EQ(RangeOf(DefaultProfile(kAnger), 37), (FapRange{37, 57 - 28, 57 + 28}));
  EXPECT_EQ(RangeOf(DefaultProfile(kJoy), 54), (FapRange{54, 234 - 98, 234 + 98}));  // combined row
  EXPECT_EQ(RangeOf(DefaultProfile(kSurprise), 19), (FapRange{19, -127 - 41.5, -127 + 41.5}));
  EXPECT_EQ(RangeOf(DefaultProfile(kDisgust), 5), (FapRange{5, -177 - 108, -177 + 108}));
}

TEST(Table3, MarksWithoutNumbersAreNotInTheProfile) {
  // '-' (in the vocabulary, unverified) and '*' (absent) both leave the FAP out.
  EXPECT_EQ(Table3CellFor(kAnger, 19).kind, CellKind::kUnverified);
  EXPECT_EQ(DefaultProfile(kAnger).find(19), nullptr);
  EXPECT_EQ(Table3CellFor(kSadness, 3).kind, CellKind::kAbsent);
  EXPECT_EQ(DefaultProfile(kSadness).find(3), nullptr);
  // F53 has its own '-' row for joy, but the combined stretch row's numbers win.
  EXPECT_EQ(Table3CellFor(kJoy, 53).kind, CellKind::kMeasured);
}

TEST(Table3, UnidirectionalFapsAreTheOnesThePaperNames) {
  std::vector<int> unidirectional;
  for (const FapInfo& f : AllFaps())
    if (f.number >= kFirstLowLevelFap && !f.bidirectional) unidirectional.push_back(f.number);
  EXPECT_EQ(unidirectional, (std::vector<int>{3, 14, 41, 42, 47}));
}

TEST(Table1, EveryVocabularyNameIsAFap) {
  for (int archetype = 1; archetype <= kNumArchetypes; ++archetype) {
    std::set<std::string_view> names;
    for (std::string_view name : VocabularyNames(archetype)) {
      EXPECT_TRUE(FapNumberByName(name).has_value()) << name;
      EXPECT_TRUE(names.insert(name).second) << "duplicate " << name << " in " << ExpressionName(archetype);
    }
    EXPECT_EQ(Vocabulary(archetype).size(), names.size());
  }
  // The corrected typos: joy has both stretch_r FAPs, fear both mid-lip FAPs.
  const auto joy = Vocabulary(kJoy);
  EXPECT_TRUE(std::count(joy.begin(), joy.end(), 7) && std::count(joy.begin(), joy.end(), 54));
  const auto fear = Vocabulary(kFear);
  EXPECT_TRUE(std::count(fear.begin(), fear.end(), 4) && std::count(fear.begin(), fear.end(), 5));
}

TEST(Table1, AgreesWithTable3ExceptWhereThePrintedTablesDiffer) {
  // The paper's two tables disagree in a few places; the default profiles follow Table 3
  // (synthesis.md §1). These are the only differences, listed in synthesis/README.md.
  const std::map<int, std::vector<int>> numbers_outside_vocabulary = {
      {kAnger, {33, 34, 35, 36}}, {kFear, {21, 22}}, {kDisgust, {5, 33, 34}},
      {kSurprise, {5, 6, 7, 19, 20, 21, 22, 53, 54}}};
  const std::map<int, std::vector<int>> vocabulary_marked_absent = {{kAnger, {5}}};
  for (int archetype = 1; archetype <= kNumArchetypes; ++archetype) {
    const std::vector<int> vocabulary = Vocabulary(archetype);
    std::vector<int> outside, absent;
    for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
      const bool listed = std::count(vocabulary.begin(), vocabulary.end(), fap) > 0;
      const CellKind kind = Table3CellFor(archetype, fap).kind;
      if (!listed && kind != CellKind::kAbsent) outside.push_back(fap);
      if (listed && kind == CellKind::kAbsent) absent.push_back(fap);
    }
    const auto o = numbers_outside_vocabulary.find(archetype);
    const auto a = vocabulary_marked_absent.find(archetype);
    EXPECT_EQ(outside, o == numbers_outside_vocabulary.end() ? std::vector<int>{} : o->second)
        << ExpressionName(archetype);
    EXPECT_EQ(absent, a == vocabulary_marked_absent.end() ? std::vector<int>{} : a->second)
        << ExpressionName(archetype);
  }
}

// The sign convention judged by what the face must show (synthesis.md §1).
TEST(SignConvention, SurpriseOpensTheEyesBrowsAndJaw) {
  const Profile surprise = DefaultProfile(kSurprise);
  for (int lid : {19, 20, 21, 22}) {
    // Every eyelid FAP is negative: top lids move up, bottom lids move down, the eye opens.
    EXPECT_LT(RangeOf(surprise, lid).high, 0) << "FAP " << lid;
  }
  for (int brow : {31, 32, 33, 34, 35, 36}) EXPECT_GT(RangeOf(surprise, brow).low, 0) << "FAP " << brow;
  EXPECT_GT(RangeOf(surprise, 3).mid(), 0);  // open_jaw positive = down
}

TEST(SignConvention, SadnessRaisesInnerBrowsAndNarrowsTheEyes) {
  const Profile sadness = DefaultProfile(kSadness);
  EXPECT_GT(RangeOf(sadness, 31).low, 0);
  EXPECT_GT(RangeOf(sadness, 32).low, 0);
  for (int lid : {19, 20, 21, 22}) EXPECT_GT(RangeOf(sadness, lid).low, 0) << "FAP " << lid;  // closing
  // Slightly: less than a quarter of the way to a closed lid (1024 IRISD).
  EXPECT_LT(RangeOf(sadness, 19).high, 256);
}

TEST(SignConvention, JoyStretchesLipCornersAngerLowersAndSqueezesBrows) {
  const Profile joy = DefaultProfile(kJoy);
  for (int corner : {6, 7, 53, 54}) EXPECT_GT(RangeOf(joy, corner).low, 0);
  const Profile anger = DefaultProfile(kAnger);
  for (int brow : {31, 32, 33, 34, 35, 36}) EXPECT_LT(RangeOf(anger, brow).high, 0);
  for (int squeeze : {37, 38}) EXPECT_GT(RangeOf(anger, squeeze).low, 0);
  // Fear opens the eyes like surprise, disgust narrows them like joy.
  EXPECT_LT(RangeOf(DefaultProfile(kFear), 19).high, 0);
  EXPECT_GT(RangeOf(DefaultProfile(kDisgust), 19).low, 0);
}

TEST(ProfileFile, AddsSeveralProfilesPerArchetype) {
  ProfileSet set;
  const Status status = set.LoadText(
      "# two anger profiles of different intensity (paper Fig. 3)\n"
      "profile anger_mild anger activation=3.0\n"
      "  squeeze_l_eyebrow 10 40\n"
      "  38 10 40\n"
      "profile anger_hot 3 default\n"
      "  raise_l_i_eyebrow -200 -120\n"
      "  open_jaw 0 200\n",
      "user.profiles");
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(set.OfArchetype(kAnger).size(), 3u);
  ASSERT_NE(set.Find("anger_mild"), nullptr);
  EXPECT_DOUBLE_EQ(set.Find("anger_mild")->activation, 3.0);
  EXPECT_EQ(set.Find("anger_mild")->ranges.size(), 2u);
  EXPECT_EQ(set.Primary(kAnger).name, "anger_hot");  // marked default
  EXPECT_EQ(set.Primary(kJoy).name, "joy");
}

TEST(ProfileFile, ErrorsNameFileAndLineAndLeaveTheSetUnchanged) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"3 0 10\n", "bad.profiles:1: FAP range before any 'profile"},
      {"profile p anger\nopen_jaw -5 10\n", "bad.profiles:2: open_jaw is unidirectional"},
      {"profile p anger\n31 10 5\n", "bad.profiles:2: LOW is greater than HIGH"},
      {"profile p anger\n31 1 5\n31 2 3\n", "bad.profiles:3: raise_l_i_eyebrow appears twice"},
      {"profile p ecstasy\n", "bad.profiles:1: unknown archetype 'ecstasy'"},
      {"profile joy joy\n", "bad.profiles:1: profile name 'joy' is an archetype's name"},
      {"profile p anger\n2 0 1\n", "bad.profiles:2: '2' is not a low-level FAP"},
      {"profile p anger\n31 1 nan\n", "bad.profiles:2: LOW and HIGH must be numbers"},
      {"profile p anger\n", "bad.profiles:1: profile 'p' has no FAP ranges"},
      {"profile p anger\n31 1 2\nprofile p fear\n", "bad.profiles:3: profile 'p' is already defined at line 1"},
  };
  for (const Case& c : cases) {
    ProfileSet set;
    const size_t before = set.all().size();
    const Status status = set.LoadText(c.text, "bad.profiles");
    ASSERT_FALSE(status.ok()) << c.text;
    EXPECT_EQ(status.message().rfind(c.expected, 0), 0u) << status.message();
    EXPECT_EQ(status.message().find('\n'), std::string::npos);
    EXPECT_EQ(set.all().size(), before);
  }
}

TEST(PublishedProfiles, TheChaptersFirstSurpriseProfileIsTable3sSurprise) {
  // Karpouzis et al. 2004, Table 4, P_Su^(0), FAP [low, high] as printed. It is Table 3's surprise
  // mean +- std, so it is the default profile but for three reading differences: the chapter gives
  // open_jaw [m - s, m + s] where eq. (2) makes the unidirectional jaw [0, m + s]; it writes
  // F35 = F36 [23, 85] where Table 3's F36 is 55 +- 31; and it prints the lids as the raw feature
  // f12/f13 (the eye opening) where this project's convention makes each lid -f/2.
  struct Printed {
    int fap;
    double low, high;
  };
  const Printed chapter[] = {{5, 340, 746},  {6, -121, -43}, {7, -121, -43},  {31, 121, 327},  {32, 114, 308},
                             {33, 80, 208},  {34, 80, 204},  {35, 23, 85},    {53, -121, -43}, {54, -121, -43}};
  const Profile surprise = DefaultProfile(kSurprise);
  for (const Printed& p : chapter) EXPECT_EQ(RangeOf(surprise, p.fap), (FapRange{p.fap, p.low, p.high})) << p.fap;
  EXPECT_EQ(RangeOf(surprise, 3), (FapRange{3, 0, 1201}));   // the chapter: [569, 1201]
  EXPECT_EQ(RangeOf(surprise, 36), (FapRange{36, 24, 86}));  // the chapter: [23, 85]
  // Lids: the chapter's F19 [170, 337] is f12 = 254 +- 83 (rounded); ours is -f12 / 2.
  EXPECT_EQ(RangeOf(surprise, 19), (FapRange{19, -127 - 41.5, -127 + 41.5}));
}

TEST(PublishedProfiles, TheSecondSurpriseProfileIsInEveryProfileSet) {
  const ProfileSet set;
  const Profile* open = set.Find("surprise_open");
  ASSERT_NE(open, nullptr);
  EXPECT_EQ(open->archetype, kSurprise);
  EXPECT_DOUBLE_EQ(open->activation, ArchetypeActivation(kSurprise));
  EXPECT_EQ(open->ranges.size(), 18u);
  EXPECT_EQ(RangeOf(*open, 3), (FapRange{3, 1150, 1252}));
  EXPECT_EQ(RangeOf(*open, 5), (FapRange{5, -792, -700}));  // the lower lip drops with the jaw
  EXPECT_EQ(RangeOf(*open, 11), (FapRange{11, -530, -470}));
  EXPECT_EQ(RangeOf(*open, 22), (FapRange{22, -346, -320}));
  EXPECT_EQ(RangeOf(*open, 54), (FapRange{54, -141, -101}));
  for (int lid : {19, 20, 21, 22}) EXPECT_LT(RangeOf(*open, lid).high, 0);  // opening, as surprise must
  // It is not the primary: synthesis keeps animating Table 3's surprise.
  EXPECT_EQ(set.Primary(kSurprise).name, "surprise");
  EXPECT_EQ(set.OfArchetype(kSurprise).size(), 2u);
}

TEST(LowerLipReading, PhysicalNegatesOnlyTheLowerLipMidpoint) {
  for (int a = 1; a <= kNumArchetypes; ++a) {
    const Profile printed = DefaultProfile(a), physical = DefaultProfile(a, LowerLipReading::kPhysical);
    ASSERT_EQ(printed.ranges.size(), physical.ranges.size());
    for (size_t i = 0; i < printed.ranges.size(); ++i) {
      const FapRange& p = printed.ranges[i];
      const FapRange& q = physical.ranges[i];
      if (p.fap == 5) {
        EXPECT_DOUBLE_EQ(q.low, -p.high);
        EXPECT_DOUBLE_EQ(q.high, -p.low);
      } else {
        EXPECT_EQ(p, q);
      }
    }
  }
  EXPECT_LT(RangeOf(DefaultProfile(kSurprise, LowerLipReading::kPhysical), 5).high, 0);
  EXPECT_GT(RangeOf(DefaultProfile(kDisgust, LowerLipReading::kPhysical), 5).low, 0);
  EXPECT_EQ(ProfileSet(LowerLipReading::kPhysical).Primary(kFear).find(5)->high, -(218 - 135));
}

TEST(ProfileFile, ReplaceChangesAKnownProfileInPlace) {
  ProfileSet set;
  const size_t before = set.all().size();
  const Status status = set.LoadText(
      "profile anger anger replace\n  raise_l_i_eyebrow -60 -20\n"
      "profile surprise_open surprise replace activation=6\n  open_jaw 0 900\n",
      "change.profiles");
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(set.all().size(), before);
  EXPECT_EQ(set.Primary(kAnger).name, "anger");
  ASSERT_EQ(set.Primary(kAnger).ranges.size(), 1u);
  EXPECT_EQ(set.Primary(kAnger).ranges[0], (FapRange{31, -60, -20}));
  EXPECT_EQ(set.Primary(kAnger).source, "change.profiles:1");
  EXPECT_DOUBLE_EQ(set.Find("surprise_open")->activation, 6);

  const struct {
    const char* text;
    const char* expected;
  } errors[] = {
      {"profile nosuch anger replace\n31 1 2\n", "bad:1: expected the name of a known profile after 'replace', found 'nosuch'"},
      {"profile anger fear replace\n31 1 2\n", "bad:1: profile 'anger' is of archetype anger; a replacement must keep it, found fear"},
      {"profile surprise_open surprise\n31 1 2\n", "bad:1: profile 'surprise_open' is already defined"},
      {"profile p anger sometimes\n31 1 2\n", "bad:1: expected activation=A, default or replace, found 'sometimes'"},
  };
  for (const auto& e : errors) {
    ProfileSet fresh;
    const Status s = fresh.LoadText(e.text, "bad");
    ASSERT_FALSE(s.ok()) << e.text;
    EXPECT_EQ(s.message().rfind(e.expected, 0), 0u) << s.message();
    EXPECT_EQ(fresh.Primary(kAnger).ranges.size(), DefaultProfile(kAnger).ranges.size());
  }
}

TEST(ProfileFile, RefusesOversizedInput) {
  ProfileSet set;
  const std::string huge(5u << 20, '#');
  EXPECT_FALSE(set.LoadText(huge, "huge").ok());
  const std::string long_line = "profile " + std::string(5000, 'a') + " anger\n";
  const Status status = set.LoadText(long_line, "long");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("long:1:"), std::string::npos);
}

}  // namespace
}  // namespace fba::synthesis
