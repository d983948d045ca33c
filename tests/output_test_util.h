// Helpers of the tests of outputs (fba/file_io.h's rule): a FIFO read to its end on a thread,
// lstat, and a file's bytes.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>
#include <thread>
#include <utility>

#include "fba/file_io.h"

namespace fba::testing {

inline struct stat Lstat(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(::lstat(path.c_str(), &st), 0) << path;
  return st;
}

inline std::string Slurp(const std::string& path) {
  auto bytes = ReadWholeFile(path);
  EXPECT_TRUE(bytes.ok()) << bytes.status().message();
  return bytes.ok() ? *bytes : std::string();
}

class FifoReader {
 public:
  explicit FifoReader(std::string path) : path_(std::move(path)) {
    thread_ = std::thread([this] {
      const int fd = ::open(path_.c_str(), O_RDONLY);
      if (fd < 0) return;
      char buf[1 << 16];
      ssize_t n;
      while ((n = ::read(fd, buf, sizeof buf)) > 0) got_.append(buf, static_cast<size_t>(n));
      ::close(fd);
    });
  }
  FifoReader(const FifoReader&) = delete;
  FifoReader& operator=(const FifoReader&) = delete;
  // Everything read. A writer that never came would leave the reader blocked in open(): this
  // opens the FIFO for writing once (without blocking) to release it.
  std::string Join() {
    if (thread_.joinable()) {
      const int fd = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) ::close(fd);
      thread_.join();
    }
    return got_;
  }
  ~FifoReader() { Join(); }

 private:
  std::string path_;
  std::string got_;
  std::thread thread_;
};

}  // namespace fba::testing
