// The error-bounded encoder mode on the bench's synthesized set and the shipped demo track: at
// the plain quantiser's own maximum-error bound (what the bench's "eb qQ iP" rows use) it never
// costs more bytes than the plain quantiser, and it keeps that bound. Checked on these inputs
// before asserting; the encoder's per-FAP fallback to the plain levels makes it close to, not
// exactly, a guarantee.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/prediction.h"
#include "fba/fap_file.h"
#include "fba/track_metrics.h"
#include "synthesis/synthesize.h"
#include "synthesis/timeline.h"
#include "test_support.h"

namespace fba {
namespace {

std::vector<FapTrack> BenchTracks() {
  std::vector<FapTrack> tracks;
  synthesis::SynthOptions options;
  options.seed = 1;
  for (int e = 1; e < kNumExpressions; ++e) {
    synthesis::EmotionRequest request;
    request.name = std::string(ExpressionName(e));
    auto track = synthesis::SynthesizeTimeline(synthesis::SingleEmotionTimeline(request, 4.0), options);
    EXPECT_TRUE(track.ok()) << track.status().message();
    if (track.ok()) tracks.push_back(*track);
  }
  auto mixed = synthesis::SynthesizeTimeline(synthesis::DefaultMixedTimeline(), options);
  EXPECT_TRUE(mixed.ok()) << mixed.status().message();
  if (mixed.ok()) tracks.push_back(*mixed);
  auto demo = ReadFapFile((testing::SourceDir() / "tools/data/demo.fap").string());
  EXPECT_TRUE(demo.ok()) << demo.status().message();
  if (demo.ok()) tracks.push_back(demo->track);
  return tracks;
}

int PlainBound(const FapTrack& track, int q) {
  FapMask used;
  for (const FapFrame& f : track.frames) used |= f.mask;
  int64_t bound = 0;
  for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap)
    if (used.test(static_cast<size_t>(fap - 1))) bound = std::max<int64_t>(bound, codec::FapStep(fap, q) / 2);
  return static_cast<int>(bound);
}

TEST(ErrorBounded, NoLargerThanThePlainQuantiserAtTheSameBound) {
  const std::vector<FapTrack> tracks = BenchTracks();
  ASSERT_EQ(tracks.size(), 8u);
  uint64_t plain_total = 0, bounded_total = 0;
  for (size_t t = 0; t < tracks.size(); ++t)
    for (int q : {1, 2, 4, 8, 16, 31})
      for (int period : {25, 1000}) {
        const std::string where = "track " + std::to_string(t) + " q " + std::to_string(q) + " period " +
                                  std::to_string(period);
        codec::EncoderOptions options;
        options.fap_quant = q;
        options.intra_period = period;
        auto plain = codec::EncodeTrack(tracks[t], options);
        options.max_error = PlainBound(tracks[t], q);
        auto bounded = codec::EncodeTrack(tracks[t], options);
        ASSERT_TRUE(plain.ok() && bounded.ok()) << where;
        EXPECT_LE(bounded->bytes.size(), plain->bytes.size()) << where;
        plain_total += plain->bytes.size();
        bounded_total += bounded->bytes.size();
        codec::DecoderOptions decoder;
        decoder.lr_copy = false;
        const codec::DecodeResult decoded = codec::DecodeStream(bounded->bytes, decoder);
        ASSERT_TRUE(decoded.error.ok()) << where << ": " << decoded.error.message();
        const TrackError e = CompareTracks(tracks[t], decoded.track);
        EXPECT_EQ(e.frames_compared, tracks[t].frames.size()) << where;
        EXPECT_LE(e.max_abs, options.max_error) << where;
      }
  // Over the whole set the freedom buys a real saving, not a rounding effect (measured: 7 %).
  EXPECT_LT(static_cast<double>(bounded_total), 0.97 * static_cast<double>(plain_total));
}

}  // namespace
}  // namespace fba
