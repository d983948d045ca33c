#include "fba/file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include <fcntl.h>
#include <unistd.h>

namespace fba {
namespace {

std::string ErrnoText() { return std::strerror(errno); }

Status WriteAllToFd(int fd, std::string_view bytes, const std::string& what) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return IoError(what + ": write failed: " + ErrnoText());
    }
    done += static_cast<size_t>(n);
  }
  return Status::Ok();
}

}  // namespace

Result<std::string> ReadWholeFile(const std::string& path, uint64_t max_bytes) {
  const bool is_stdin = path == "-";
  const int fd = is_stdin ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return IoError(path + ": cannot open: " + ErrnoText());
  std::string out;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string err = ErrnoText();
      if (!is_stdin) ::close(fd);
      return IoError(path + ": read failed: " + err);
    }
    if (n == 0) break;
    if (out.size() + static_cast<size_t>(n) > max_bytes) {
      if (!is_stdin) ::close(fd);
      return IoError(path + ": larger than the " + std::to_string(max_bytes) + "-byte input limit");
    }
    out.append(buf, static_cast<size_t>(n));
  }
  if (!is_stdin) ::close(fd);
  return out;
}

Status WriteFileAtomic(const std::string& path, std::string_view bytes) {
  if (path == "-") return WriteAllToFd(STDOUT_FILENO, bytes, "<stdout>");
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::random_device rd;
  const std::string tmp =
      (dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd()))).string();
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return IoError(path + ": cannot create output: " + ErrnoText());
  Status st = WriteAllToFd(fd, bytes, path);
  if (::close(fd) != 0 && st.ok()) st = IoError(path + ": close failed: " + ErrnoText());
  if (st.ok() && std::rename(tmp.c_str(), path.c_str()) != 0)
    st = IoError(path + ": cannot rename temporary file into place: " + ErrnoText());
  if (!st.ok()) std::remove(tmp.c_str());
  return st;
}

}  // namespace fba
