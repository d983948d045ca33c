// Every real .bap file of the external corpus (../shared/corpus/bap, described in its SOURCES.md)
// reads with the shape SOURCES.md gives, the expected warnings and spot values taken from the
// files' text; each is reproduced byte for byte in its own dialect and round-trips through every
// dialect the writer offers. Skips cleanly without the corpus.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fba/bap_file.h"
#include "test_support.h"

namespace fba {
namespace {

struct Spot {
  size_t index;   // frame index in the file
  int bap;
  int32_t value;  // as written in the file
};

struct CorpusFile {
  std::string path;  // below corpus/bap/
  size_t frames;
  int64_t first_frame_number;
  int64_t last_frame_number;
  double fps;
  std::string version;
  std::string name;
  int mask_entries;
  bool trailing_blank;
  std::vector<std::pair<int, int>> active;  // BAP ranges masked in at least one frame
  int32_t largest_magnitude;                // largest |value| as written
  size_t distinct_masks;
  size_t empty_frames;
  std::vector<Spot> spots;
  std::string warning;  // the one expected warning (a substring), or empty for none
};

const std::vector<std::pair<int, int>> kVrengArms = {{32, 39}, {42, 47}, {69, 71}, {184, 186}};
const std::vector<std::pair<int, int>> kGretaNormal = {{32, 47}, {51, 71}, {87, 89}, {123, 180}};

// Shapes from SOURCES.md; spot values read off the files' value lines.
const std::vector<CorpusFile>& Files() {
  static const std::vector<CorpusFile> files = {
      // "0 4167 -298 5425 -6624 67744 ..." for BAPs 32, 33, 34, 35, 36.
      {"vreng/hi.bap", 49, 0, 48, 15, "3.2", "hello.bap", 186, false, kVrengArms, 97265, 4, 0,
       {{0, 32, 4167}, {0, 33, -298}, {0, 36, 67744}}, ""},
      {"vreng/bonjour_v32_296.bap", 49, 0, 48, 15, "3.2", "bonjour.bap", 296, false, kVrengArms, 97265, 4, 0,
       {{0, 32, 4167}, {0, 36, 67744}}, ""},
      // "0 3209 1707 3610 -5090 ..."
      {"vreng/bye.bap", 171, 0, 170, 15, "3.2", "bye.bap", 186, false, kVrengArms, 85072, 22, 2,
       {{0, 32, 3209}, {0, 33, 1707}, {0, 35, -5090}}, ""},
      // "0 -8726 -8726 8726 8726 " for BAPs 32, 33, 38, 39.
      {"vreng/clap.bap", 59, 0, 58, 30, "3.1", "clap", 186, true,
       {{32, 43}, {123, 124}, {127, 128}, {131, 134}, {139, 140}, {143, 146}, {155, 158}, {163, 164}, {167, 176},
        {179, 180}},
       166508, 8, 5, {{0, 32, -8726}, {0, 33, -8726}, {0, 38, 8726}, {0, 39, 8726}}, ""},
      {"vreng/yes.bap", 4, 0, 3, 10, "3.1", "yes.bap", 186, false, {{51, 51}}, 63000, 1, 0, {{0, 51, -63000}}, ""},
      // "18 -50000 -50000 50000 50000 -90 90" and "0 0 0 0 0 -0 -0".
      {"vreng/sit.bap", 19, 0, 18, 10, "3.2", "sit.bap", 186, false, {{4, 5}, {10, 11}, {181, 182}}, 50000, 1, 0,
       {{18, 4, -50000}, {18, 10, 50000}, {18, 181, -90}, {18, 182, 90}, {0, 181, 0}}, ""},
      {"vreng/pivot.bap", 19, 0, 18, 10, "3.2", "pivot.bap", 186, false, {{184, 184}}, 50000, 1, 0, {{0, 184, 0}}, ""},
      // "0 -2777 -2777 2777 2777 " for BAPs 32, 33, 38, 39.
      {"vreng/u_applause_1999_v32_296.bap", 50, 0, 49, 25, "3.2", "u_applause.TRK", 296, true, {{32, 43}}, 53086, 7,
       7, {{0, 32, -2777}, {0, 39, 2777}}, ""},
      // Frame 5: "5 -18136 -19452 355 -5650 ..." for BAPs 32, 33, 34, 35.
      {"greta/Salutation_1.bap", 163, 4, 166, 25, "2.1", "Salutation_1", 295, true,
       {{32, 47}, {51, 71}, {87, 89}, {124, 134}, {136, 146}, {148, 158}, {160, 180}}, 209224, 4, 2,
       {{1, 32, -18136}, {1, 33, -19452}, {1, 34, 355}, {1, 35, -5650}},
       ":1: header declares 1 frames, the file has 163"},
      {"greta/frame_normal.bap", 162, 4, 165, 25, "2.1", "1-Welcome_159", 295, true, kGretaNormal, 241514, 4, 1, {},
       ":1: header declares 1 frames, the file has 162"},
      {"greta/frame_incrementality.bap", 240, 3, 292, 25, "2.1", "1-Welcome_4170", 295, true, kGretaNormal, 222022,
       5, 64, {}, ":1: header declares 1 frames, the file has 240"},
  };
  return files;
}

std::string CorpusPath(const std::string& file) { return (testing::CorpusDir() / "bap" / file).string(); }

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

BapReadResult Read(const std::string& file, std::optional<BapAngleUnit> unit = std::nullopt) {
  BapReadOptions options;
  options.angle_unit = unit;
  auto r = ReadBapFile(CorpusPath(file), options);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? std::move(r).value() : BapReadResult{};
}

TEST(BapCorpus, EveryFileHasTheDocumentedShape) {
  FBA_REQUIRE_SHARED();
  for (const CorpusFile& c : Files()) {
    SCOPED_TRACE(c.path);
    const BapReadResult r = Read(c.path);  // values as written
    ASSERT_EQ(r.track.frames.size(), c.frames);
    EXPECT_EQ(r.track.frames.front().frame_number, c.first_frame_number);
    EXPECT_EQ(r.track.frames.back().frame_number, c.last_frame_number);
    EXPECT_EQ(r.track.fps, c.fps);
    EXPECT_EQ(r.track.name, c.name);
    EXPECT_EQ(r.layout.version, c.version);
    EXPECT_EQ(r.layout.mask_entries, c.mask_entries);
    EXPECT_EQ(r.layout.trailing_blank, c.trailing_blank);
    if (c.warning.empty()) {
      EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    } else {
      ASSERT_EQ(r.warnings.size(), 1u);
      EXPECT_NE(r.warnings[0].find(c.warning), std::string::npos) << r.warnings[0];
    }

    std::set<int> active, expected_active;
    std::set<std::string> masks;
    size_t empty = 0;
    int32_t largest = 0;
    for (const BapFrame& f : r.track.frames) {
      masks.insert(f.mask.to_string());
      empty += f.mask.none();
      for (int bap = 1; bap <= kNumBaps; ++bap) {
        if (!f.has(bap)) continue;
        active.insert(bap);
        largest = std::max(largest, std::abs(f.value(bap)));
      }
    }
    for (const auto& [first, last] : c.active)
      for (int b = first; b <= last; ++b) expected_active.insert(b);
    EXPECT_EQ(active, expected_active);
    EXPECT_EQ(largest, c.largest_magnitude);
    EXPECT_EQ(masks.size(), c.distinct_masks);
    EXPECT_EQ(empty, c.empty_frames);
    for (const Spot& s : c.spots) {
      ASSERT_TRUE(r.track.frames[s.index].has(s.bap)) << "frame " << s.index << " BAP " << s.bap;
      EXPECT_EQ(r.track.frames[s.index].value(s.bap), s.value) << "frame " << s.index << " BAP " << s.bap;
    }
  }
}

TEST(BapCorpus, UnitsFollowTheVersion) {
  FBA_REQUIRE_SHARED();
  // VREng's 3.2 files are in 100000 = 180 deg: sit.bap's knees at 50000 are 90 degrees. The
  // numbers stay as written; the unit is the track's.
  const BapReadResult sit = Read("vreng/sit.bap");
  EXPECT_EQ(sit.track.angle_unit, BapAngleUnit::kHalfTurn1e5);
  EXPECT_EQ(sit.track.frames[18].value(10), 50000);
  EXPECT_NEAR(BapDegrees(10, sit.track.frames[18].value(10), sit.track.angle_unit), 90.0, 1e-9);
  EXPECT_EQ(sit.track.frames[18].value(181), -90);
  // The 1999 file's opening pose is VREng 3.1 clap.bap's: 2777 half turns is 8724 in 1e-5 rad,
  // clap.bap has 8726 (5 degrees), fba-bap.md §7.3.
  const BapReadResult applause = Read("vreng/u_applause_1999_v32_296.bap");
  const BapReadResult clap = Read("vreng/clap.bap");
  EXPECT_EQ(clap.track.angle_unit, BapAngleUnit::kRadian1e5);
  EXPECT_EQ(applause.track.angle_unit, BapAngleUnit::kHalfTurn1e5);
  for (int bap : {32, 39}) {
    EXPECT_NEAR(BapRadians(applause.track, applause.track.frames[0], bap), BapRadians(clap.track, clap.track.frames[0], bap),
                3e-5);
  }
  // Greta writes rad * 100000 under version 2.1.
  const BapReadResult greta = Read("greta/Salutation_1.bap");
  EXPECT_EQ(greta.track.angle_unit, BapAngleUnit::kRadian1e5);
  EXPECT_EQ(greta.track.frames[1].value(32), -18136);
}

TEST(BapCorpus, HiAndBonjourGiveIdenticalFrames) {
  FBA_REQUIRE_SHARED();
  // hi.bap is bonjour_v32_296.bap with mask entries 187-296 removed (fba-bap.md §11 item 12).
  const BapReadResult hi = Read("vreng/hi.bap");
  const BapReadResult bonjour = Read("vreng/bonjour_v32_296.bap");
  EXPECT_EQ(hi.track.frames, bonjour.track.frames);
  EXPECT_EQ(hi.track.fps, bonjour.track.fps);
}

// The file's text as our writer spells it in the file's own layout: no comment lines, the true
// frame count in the header (Greta's says 1), "-0" written as "0".
std::string AsRewritten(const std::string& original, size_t frames) {
  std::istringstream in(original);
  std::string line, out;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      line = line.substr(0, line.rfind(' ') + 1) + std::to_string(frames);
      header = false;
    }
    std::string fixed;
    for (size_t pos = 0; pos < line.size();) {
      const size_t end = line.find(' ', pos);
      std::string token = line.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      fixed += token == "-0" ? "0" : token;
      if (end == std::string::npos) break;
      fixed += ' ';
      pos = end + 1;
    }
    out += fixed + "\n";
  }
  return out;
}

TEST(BapCorpus, EachFileIsReproducedInItsOwnDialect) {
  FBA_REQUIRE_SHARED();
  for (const CorpusFile& c : Files()) {
    SCOPED_TRACE(c.path);
    const BapReadResult r = Read(c.path);
    BapWriteOptions own;
    own.layout = r.layout;
    auto written = WriteBapText(r.track, own);
    ASSERT_TRUE(written.ok()) << written.status().message();
    EXPECT_TRUE(written->warnings.empty()) << written->warnings.front();
    // Byte for byte, rotations of the 3.2 files included.
    EXPECT_EQ(written->text, AsRewritten(Slurp(CorpusPath(c.path)), c.frames));
  }
}

TEST(BapCorpus, EveryDialectRoundTripsEveryFile) {
  FBA_REQUIRE_SHARED();
  for (const CorpusFile& c : Files()) {
    const BapReadResult r = Read(c.path);
    for (BapDialect d : {BapDialect::kCanonical, BapDialect::kVisage, BapDialect::kVreng, BapDialect::kGreta}) {
      SCOPED_TRACE(c.path + " as " + std::string(BapDialectName(d)));
      BapWriteOptions o;
      o.dialect = d;
      auto written = WriteBapText(r.track, o);
      ASSERT_TRUE(written.ok()) << written.status().message();
      auto back = ReadBapText(written->text);
      ASSERT_TRUE(back.ok()) << back.status().message();
      EXPECT_EQ(back->layout, LayoutForDialect(d, r.track));
      EXPECT_EQ(back->track.fps, r.track.fps);
      EXPECT_EQ(back->track.name, r.track.name);
      ASSERT_EQ(back->track.frames.size(), r.track.frames.size());
      if (back->track.angle_unit == r.track.angle_unit) {
        EXPECT_EQ(back->track.frames, r.track.frames);  // lossless
        continue;
      }
      // Converted: 1e-5 rad -> half turns (vreng) within 2 units of 1e-5 rad once converted
      // back; half turns -> 1e-5 rad (greta) exactly.
      const int tolerance = r.track.angle_unit == BapAngleUnit::kRadian1e5 ? 2 : 0;
      int worst = 0;
      for (size_t i = 0; i < r.track.frames.size(); ++i) {
        EXPECT_EQ(back->track.frames[i].mask, r.track.frames[i].mask);
        for (int bap = 1; bap <= kNumBaps; ++bap) {
          const auto again =
              ConvertBapValue(bap, back->track.frames[i].value(bap), back->track.angle_unit, r.track.angle_unit);
          ASSERT_TRUE(again.has_value());
          const int error = std::abs(*again - r.track.frames[i].value(bap));
          if (Bap(bap).kind != BapKind::kRotation) {
            EXPECT_EQ(error, 0) << bap;
          }
          worst = std::max(worst, error);
        }
      }
      EXPECT_LE(worst, tolerance);
    }
  }
}

}  // namespace
}  // namespace fba
