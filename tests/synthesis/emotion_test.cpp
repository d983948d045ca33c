// Activation, the emotion wheel and intermediate expressions (paper §4, synthesis.md §2-§3).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "fba/fap_table.h"
#include "synthesis/emotion_resolve.h"

namespace fba::synthesis {
namespace {

class EmotionTest : public ::testing::Test {
 protected:
  Result<ResolvedEmotion> Resolve(const std::string& name, std::optional<double> activation = std::nullopt,
                                  AngleSet angles = AngleSet::kWhissell) {
    EmotionRequest request;
    request.name = name;
    request.activation = activation;
    return ResolveEmotion(request, EmotionContext{profiles_, words_, angles});
  }
  Result<ResolvedEmotion> ResolveAngle(double angle, double activation, AngleSet angles) {
    EmotionRequest request;
    request.angle = angle;
    request.activation = activation;
    return ResolveEmotion(request, EmotionContext{profiles_, words_, angles});
  }
  // Checks resolved = archetype default x factor, range by range.
  void ExpectScaled(const std::string& name, int archetype, double factor, AngleSet angles,
                    std::optional<double> activation = std::nullopt) {
    const auto resolved = Resolve(name, activation, angles);
    ASSERT_TRUE(resolved.ok()) << resolved.status().message();
    const Profile base = DefaultProfile(archetype);
    ASSERT_EQ(resolved->profile.ranges.size(), base.ranges.size()) << name;
    for (size_t i = 0; i < base.ranges.size(); ++i) {
      EXPECT_EQ(resolved->profile.ranges[i].fap, base.ranges[i].fap);
      EXPECT_NEAR(resolved->profile.ranges[i].low, base.ranges[i].low * factor, 1e-9) << name;
      EXPECT_NEAR(resolved->profile.ranges[i].high, base.ranges[i].high * factor, 1e-9) << name;
    }
    EXPECT_EQ(resolved->shares[0].archetype, archetype);
    EXPECT_NEAR(resolved->shares[0].amount, factor, 1e-12);
  }
  ProfileSet profiles_;
  WordTable words_;
};

TEST_F(EmotionTest, WhissellFiguresOfTheArchetypesAndThePapersWords) {
  struct Expected {
    const char* word;
    double activation;
    double evaluation;
  };
  // synthesis.md §2 and the paper §4 (delighted: the table gives 6.4, the paper's text 6.6).
  for (const Expected& e :
       {Expected{"angry", 4.2, 2.7}, Expected{"sad", 3.8, 2.4}, Expected{"disgusted", 5.0, 3.2},
        Expected{"afraid", 4.9, 3.4}, Expected{"surprised", 6.5, 5.2}, Expected{"worried", 3.9, 2.9},
        Expected{"worry", 3.9, 2.9}, Expected{"terrified", 6.3, 3.4}, Expected{"terror", 6.3, 3.4},
        Expected{"patient", 3.3, 3.8}, Expected{"bashful", 2.0, 2.7}, Expected{"guilty", 4.0, 1.1},
        Expected{"delighted", 4.2, 6.4}, Expected{"happy", 5.3, 5.3}}) {
    const EmotionWord* word = words_.Find(e.word);
    ASSERT_NE(word, nullptr) << e.word;
    EXPECT_DOUBLE_EQ(word->activation.value(), e.activation) << e.word;
    EXPECT_DOUBLE_EQ(word->evaluation.value(), e.evaluation) << e.word;
  }
  EXPECT_GT(words_.all().size(), 140u);
  EXPECT_EQ(words_.Find("worry")->category, kFear);
  EXPECT_EQ(words_.Find("terror")->category, kFear);
  EXPECT_EQ(words_.Find("disdain")->category, kDisgust);
  EXPECT_EQ(words_.Find("repulsion")->category, kDisgust);
  EXPECT_NE(words_.Find("Outraged"), nullptr);  // corrected spelling, case-insensitive
}

TEST_F(EmotionTest, ArchetypeNamesGiveTheirDefaultProfiles) {
  for (int archetype = 1; archetype <= kNumArchetypes; ++archetype)
    ExpectScaled(std::string(ExpressionName(archetype)), archetype, 1.0, AngleSet::kWhissell);
}

TEST_F(EmotionTest, WorryAndTerrorScaleFearByTheirActivation) {
  // Paper §4.1: X_worry = (a_worry / a_fear) X_fear, with Whissell's 3.9, 6.3 and 4.9.
  for (AngleSet angles : {AngleSet::kWhissell, AngleSet::kGrid}) {
    ExpectScaled("worry", kFear, 3.9 / 4.9, angles);
    ExpectScaled("worried", kFear, 3.9 / 4.9, angles);
    ExpectScaled("terror", kFear, 6.3 / 4.9, angles);
    ExpectScaled("terrified", kFear, 6.3 / 4.9, angles);
  }
  ExpectScaled("happy", kJoy, 5.3 / 5.4, AngleSet::kGrid);
}

TEST_F(EmotionTest, CategoryDecidesBeforeTheAngle) {
  // worried sits at 126 degrees, 17.5 from sadness (108.5) and far from fear (70.3), yet the
  // paper puts worry in fear: the category wins.
  const auto worried = Resolve("worried");
  ASSERT_TRUE(worried.ok());
  EXPECT_EQ(worried->shares[0].archetype, kFear);
  EXPECT_EQ(worried->shares[1].archetype, 0);
}

TEST_F(EmotionTest, DisdainNeedsAnExplicitActivation) {
  const auto missing = Resolve("disdain");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("no published activation"), std::string::npos)
      << missing.status().message();
  EXPECT_NE(missing.status().message().find("activation"), std::string::npos);
  ExpectScaled("disdain", kDisgust, 4.0 / 5.0, AngleSet::kWhissell, 4.0);
  ExpectScaled("repulsion", kDisgust, 6.0 / 5.0, AngleSet::kGrid, 6.0);
}

TEST_F(EmotionTest, ActivationOutsideTheScaleIsRefused) {
  EXPECT_FALSE(Resolve("anger", 0.0).ok());
  EXPECT_FALSE(Resolve("anger", 11.0).ok());
  EXPECT_FALSE(Resolve("anger", -2.0).ok());
}

TEST_F(EmotionTest, UnknownWordsListCloseMatches) {
  const auto wory = Resolve("wory");
  ASSERT_FALSE(wory.ok());
  const std::string& message = wory.status().message();
  EXPECT_NE(message.find("unknown emotion 'wory'"), std::string::npos) << message;
  EXPECT_NE(message.find("worry"), std::string::npos) << message;
  const auto terified = Resolve("terified");
  ASSERT_FALSE(terified.ok());
  EXPECT_NE(terified.status().message().find("terrified"), std::string::npos) << terified.status().message();
  const auto angre = Resolve("angre");
  ASSERT_FALSE(angre.ok());
  EXPECT_NE(angre.status().message().find("anger"), std::string::npos) << angre.status().message();
}

TEST_F(EmotionTest, CrossCategoryEmotionLiesBetweenItsTwoArchetypes) {
  // hopeful (298 deg) lies between anger (212) and joy (323.7) on Whissell's angles; bashful
  // (74.7 deg) between fear (45) and surprise (90) on the 45-degree grid.
  struct Case {
    const char* word;
    AngleSet angles;
    int primary;
    int secondary;
  };
  for (const Case& c :
       {Case{"hopeful", AngleSet::kWhissell, kAnger, kJoy}, Case{"bashful", AngleSet::kGrid, kFear, kSurprise}}) {
    const auto resolved = Resolve(c.word, std::nullopt, c.angles);
    ASSERT_TRUE(resolved.ok()) << resolved.status().message();
    const double a = words_.Find(c.word)->activation.value();
    const Profile p = ScaleProfile(DefaultProfile(c.primary), a / ArchetypeActivation(c.primary));
    const Profile s = ScaleProfile(DefaultProfile(c.secondary), a / ArchetypeActivation(c.secondary));
    ASSERT_FALSE(resolved->profile.ranges.empty());
    for (const FapRange& range : resolved->profile.ranges) {
      const FapRange* rp = p.find(range.fap);
      const FapRange* rs = s.find(range.fap);
      ASSERT_TRUE(rp || rs) << "FAP " << range.fap << " comes from neither archetype";
      const double mp = rp ? rp->mid() : 0, ms = rs ? rs->mid() : 0;
      const double lp = rp ? rp->length() : 0, ls = rs ? rs->length() : 0;
      EXPECT_GE(range.mid(), std::min(mp, ms) - 1e-9) << c.word << " FAP " << range.fap;
      EXPECT_LE(range.mid(), std::max(mp, ms) + 1e-9) << c.word << " FAP " << range.fap;
      EXPECT_GE(range.length(), std::min(lp, ls) - 1e-9);
      EXPECT_LE(range.length(), std::max(lp, ls) + 1e-9);
    }
    std::set<int> archetypes = {resolved->shares[0].archetype, resolved->shares[1].archetype};
    EXPECT_EQ(archetypes, (std::set<int>{c.primary, c.secondary})) << c.word;
    EXPECT_GT(resolved->shares[1].amount, 0);
  }
}

TEST_F(EmotionTest, BlendWeightsFollowTheAngularDistance) {
  // On the grid, 67.5 deg is midway between fear (45) and surprise (90): equal weights.
  const auto mid = ResolveAngle(67.5, 5.0, AngleSet::kGrid);
  ASSERT_TRUE(mid.ok());
  const double f_fear = 5.0 / 4.9, f_surprise = 5.0 / 6.5;
  EXPECT_NEAR(mid->shares[0].amount + mid->shares[1].amount, 0.5 * f_fear + 0.5 * f_surprise, 1e-12);
  // Within 11.25 deg of an archetype: same-category scaling, whichever side.
  const auto near = ResolveAngle(45 + 11.0, 4.9, AngleSet::kGrid);
  ASSERT_TRUE(near.ok());
  EXPECT_EQ(near->shares[0].archetype, kFear);
  EXPECT_EQ(near->profile.ranges, DefaultProfile(kFear).ranges);
  // Across 0 degrees: 350 lies between joy (315) and fear (45) on the grid.
  const auto wrap = ResolveAngle(350, 5.0, AngleSet::kGrid);
  ASSERT_TRUE(wrap.ok());
  std::set<int> archetypes = {wrap->shares[0].archetype, wrap->shares[1].archetype};
  EXPECT_EQ(archetypes, (std::set<int>{kJoy, kFear}));
  // A bare angle needs an activation.
  EmotionRequest request;
  request.angle = 100;
  EXPECT_FALSE(ResolveEmotion(request, EmotionContext{profiles_, words_, AngleSet::kGrid}).ok());
}

TEST_F(EmotionTest, TheAngleSetIsAStatedChoice) {
  // bashful (74.7) is within 11.25 deg of fear (70.3) on Whissell's angles, a blend on the grid.
  const auto whissell = Resolve("bashful", std::nullopt, AngleSet::kWhissell);
  const auto grid = Resolve("bashful", std::nullopt, AngleSet::kGrid);
  ASSERT_TRUE(whissell.ok() && grid.ok());
  EXPECT_EQ(whissell->shares[1].archetype, 0);
  EXPECT_NE(grid->shares[1].archetype, 0);
}

TEST_F(EmotionTest, UserWordsAddAndOverride) {
  ASSERT_TRUE(words_
                  .LoadText("# word activation evaluation angle [category]\n"
                            "disdain 4.4 - - disgust\n"
                            "glum 2.5 2.8 120\n",
                            "my.words")
                  .ok());
  ExpectScaled("disdain", kDisgust, 4.4 / 5.0, AngleSet::kWhissell);
  EXPECT_TRUE(Resolve("glum").ok());
  const Status bad = words_.LoadText("odd 4 - -\n", "my.words");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.message().rfind("my.words:1: ", 0), 0u) << bad.message();
  EXPECT_FALSE(words_.LoadText("odd x 1 2\n", "my.words").ok());
  EXPECT_FALSE(words_.LoadText("odd 4 1 2 ecstasy\n", "my.words").ok());
}

}  // namespace
}  // namespace fba::synthesis
