// Every command that writes keeps a FIFO a FIFO and a symlink a symlink (issue 18): encode,
// decode, render (Y4M and MP4), synth and bench --csv/--plot, each into a FIFO read by a
// thread, through a symlink to a regular file, and into a regular file, which is still
// replaced atomically (a new inode, the old mode, no temporary file left).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <ostream>
#include <string>

#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "output_test_util.h"
#include "test_support.h"

namespace fba {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

std::string Q(const std::string& s) { return "'" + s + "'"; }

using testing::Lstat;
using testing::Slurp;

// A command line with OUT where the output goes, and what its output must look like.
struct Writer {
  std::string name;
  std::string args;                     // "... OUT ..."
  std::string ext;                      // output file extension
  bool (*looks_right)(const std::string& bytes);
};

// gtest prints a parameter by name, not as raw bytes in ctest's test list.
void PrintTo(const Writer& writer, std::ostream* os) { *os << writer.name; }

std::string WithOut(const std::string& args, const std::string& out) {
  std::string s = args;
  s.replace(s.find("OUT"), 3, Q(out));
  return s;
}

class OutputKinds : public ::testing::TestWithParam<Writer> {
 protected:
  void SetUp() override {
    // Inputs made without running fba: a small moving track, and a committed stream.
    in_fap_ = tmp_.file("in.fap");
    in_fba_ = (testing::SourceDir() / "conformance" / "vectors" / "quant_1.fba").string();
    FapTrack track;
    for (int i = 0; i < 10; ++i) {
      FapFrame f;
      f.frame_number = i;
      f.set(3, 40 * i);
      f.set(19, 100 * (i % 3));
      f.set(31, -20 * i);
      track.frames.push_back(f);
    }
    ASSERT_TRUE(WriteFileAtomic(in_fap_, WriteFapText(track)).ok());
  }
  std::string Args(const std::string& out) const {
    std::string a = WithOut(GetParam().args, out);
    for (const auto& [key, value] : {std::pair{std::string("IN.fap"), in_fap_}, {std::string("IN.fba"), in_fba_}}) {
      const size_t at = a.find(key);
      if (at != std::string::npos) a.replace(at, key.size(), Q(value));
    }
    return a;
  }
  testing::TempDir tmp_;
  std::string in_fap_, in_fba_;
};

TEST_P(OutputKinds, IntoAFifo) {
  const std::string fifo = tmp_.file("out_fifo" + GetParam().ext);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  testing::FifoReader reader(fifo);
  const auto r = RunCli(Args(fifo));
  const std::string got = reader.Join();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(S_ISFIFO(Lstat(fifo).st_mode)) << "the FIFO was replaced";
  EXPECT_TRUE(GetParam().looks_right(got)) << got.substr(0, 80);
}

TEST_P(OutputKinds, ThroughASymlink) {
  const std::string target = tmp_.file("target" + GetParam().ext), link = tmp_.file("link" + GetParam().ext);
  ASSERT_TRUE(WriteFileAtomic(target, "old").ok());
  fs::create_symlink(target, link);
  const auto r = RunCli(Args(link));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(S_ISLNK(Lstat(link).st_mode)) << "the symlink was replaced";
  EXPECT_EQ(fs::read_symlink(link), target);
  EXPECT_TRUE(GetParam().looks_right(Slurp(target)));
}

TEST_P(OutputKinds, RegularFileIsReplacedAtomically) {
  const std::string file = tmp_.file("plain" + GetParam().ext);
  ASSERT_TRUE(WriteFileAtomic(file, "old").ok());
  ASSERT_EQ(::chmod(file.c_str(), 0640), 0);
  const ino_t before = Lstat(file).st_ino;
  const size_t entries = static_cast<size_t>(std::distance(fs::directory_iterator(tmp_.path()), {}));
  const auto r = RunCli(Args(file));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const struct stat after = Lstat(file);
  EXPECT_TRUE(S_ISREG(after.st_mode));
  EXPECT_NE(after.st_ino, before) << "written in place, not renamed over";
  EXPECT_EQ(after.st_mode & 07777, 0640u);
  EXPECT_TRUE(GetParam().looks_right(Slurp(file)));
  EXPECT_EQ(static_cast<size_t>(std::distance(fs::directory_iterator(tmp_.path()), {})), entries)
      << "a temporary file was left";
}

bool IsFap(const std::string& b) { return b.rfind("2.1 ", 0) == 0 && b.size() > 200 && b.back() == '\n'; }
bool IsFba(const std::string& b) {
  return b.size() > 8 && b.compare(0, 4, std::string("\x00\x00\x01\xBA", 4)) == 0 &&
         b.compare(b.size() - 4, 4, std::string("\x00\x00\x01\xB1", 4)) == 0;
}
bool IsY4m(const std::string& b) {
  size_t frames = 0;
  for (size_t at = b.find("FRAME\n"); at != std::string::npos; at = b.find("FRAME\n", at + 1)) ++frames;
  return b.rfind("YUV4MPEG2 W64 H64 ", 0) == 0 && frames == 3 && b.size() == b.find('\n') + 1 + 3 * (6 + 64 * 64 * 3 / 2);
}
bool IsMp4(const std::string& b) { return b.size() > 100 && b.compare(4, 4, "ftyp") == 0 && b.find("mdat") != std::string::npos; }
bool IsCsv(const std::string& b) { return b.rfind("input,setting,", 0) == 0 && b.find("q1 i25") != std::string::npos; }
bool IsSvg(const std::string& b) { return b.find("<svg") != std::string::npos && b.find("</svg>") != std::string::npos; }

const Writer kWriters[] = {
    {"encode", "encode IN.fap -o OUT", ".fba", IsFba},
    {"decode", "decode IN.fba -o OUT", ".fap", IsFap},
    {"synth", "synth --emotion fear -d 0.4 -o OUT", ".fap", IsFap},
    {"render_y4m", "render IN.fap -o OUT --size 64x64 --frames 3", ".y4m", IsY4m},
    {"render_mp4", "render IN.fap -o OUT --size 64x64 --frames 3", ".mp4", IsMp4},
    {"bench_csv", "bench -i IN.fap -q 1 --intra 25 --no-render --no-timing --csv OUT", ".csv", IsCsv},
    {"bench_plot", "bench -i IN.fap -q 1 --intra 25 --no-render --no-timing --plot OUT", ".svg", IsSvg},
};

INSTANTIATE_TEST_SUITE_P(Commands, OutputKinds, ::testing::ValuesIn(kWriters),
                         [](const ::testing::TestParamInfo<Writer>& info) { return info.param.name; });

TEST(OutputKindsDevice, DecodeToDevNullKeepsTheDevice) {
  // The plan first (the same rule fba uses): were /dev/null ever to be replaced, root would get
  // a regular file there.
  auto plan = PlanOutput("/dev/null");
  ASSERT_TRUE(plan.ok());
  ASSERT_FALSE(plan->replace);
  testing::TempDir tmp;
  ASSERT_EQ(RunCli("synth --emotion joy -d 0.2 -o " + Q(tmp.file("in.fap"))).exit_code, 0);
  for (const std::string cmd : {"synth --emotion joy -d 0.2 -o /dev/null", "encode IN -o /dev/null"}) {
    std::string args = cmd;
    if (args.find("IN") != std::string::npos) args.replace(args.find("IN"), 2, Q(tmp.file("in.fap")));
    const auto r = RunCli(args);
    EXPECT_EQ(r.exit_code, 0) << cmd << ": " << r.err;
    EXPECT_TRUE(S_ISCHR(Lstat("/dev/null").st_mode)) << cmd;
  }
}

}  // namespace
}  // namespace fba
