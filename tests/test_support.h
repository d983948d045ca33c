// Paths and helpers shared by every test binary.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

namespace fba::testing {

// ../shared/ beside the checkout: the external corpus. Tests that need it skip without it.
inline std::filesystem::path SharedDir() { return FBA_SHARED_DIR; }
inline bool HaveShared() { return std::filesystem::is_directory(SharedDir() / "corpus"); }
inline std::filesystem::path CorpusDir() { return SharedDir() / "corpus"; }
inline std::filesystem::path SourceDir() { return FBA_SOURCE_DIR; }
inline std::string CliPath() { return FBA_CLI_PATH; }

#define FBA_REQUIRE_SHARED()                                                 \
  do {                                                                       \
    if (!::fba::testing::HaveShared()) GTEST_SKIP() << "../shared/corpus not present"; \
  } while (0)

// A fresh temporary folder, removed when the object goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("fba-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs the fba CLI with a shell-quoted argument string; captures stdout and stderr.
inline CommandResult RunCli(const std::string& args, const std::string& stdin_file = "") {
  TempDir tmp;
  const std::string out = tmp.file("out"), err = tmp.file("err");
  std::string cmd = "'" + CliPath() + "' " + args + " >'" + out + "' 2>'" + err + "'";
  if (!stdin_file.empty()) cmd += " <'" + stdin_file + "'";
  else cmd += " </dev/null";
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  auto slurp = [](const std::string& p) {
    std::string s;
    if (FILE* f = std::fopen(p.c_str(), "rb")) {
      char buf[4096];
      size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
      std::fclose(f);
    }
    return s;
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace fba::testing
