// The codec on the real-data corpus (skipped without ../shared/corpus): lossless round trips,
// the quantiser error bound, and conformance/bitrate.csv, whose entries may only improve.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "codec/decoder.h"
#include "codec_test_util.h"
#include "codec/encoder.h"
#include "fba/bap_file.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "test_support.h"
#include <zlib.h>

namespace fba::codec {
namespace {

std::vector<std::filesystem::path> CorpusFaps() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(fba::testing::CorpusDir() / "fap"))
    if (e.path().extension() == ".fap") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string CorpusName(const std::filesystem::path& p) {
  return std::filesystem::relative(p, fba::testing::CorpusDir() / "fap").generic_string();
}

// |value| <= 1860 at every intra frame and per-frame changes <= 1860 suffice for lossless.
TEST(Corpus, LosslessOrAClearRangeError) {
  FBA_REQUIRE_SHARED();
  int lossless = 0;
  for (const auto& path : CorpusFaps()) {
    SCOPED_TRACE(path.string());
    auto read = ReadFapFile(path.string());
    ASSERT_TRUE(read.ok()) << read.status().message();
    if (read->track.frames.empty()) continue;
    EncoderOptions opt;
    opt.fap_quant = 0;
    opt.source_name = CorpusName(path);
    auto enc = EncodeTrack(read->track, opt);
    if (!enc.ok()) {
      EXPECT_EQ(enc.status().code(), StatusCode::kOutOfRange);
      EXPECT_NE(enc.status().message().find(": frame "), std::string::npos) << enc.status().message();
      EXPECT_NE(enc.status().message().find(" value "), std::string::npos) << enc.status().message();
      continue;
    }
    // The decoder's default track holds FAPs that leave the mask (TrackOutputOptions).
    const DecodeResult dec = DecodeStream(enc->bytes, {.lr_copy = false});
    ASSERT_TRUE(dec.error.ok()) << dec.error.message();
    ASSERT_EQ(dec.track.frames.size(), read->track.frames.size());
    const FapTrack held = codec::testing::WithHeldValues(read->track);
    for (size_t i = 0; i < dec.track.frames.size(); ++i) {
      FapFrame want = held.frames[i];
      want.frame_number = static_cast<int64_t>(i);
      ASSERT_EQ(dec.track.frames[i], want) << "frame " << i;
    }
    ++lossless;
  }
  EXPECT_GE(lossless, 10);
}

TEST(Corpus, QuantisationErrorIsBounded) {
  FBA_REQUIRE_SHARED();
  for (const auto& path : CorpusFaps()) {
    auto read = ReadFapFile(path.string());
    ASSERT_TRUE(read.ok());
    if (read->track.frames.empty()) continue;
    for (int q : {1, 4, 8, 31}) {
      SCOPED_TRACE(path.string() + " q " + std::to_string(q));
      EncoderOptions opt;
      opt.fap_quant = q;
      auto enc = EncodeTrack(read->track, opt);
      ASSERT_TRUE(enc.ok()) << enc.status().message();
      // Every frame, the ones skip_static skipped included (they hold the frame before them).
      const DecodeResult dec = DecodeStream(enc->bytes, {.output = {.hold_explicit = false}});
      ASSERT_TRUE(dec.error.ok()) << dec.error.message();
      ASSERT_EQ(dec.track.frames.size(), read->track.frames.size());
      for (size_t i = 0; i < dec.track.frames.size(); ++i) {
        const FapFrame& x = read->track.frames[i];
        for (int fap = kFirstLowLevelFap; fap <= kNumFaps; ++fap) {
          if (!x.has(fap)) continue;
          const int64_t err = std::llabs(int64_t{dec.track.frames[i].value(fap)} - x.value(fap));
          ASSERT_LE(err, int64_t{Fap(fap).qp} * q / 2) << "frame " << i << " FAP " << fap;
        }
        if (x.has(1)) {
          ASSERT_EQ(dec.track.frames[i].viseme.select1, x.viseme.select1);
        }
      }
    }
  }
}

uint64_t Zlib9Bits(const std::string& text) {
  uLongf size = compressBound(static_cast<uLong>(text.size()));
  std::vector<uint8_t> out(size);
  EXPECT_EQ(compress2(out.data(), &size, reinterpret_cast<const Bytef*>(text.data()), static_cast<uLong>(text.size()), 9),
            Z_OK);
  return static_cast<uint64_t>(size) * 8;
}

// conformance/bitrate.csv: "file,quant,frames,bits,bits_per_frame,bits_no_skip,
// bits_per_frame_no_skip,zlib9_text_bits" at intra period 1000, the default encoder options
// (skip_static on) and the same with every frame coded. .fap rows (names relative to the
// corpus' fap/) are face streams at fap_quant = quant; .bap rows (relative to bap/) body-only
// streams at bap_quant = quant with the reference step table, and the bits of the file's own
// text through zlib -9. Recomputed here; an entry may improve, never get worse, and skipping is
// never more than coding every frame.
TEST(Corpus, BitrateNeverGetsWorse) {
  FBA_REQUIRE_SHARED();
  std::ifstream in(fba::testing::SourceDir() / "conformance" / "bitrate.csv");
  ASSERT_TRUE(in) << "conformance/bitrate.csv missing";
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "file,quant,frames,bits,bits_per_frame,bits_no_skip,bits_per_frame_no_skip,zlib9_text_bits");
  std::map<std::pair<std::string, int>, std::string> committed;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string file, quant, frames, bits, bpf, bits_no_skip;
    std::getline(row, file, ',');
    std::getline(row, quant, ',');
    std::getline(row, frames, ',');
    std::getline(row, bits, ',');
    std::getline(row, bpf, ',');
    std::getline(row, bits_no_skip, ',');
    if (bits != "error") {
      EXPECT_LE(std::stoull(bits), std::stoull(bits_no_skip)) << file << " q " << quant << ": skipping cost bits";
    }
    committed[{file, std::stoi(quant)}] = bits;
  }
  ASSERT_FALSE(committed.empty());
  int checked = 0, body_checked = 0;
  for (const auto& [key, bits] : committed) {
    SCOPED_TRACE(key.first + " q " + std::to_string(key.second));
    if (std::filesystem::path(key.first).extension() == ".bap") {
      auto read = ReadBapFile((fba::testing::CorpusDir() / "bap" / key.first).string());
      ASSERT_TRUE(read.ok()) << read.status().message();
      EncoderOptions opt;
      opt.bap_quant = key.second;
      opt.intra_period = 1000;
      auto enc = EncodeBodyTrack(read->track, opt);
      if (bits == "error") continue;
      ASSERT_TRUE(enc.ok()) << enc.status().message();
      EXPECT_LE(enc->bytes.size() * 8, std::stoull(bits)) << "bitrate got worse";
      opt.skip_static = false;
      auto unskipped = EncodeBodyTrack(read->track, opt);
      ASSERT_TRUE(unskipped.ok());
      EXPECT_LE(enc->bytes.size(), unskipped->bytes.size()) << "skipping static frames cost bits";
      ++body_checked;
      continue;
    }
    auto read = ReadFapFile((fba::testing::CorpusDir() / "fap" / key.first).string());
    ASSERT_TRUE(read.ok()) << read.status().message();
    EncoderOptions opt;
    opt.fap_quant = key.second;
    opt.intra_period = 1000;
    auto enc = EncodeTrack(read->track, opt);
    if (bits == "error") continue;  // was out of range: may now work, cannot get worse
    ASSERT_TRUE(enc.ok()) << enc.status().message();
    EXPECT_LE(enc->bytes.size() * 8, std::stoull(bits)) << "bitrate got worse";
    opt.skip_static = false;
    auto unskipped = EncodeTrack(read->track, opt);
    ASSERT_TRUE(unskipped.ok());
    EXPECT_LE(enc->bytes.size(), unskipped->bytes.size()) << "skipping static frames cost bits";
    ++checked;
  }
  EXPECT_GT(checked, 50);
  EXPECT_GE(body_checked, 40);  // 11 files at bap_quant 1, 4, 8, 31
}

// Issue 20: at bap_quant 4 every VREng file's body stream is at least 2x smaller than zlib -9 of
// its .bap text (both measured afresh, and the committed rows say the same), except where no
// valid stream can be: the start and end codes (64 bits) and the four min/max sets the first
// intra plane must send (4 x (83 markers + 5 bits per masked BAP), fba-bap.md §2.1, §2.4) are a
// floor no encoder goes under, and for vreng/yes.bap (4 frames, one BAP: floor 416 bits, zlib
// 528) half of zlib is below it.
TEST(Corpus, VrengBodyStreamsAreHalfOfZlibAtBapQuant4) {
  FBA_REQUIRE_SHARED();
  int files = 0, at_floor = 0;
  for (const auto& e : std::filesystem::directory_iterator(fba::testing::CorpusDir() / "bap" / "vreng")) {
    if (e.path().extension() != ".bap") continue;
    SCOPED_TRACE(e.path().filename().string());
    auto text = ReadWholeFile(e.path().string());
    ASSERT_TRUE(text.ok());
    auto read = ReadBapText(*text);
    ASSERT_TRUE(read.ok()) << read.status().message();
    EncoderOptions opt;
    opt.bap_quant = 4;
    auto enc = EncodeBodyTrack(read->track, opt);
    ASSERT_TRUE(enc.ok()) << enc.status().message();
    const uint64_t bits = enc->bytes.size() * 8, zlib = Zlib9Bits(*text);
    const uint64_t floor = 64 + 4 * (83 + 5 * read->track.frames.front().mask.count());
    if (2 * floor > zlib) {
      ++at_floor;
      EXPECT_LE(bits, floor + 240) << "near the floor, " << bits << " bits";  // a few planes of a few bits
      continue;
    }
    EXPECT_LE(2 * bits, zlib) << bits << " bits, zlib -9 " << zlib;
    ++files;
  }
  EXPECT_GE(files, 7);
  EXPECT_LE(at_floor, 1);
}

}  // namespace
}  // namespace fba::codec
