// Every real .fap file of the external corpus (../shared/corpus/fap, described in its
// SOURCES.md) is read with the right shape, spot values taken from the files' text, and
// round-trips through the writer. Skips cleanly without the corpus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "fba/fap_file.h"
#include "test_support.h"

namespace fba {
namespace {

struct Spot {
  size_t index;  // frame index in the file
  int fap;
  int32_t value;
};

struct CorpusFile {
  std::string path;  // below corpus/fap/
  size_t frames;
  int64_t first_frame_number;
  int64_t last_frame_number;
  double fps;
  std::string version;
  std::string name;
  bool headerless;
  size_t distinct_masks;
  std::vector<int> faps_of_first_frame;  // spot-checked mask bits of frame 0 (set)
  std::vector<Spot> spots;
  std::vector<std::string> warnings;  // substrings, in order; empty = no warnings at all
};

const std::string kXfaceName = "C:\\Users\\balci\\Work\\FACE\\exml2fap\\files\\TempFile";

// Values below were read off the files' value lines (frame number first, then the masked
// FAPs in order).
const std::vector<CorpusFile>& Files() {
  static const std::vector<CorpusFile> files = {
      // "54 70 -84 -14 50 50 ..." and FAP 48..50 = 761 -3185 -1321 on that line.
      {"xface/anger.fap", 108, 0, 107, 25, "2.1", kXfaceName, false, 1, {3, 20, 23, 48, 63},
       {{54, 3, 70}, {54, 4, -84}, {54, 19, -100}, {54, 25, -1073}, {54, 48, 761}, {54, 49, -3185}, {1, 4, 8}},
       {}},
      {"xface/anger_lf.fap", 108, 0, 107, 25, "2.1", kXfaceName, false, 1, {3, 63}, {{54, 50, -1321}}, {}},
      {"xface/test_lf.fap", 43, 0, 42, 25, "2.1", kXfaceName, false, 1, {3}, {{21, 3, 18}, {21, 4, -78}}, {}},
      {"xface/beg.fap", 107, 0, 106, 25, "2.1", kXfaceName, false, 2, {3}, {{53, 3, 60}, {53, 4, 17}}, {}},
      {"xface/disgust.fap", 107, 0, 106, 25, "2.1", kXfaceName, false, 2, {3}, {{53, 4, -183}}, {}},
      {"xface/fear.fap", 107, 0, 106, 25, "2.1", kXfaceName, false, 1, {3, 21}, {{53, 3, 460}, {53, 5, -494}}, {}},
      {"xface/happy-for.fap", 107, 0, 106, 25, "2.1", kXfaceName, false, 2, {3}, {{53, 6, 50}}, {}},
      {"xface/hate.fap", 107, 0, 106, 25, "2.1", kXfaceName, false, 3, {3}, {{53, 3, 60}}, {}},
      {"xface/joy.fap", 108, 0, 107, 25, "2.1", kXfaceName, false, 1, {3, 24}, {{54, 5, -14}}, {}},
      {"xface/pride.fap", 107, 0, 106, 25, "2.1", kXfaceName, false, 2, {3}, {{53, 3, 110}, {53, 5, -44}}, {}},
      {"greta-java/1-Welcome_1.fap", 1, 0, 0, 25, "2.1", "1-Welcome_1.fap", false, 1, {1}, {},
       {":2: 69-entry mask line", ":3: FAP 1/2 given as a single value"}},
      // "0 73 -43 -362 52 52 ..." for FAPs 3, 4, 5, 6, 7.
      {"greta-java/AU_Interpolation_2.fap", 1, 0, 0, 25, "2.1", "AU Interpolation_2.fap", false, 1, {3, 13, 16, 41, 63},
       {{0, 3, 73}, {0, 4, -43}, {0, 5, -362}, {0, 7, 52}}, {":2: 69-entry mask line"}},
      {"greta-java/AU_Interpolation_1111.fap", 1, 0, 0, 25, "2.1", "AU Interpolation_1111.fap", false, 1,
       {19, 22}, {{0, 19, 0}}, {":2: 69-entry mask line"}},
      // "0 626 626 133 133": top eyelids closed more than the bottom ones.
      {"greta-java/AU_Interpolation_1131.fap", 1, 0, 0, 25, "2.1", "AU Interpolation_1131.fap", false, 1,
       {19, 20, 21, 22}, {{0, 19, 626}, {0, 20, 626}, {0, 21, 133}, {0, 22, 133}}, {":2: 69-entry mask line"}},
      // "204 184 -41 -341 ..." and frame 3 has eyeball yaw 7250 (FAP 23, 24).
      {"greta-cpp/bari21_1.fap", 408, 0, 407, 25, "2.1", "C:\\code\\OOGreta\\Debug\\input\\bari21_1", false, 6,
       {3, 13}, {{204, 3, 184}, {204, 5, -341}, {3, 23, 7250}, {3, 25, 2427}}, {}},
      {"greta-cpp/empty.fap", 1, 0, 0, 25, "2.1", "empty", false, 1, {}, {}, {}},
      // "27 500 500 100 -100 0 0 100 100" for FAPs 19..26, frames numbered from 1.
      {"vreng/eyes.fap", 52, 1, 52, 2, "2.0", "eyes.fap", false, 1, {19, 26},
       {{26, 19, 500}, {26, 22, -100}, {26, 26, 100}}, {}},
      // Tab-separated: "84\t-14\t36\t28\t-84 ..." for FAPs 3, 4, 5, 6.
      {"vreng/jag.fap", 169, 0, 168, 5, "2.0", "jag", false, 1, {3, 68},
       {{84, 3, -14}, {84, 4, 36}, {84, 5, 28}, {84, 6, -84}}, {}},
      {"catalan/S135_surp.fap", 35, 0, 34, 10, "2.1", "S135_surpFAPs.txt.fap", false, 1, {31, 38, 51, 60},
       {{17, 31, 126}, {17, 32, 158}, {0, 31, 0}}, {}},
      {"catalan/S102_dis.fap", 15, 0, 14, 10, "2.1", "S102_disFAPs.txt.fap", false, 1, {31}, {{7, 31, -83}}, {}},
      {"catalan/S136_anger.fap", 10, 0, 9, 10, "2.1", "S136_angerFAPs.txt.fap", false, 1, {31}, {{5, 33, -171}}, {}},
      // "25 127 -24 -188 22 22 -24 25 ..." after the mask switch.
      {"semaine/semaine_example2.fap", 50, 0, 49, 25, "2.1", "", true, 2, {3, 68},
       {{25, 3, 127}, {25, 5, -188}, {25, 9, 25}}, {":1: no header line"}},
      // Label line "960", then frames at 1720, 1760, 1800 ms; FAP 23 = 31, 17, 7.
      {"semaine/semaine_example3_2008.fap", 3, 1720, 1800, 25, "2.1", "960", true, 1, {3, 68},
       {{0, 23, 31}, {1, 23, 17}, {2, 23, 7}, {0, 25, -26}}, {":1: no header line", ":1: lone integer 960"}},
  };
  return files;
}

std::filesystem::path FapDir() { return testing::CorpusDir() / "fap"; }

class FapCorpus : public ::testing::TestWithParam<CorpusFile> {};

TEST_P(FapCorpus, ReadsWithTheRightShapeAndValues) {
  FBA_REQUIRE_SHARED();
  const CorpusFile& c = GetParam();
  const std::string path = (FapDir() / c.path).string();
  auto read = ReadFapFile(path);
  ASSERT_TRUE(read.ok()) << read.status().message();
  const FapTrack& t = read->track;
  EXPECT_EQ(t.frames.size(), c.frames);
  EXPECT_EQ(t.fps, c.fps);
  EXPECT_EQ(t.version, c.version);
  EXPECT_EQ(t.name, c.name);
  EXPECT_EQ(read->headerless, c.headerless);
  if (!c.headerless) {
    EXPECT_EQ(read->declared_frames, static_cast<int64_t>(c.frames));
  }
  ASSERT_FALSE(t.frames.empty());
  EXPECT_EQ(t.frames.front().frame_number, c.first_frame_number);
  EXPECT_EQ(t.frames.back().frame_number, c.last_frame_number);

  std::set<std::string> masks;
  for (const FapFrame& f : t.frames) masks.insert(f.mask.to_string());
  EXPECT_EQ(masks.size(), c.distinct_masks);
  for (int fap : c.faps_of_first_frame) EXPECT_TRUE(t.frames[0].has(fap)) << "FAP " << fap;
  if (c.faps_of_first_frame.empty()) {
    EXPECT_EQ(t.frames[0].mask.count(), 0u);
  }
  for (const Spot& s : c.spots) {
    ASSERT_LT(s.index, t.frames.size());
    EXPECT_TRUE(t.frames[s.index].has(s.fap)) << "frame " << s.index << " FAP " << s.fap;
    EXPECT_EQ(t.frames[s.index].value(s.fap), s.value) << "frame " << s.index << " FAP " << s.fap;
  }

  ASSERT_EQ(read->warnings.size(), c.warnings.size());
  for (size_t i = 0; i < c.warnings.size(); ++i) {
    EXPECT_EQ(read->warnings[i].find(path + c.warnings[i]), 0u) << read->warnings[i];
  }
}

TEST_P(FapCorpus, RoundTripsThroughTheWriter) {
  FBA_REQUIRE_SHARED();
  auto first = ReadFapFile((FapDir() / GetParam().path).string());
  ASSERT_TRUE(first.ok()) << first.status().message();
  const std::string text = WriteFapText(first->track);
  auto second = ReadFapText(text);
  ASSERT_TRUE(second.ok()) << second.status().message();
  FapTrack expected = first->track;
  expected.version = "2.1";  // the writer always writes canonical 2.1
  expected.name = FapHeaderName(expected.name);  // one short token
  EXPECT_EQ(second->track, expected);
  EXPECT_TRUE(second->warnings.empty());
  EXPECT_EQ(WriteFapText(second->track), text);
}

std::string CaseName(const ::testing::TestParamInfo<CorpusFile>& info) {
  std::string name = info.param.path;
  std::replace_if(name.begin(), name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllFiles, FapCorpus, ::testing::ValuesIn(Files()), CaseName);

TEST(FapCorpusSet, EveryCorpusFileIsListed) {
  FBA_REQUIRE_SHARED();
  std::set<std::string> listed;
  for (const CorpusFile& c : Files()) listed.insert(c.path);
  for (const auto& entry : std::filesystem::recursive_directory_iterator(FapDir())) {
    if (entry.path().extension() != ".fap") continue;
    EXPECT_TRUE(listed.count(std::filesystem::relative(entry.path(), FapDir()).string()))
        << entry.path() << " has no expectations";
  }
}

TEST(FapCorpusSet, LineEndingsDoNotMatterAndTestIsAPrefixOfAnger) {
  FBA_REQUIRE_SHARED();
  auto crlf = ReadFapFile((FapDir() / "xface/anger.fap").string());
  auto lf = ReadFapFile((FapDir() / "xface/anger_lf.fap").string());
  auto prefix = ReadFapFile((FapDir() / "xface/test_lf.fap").string());
  ASSERT_TRUE(crlf.ok() && lf.ok() && prefix.ok());
  EXPECT_EQ(crlf->track, lf->track);
  ASSERT_EQ(prefix->track.frames.size(), 43u);
  for (size_t i = 0; i < 43; ++i) EXPECT_EQ(prefix->track.frames[i], crlf->track.frames[i]) << "frame " << i;
}

TEST(FapCorpusSet, HeadRotationsOfJagReachAbout56000) {
  FBA_REQUIRE_SHARED();
  auto jag = ReadFapFile((FapDir() / "vreng/jag.fap").string());
  ASSERT_TRUE(jag.ok());
  int32_t max_yaw = 0;
  for (const FapFrame& f : jag->track.frames) max_yaw = std::max(max_yaw, f.value(49));
  EXPECT_EQ(max_yaw, 56298);
}

}  // namespace
}  // namespace fba
