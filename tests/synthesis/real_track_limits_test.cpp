// The facts behind two real labelled tracks the published profiles cannot label (synthesis/README.md
// §7.5): the expected emotion's degree is 0 on the files' expressive frames at every activation,
// under either reading of F5, blends included, so no threshold or tie rule could make them right.
// If a profile change makes these tests fail, the README's table and the benchmark's corpus rows
// (tools/data/recognition_bench.csv) need re-reading: the files may then be labellable.
#include <gtest/gtest.h>

#include <algorithm>

#include "fba/fap_file.h"
#include "synthesis/recognize.h"
#include "test_support.h"

namespace fba::synthesis {
namespace {

FapTrack ReadCorpusTrack(const std::string& relative) {
  auto read = ReadFapFile((testing::CorpusDir() / "fap" / relative).string());
  EXPECT_TRUE(read.ok()) << read.status().message();
  return read.ok() ? std::move(read->track) : FapTrack{};
}

Recognizer MakeRecognizer(LowerLipReading reading) {
  auto recognizer = Recognizer::Create(ProfileSet(reading), WordTable(), RecognizerOptions{});
  EXPECT_TRUE(recognizer.ok()) << recognizer.status().message();
  return std::move(recognizer).value();
}

// The largest belief in `archetype` over the track's frames.
double BestBelief(const FapTrack& track, const Recognizer& recognizer, int archetype) {
  double best = 0;
  for (const FapFrame& frame : track.frames)
    best = std::max(best, recognizer.Recognize(frame).belief[static_cast<size_t>(archetype)]);
  return best;
}

TEST(RealTrackLimits, CatalanSurpriseIsBeyondEverySurpriseProfile) {
  FBA_REQUIRE_SHARED();
  const FapTrack track = ReadCorpusTrack("catalan/S135_surp.fap");
  ASSERT_FALSE(track.frames.empty());
  for (LowerLipReading reading : {LowerLipReading::kAsPrinted, LowerLipReading::kPhysical}) {
    SCOPED_TRACE(reading == LowerLipReading::kAsPrinted ? "F5 as printed" : "F5 physical");
    const Recognizer recognizer = MakeRecognizer(reading);
    // On most frames the outer brows (F35) rise beyond every surprise profile even scaled to the
    // highest activation (membership 0 above the range), so surprise's degree is 0 there; the
    // few frames before the brows rise reach a belief far below the threshold.
    size_t beyond = 0;
    for (const FapFrame& frame : track.frames) {
      if (!frame.has(35)) continue;
      bool beyond_all = true;
      for (const Profile* profile : recognizer.profiles().OfArchetype(kSurprise)) {
        const Profile highest = ScaleProfile(*profile, kMaxRecognisedActivation / profile->activation);
        const FapRange* range = highest.find(35);
        ASSERT_NE(range, nullptr) << profile->name;
        beyond_all = beyond_all && frame.value(35) > range->high && RangeMembership(*range, frame.value(35)) == 0;
      }
      if (!beyond_all) continue;
      ++beyond;
      EXPECT_EQ(recognizer.Recognize(frame).belief[kSurprise], 0.0);
    }
    EXPECT_GT(beyond, track.frames.size() / 2) << "outer brows beyond every surprise profile on " << beyond << " of "
                                               << track.frames.size() << " frames";
    EXPECT_LT(BestBelief(track, recognizer, kSurprise), 0.1);
  }
}

TEST(RealTrackLimits, XfaceAngerFitsNoAngerProfileOrBlend) {
  FBA_REQUIRE_SHARED();
  const FapTrack track = ReadCorpusTrack("xface/anger.fap");
  ASSERT_FALSE(track.frames.empty());
  for (LowerLipReading reading : {LowerLipReading::kAsPrinted, LowerLipReading::kPhysical})
    EXPECT_EQ(BestBelief(track, MakeRecognizer(reading), kAnger), 0.0);
}

}  // namespace
}  // namespace fba::synthesis
