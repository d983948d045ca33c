// The committed size table (tools/data/bench_default.csv) against a fresh run of the default
// bench: any entry that got larger fails, with every difference listed; smaller entries pass
// with a note to regenerate the file. Also checks that the bench's numbers are the codec's own
// (recomputed here through the libraries) and that its inputs are the shipped ones.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

#include "csv_table.h"
#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/fap_file.h"
#include "fba/track_metrics.h"
#include "synthesis/synthesize.h"
#include "synthesis/timeline.h"
#include "test_support.h"

namespace fba {
namespace {

using testing::CsvTable;

constexpr const char* kRegenerate =
    "regenerate with: fba bench --no-render --no-timing --sizes-csv tools/data/bench_default.csv";

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// "bits" per (input, setting); nullopt for an n/a entry.
using SizeTable = std::map<std::pair<std::string, std::string>, std::optional<uint64_t>>;

SizeTable ToSizes(const CsvTable& csv) {
  SizeTable sizes;
  for (const auto& row : csv.rows) {
    const std::string& bits = row.at("bits");
    sizes[{row.at("input"), row.at("setting")}] =
        bits == "n/a" ? std::nullopt : std::optional<uint64_t>(std::stoull(bits));
  }
  return sizes;
}

// The default bench's size CSV, computed once for every test here.
const CsvTable& FreshSizes() {
  static const CsvTable table = [] {
    testing::TempDir tmp;
    const std::string path = tmp.file("sizes.csv");
    const auto r = testing::RunCli("bench --no-render --no-timing --sizes-csv '" + path + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    auto parsed = testing::ParseCsv(Slurp(path));
    EXPECT_TRUE(parsed.has_value()) << "unreadable size CSV";
    return parsed.value_or(CsvTable{});
  }();
  return table;
}

std::string Describe(const std::optional<uint64_t>& bits) { return bits ? std::to_string(*bits) + " bits" : "n/a"; }

TEST(BenchRegression, NoCommittedSizeGotLarger) {
  auto committed_csv = testing::ParseCsv(Slurp((testing::SourceDir() / "tools/data/bench_default.csv").string()));
  ASSERT_TRUE(committed_csv.has_value()) << "tools/data/bench_default.csv is missing or malformed; " << kRegenerate;
  const std::vector<std::string> expected_header = {"input", "setting", "frames", "bits", "bits_per_frame"};
  ASSERT_EQ(committed_csv->header, expected_header);
  ASSERT_EQ(FreshSizes().header, expected_header);
  const SizeTable committed = ToSizes(*committed_csv), fresh = ToSizes(FreshSizes());
  ASSERT_FALSE(committed.empty());

  std::ostringstream worse, better;
  for (const auto& [key, old_bits] : committed) {
    const std::string label = key.first + " / " + key.second + ": ";
    auto it = fresh.find(key);
    if (it == fresh.end()) {
      worse << "  " << label << "no longer measured (was " << Describe(old_bits) << ")\n";
      continue;
    }
    const std::optional<uint64_t>& new_bits = it->second;
    if (old_bits && (!new_bits || *new_bits > *old_bits))
      worse << "  " << label << Describe(old_bits) << " -> " << Describe(new_bits) << "\n";
    else if (new_bits && (!old_bits || *new_bits < *old_bits))
      better << "  " << label << Describe(old_bits) << " -> " << Describe(new_bits) << "\n";
  }
  for (const auto& [key, bits] : fresh)
    if (!committed.count(key)) better << "  " << key.first << " / " << key.second << ": new entry\n";
  EXPECT_TRUE(worse.str().empty()) << "sizes got worse than tools/data/bench_default.csv:\n"
                                   << worse.str() << "(if intended, " << kRegenerate << ")";
  if (!better.str().empty())
    std::cout << "note: sizes improved on tools/data/bench_default.csv:\n" << better.str() << kRegenerate << "\n";
}

// skip_static (on by default) never costs bits: every "qQ iP" row is at most its "noskip qQ iP"
// row, in the fresh run and in the committed table; on the input with holds it saves a lot.
TEST(BenchRegression, SkippingStaticFramesNeverCostsBits) {
  auto committed = testing::ParseCsv(Slurp((testing::SourceDir() / "tools/data/bench_default.csv").string()));
  ASSERT_TRUE(committed.has_value());
  for (const CsvTable* table : {&FreshSizes(), static_cast<const CsvTable*>(&*committed)}) {
    const SizeTable sizes = ToSizes(*table);
    int compared = 0;
    for (const auto& [key, bits] : sizes) {
      if (key.second.rfind("noskip ", 0) != 0) continue;
      const auto skipping = sizes.find({key.first, key.second.substr(7)});
      ASSERT_NE(skipping, sizes.end()) << key.first << " / " << key.second;
      ASSERT_EQ(skipping->second.has_value(), bits.has_value()) << key.first << " / " << key.second;
      if (!bits) continue;
      EXPECT_LE(*skipping->second, *bits) << key.first << " / " << key.second;
      ++compared;
    }
    EXPECT_GE(compared, 9 * 7);
    const auto held = sizes.at({"synth:holds", "q4 i1000"}), coded_all = sizes.at({"synth:holds", "noskip q4 i1000"});
    ASSERT_TRUE(held && coded_all);
    EXPECT_LT(*held * 10, *coded_all * 9) << "skipping saves less than 10 % on the holds";
  }
}

const std::map<std::string, std::string>* FindRow(const std::string& input, const std::string& setting) {
  for (const auto& row : FreshSizes().rows)
    if (row.at("input") == input && row.at("setting") == setting) return &row;
  return nullptr;
}

FapTrack SynthesizedArchetype(const std::string& name) {
  synthesis::EmotionRequest request;
  request.name = name;
  synthesis::SynthOptions options;
  options.seed = 1;
  options.track_name = "synth:" + name;
  auto track = synthesis::SynthesizeTimeline(synthesis::SingleEmotionTimeline(request, 4.0), options);
  EXPECT_TRUE(track.ok()) << track.status().message();
  return track.ok() ? *track : FapTrack{};
}

TEST(BenchRegression, RowsAreTheCodecsOwnSizes) {
  const FapTrack joy = SynthesizedArchetype("joy");
  ASSERT_EQ(joy.frames.size(), 100u);  // 4 s at 25 fps
  for (const auto& [setting, quant, period, ranges, skip] :
       {std::tuple{"q4 i25", 4, 25, codec::RangeChoice::kTight, true},
        std::tuple{"q1 i1000", 1, 1000, codec::RangeChoice::kTight, true},
        std::tuple{"noskip q1 i1000", 1, 1000, codec::RangeChoice::kTight, false},
        std::tuple{"naive q8", 8, 25, codec::RangeChoice::kFull, false}}) {
    codec::EncoderOptions options;
    options.fap_quant = quant;
    options.intra_period = period;
    options.ranges = ranges;
    options.skip_static = skip;
    auto stream = codec::EncodeTrack(joy, options);
    ASSERT_TRUE(stream.ok()) << stream.status().message();
    const auto* row = FindRow("synth:joy", setting);
    ASSERT_NE(row, nullptr) << setting;
    EXPECT_EQ(row->at("bits"), std::to_string(stream->bytes.size() * 8)) << setting;
    EXPECT_EQ(row->at("frames"), "100");
  }
  const auto* text = FindRow("synth:joy", "fap text");
  ASSERT_NE(text, nullptr);
  EXPECT_EQ(text->at("bits"), std::to_string(WriteFapText(joy).size() * 8));
}

TEST(BenchRegression, DemoInputIsTheShippedDataFile) {
  // The binary embeds tools/data/demo.fap; the bench's text baseline of it must be the file's.
  auto shipped = ReadFapFile((testing::SourceDir() / "tools/data/demo.fap").string());
  ASSERT_TRUE(shipped.ok()) << shipped.status().message();
  EXPECT_TRUE(shipped->warnings.empty());
  const auto* text = FindRow("demo.fap", "fap text");
  ASSERT_NE(text, nullptr);
  EXPECT_EQ(text->at("frames"), std::to_string(shipped->track.frames.size()));
  EXPECT_EQ(text->at("bits"), std::to_string(WriteFapText(shipped->track).size() * 8));
}

// The quant_bound column's promise, FAP by FAP: closed-loop quantisation to the nearest level
// never strays more than floor(QP_i * fap_quant / 2) from the input.
TEST(BenchRegression, EveryFapStaysWithinItsQuantiserBound) {
  synthesis::SynthOptions synth;
  auto mixed = synthesis::SynthesizeTimeline(synthesis::DefaultMixedTimeline(), synth);
  ASSERT_TRUE(mixed.ok()) << mixed.status().message();
  for (int quant : {0, 1, 3, 8, 31})
    for (int period : {25, 1000}) {
      codec::EncoderOptions options;
      options.fap_quant = quant;
      options.intra_period = period;
      auto stream = codec::EncodeTrack(*mixed, options);
      ASSERT_TRUE(stream.ok()) << stream.status().message();
      codec::DecoderOptions decoder;
      decoder.lr_copy = false;
      const codec::DecodeResult decoded = codec::DecodeStream(stream->bytes, decoder);
      ASSERT_TRUE(decoded.error.ok()) << decoded.error.message();
      const TrackError e = CompareTracks(*mixed, decoded.track);
      ASSERT_EQ(e.frames_compared, mixed->frames.size());
      for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
        const FapError& f = e.per_fap[static_cast<size_t>(n - 1)];
        if (!f.active) continue;
        EXPECT_LE(f.max_abs, Fap(n).qp * quant / 2) << "FAP " << n << " quant " << quant << " period " << period;
      }
      if (quant == 0) {
        EXPECT_TRUE(e.identical());
      }
    }
}

}  // namespace
}  // namespace fba
