// The output rule of fba/file_io.h (issue 18): regular and new files are replaced atomically
// (temporary file + rename); FIFOs, devices and symlinks are written in place and stay what
// they were.
#include "fba/file_io.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "output_test_util.h"
#include "test_support.h"

namespace fba {
namespace {

namespace fs = std::filesystem;

using testing::Lstat;
using testing::Slurp;

size_t EntriesIn(const fs::path& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(OutputRule, PlansByWhatThePathIs) {
  testing::TempDir tmp;
  const std::string file = tmp.file("f.txt"), fifo = tmp.file("p"), link = tmp.file("l");
  ASSERT_TRUE(WriteFileAtomic(file, "x").ok());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  fs::create_symlink(file, link);
  auto fresh = PlanOutput(tmp.file("new.txt"));
  ASSERT_TRUE(fresh.ok());
  EXPECT_TRUE(fresh->replace);
  EXPECT_EQ(fs::path(fresh->write_path).parent_path(), tmp.path());  // same file system: rename works
  auto regular = PlanOutput(file);
  ASSERT_TRUE(regular.ok());
  EXPECT_TRUE(regular->replace && regular->regular);
  auto in_fifo = PlanOutput(fifo);
  ASSERT_TRUE(in_fifo.ok());
  EXPECT_FALSE(in_fifo->replace);
  EXPECT_FALSE(in_fifo->regular);
  EXPECT_EQ(in_fifo->write_path, fifo);
  auto in_link = PlanOutput(link);
  ASSERT_TRUE(in_link.ok());
  EXPECT_FALSE(in_link->replace);
  EXPECT_TRUE(in_link->regular);  // its target is a file
  auto device = PlanOutput("/dev/null");
  ASSERT_TRUE(device.ok());
  EXPECT_FALSE(device->replace);
  EXPECT_FALSE(device->regular);
  auto folder = PlanOutput(tmp.path().string());
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.status().message().find("is a folder"), std::string::npos);
}

TEST(OutputRule, RegularFilesAreReplacedByRenameKeepingTheirMode) {
  testing::TempDir tmp;
  const std::string file = tmp.file("out.fap");
  ASSERT_TRUE(WriteFileAtomic(file, "old").ok());
  ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
  const ino_t before = Lstat(file).st_ino;
  ASSERT_TRUE(WriteFileAtomic(file, "new contents").ok());
  const struct stat after = Lstat(file);
  EXPECT_NE(after.st_ino, before) << "written in place, not replaced";
  EXPECT_TRUE(S_ISREG(after.st_mode));
  EXPECT_EQ(after.st_mode & 07777, 0600u);
  EXPECT_EQ(Slurp(file), "new contents");
  EXPECT_EQ(EntriesIn(tmp.path()), 1u);  // no temporary file left
}

TEST(OutputRule, AnOutputNotCommittedLeavesTheOldFile) {
  testing::TempDir tmp;
  const std::string file = tmp.file("out.fba");
  ASSERT_TRUE(WriteFileAtomic(file, "complete").ok());
  {
    auto out = OutputFile::Open(file);
    ASSERT_TRUE(out.ok());
    EXPECT_FALSE(out->in_place());
    ASSERT_TRUE(out->Write("half").ok());
  }  // the command failed
  EXPECT_EQ(Slurp(file), "complete");
  EXPECT_EQ(EntriesIn(tmp.path()), 1u);
}

TEST(OutputRule, SymlinksStaySymlinksAndTheirTargetGetsTheBytes) {
  testing::TempDir tmp;
  const std::string target = tmp.file("real.fap"), link = tmp.file("link.fap");
  ASSERT_TRUE(WriteFileAtomic(target, "old").ok());
  fs::create_symlink("real.fap", link);
  const ino_t before = Lstat(target).st_ino;
  ASSERT_TRUE(WriteFileAtomic(link, "through the link").ok());
  EXPECT_TRUE(S_ISLNK(Lstat(link).st_mode));
  EXPECT_EQ(fs::read_symlink(link), "real.fap");
  EXPECT_EQ(Lstat(target).st_ino, before);  // in place
  EXPECT_EQ(Slurp(target), "through the link");
  // A dangling link gets its target created.
  const std::string dangling = tmp.file("dangling.fap");
  fs::create_symlink("made.fap", dangling);
  ASSERT_TRUE(WriteFileAtomic(dangling, "made").ok());
  EXPECT_TRUE(S_ISLNK(Lstat(dangling).st_mode));
  EXPECT_EQ(Slurp(tmp.file("made.fap")), "made");
}

TEST(OutputRule, FifosStayFifosAndTheReaderGetsTheBytes) {
  testing::TempDir tmp;
  const std::string fifo = tmp.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  testing::FifoReader reader(fifo);
  auto out = OutputFile::Open(fifo);  // blocks until the reader opens
  ASSERT_TRUE(out.ok()) << out.status().message();
  EXPECT_TRUE(out->in_place());
  ASSERT_TRUE(out->Write("first ").ok());
  ASSERT_TRUE(out->Write("second").ok());
  ASSERT_TRUE(out->Commit().ok());
  EXPECT_EQ(reader.Join(), "first second");
  EXPECT_TRUE(S_ISFIFO(Lstat(fifo).st_mode));
  EXPECT_EQ(EntriesIn(tmp.path()), 1u);
}

TEST(OutputRule, DevNullStaysADevice) {
  // Checked on the plan first: were it ever "replace", writing would put a file where /dev/null is.
  auto plan = PlanOutput("/dev/null");
  ASSERT_TRUE(plan.ok());
  ASSERT_FALSE(plan->replace);
  ASSERT_TRUE(WriteFileAtomic("/dev/null", "discarded").ok());
  EXPECT_TRUE(S_ISCHR(Lstat("/dev/null").st_mode));
}

TEST(OutputRule, StandardOutputIsWrittenDirectly) {
  auto out = OutputFile::Open("-");
  ASSERT_TRUE(out.ok());
  EXPECT_TRUE(out->in_place());
  ASSERT_TRUE(out->Commit().ok());
}

}  // namespace
}  // namespace fba
