#include "fba/file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fba {
namespace {

std::string ErrnoText() { return std::strerror(errno); }

Status WriteAllToFd(int fd, std::string_view bytes, const std::string& what, bool* broken_pipe = nullptr) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (broken_pipe != nullptr) *broken_pipe = errno == EPIPE;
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

Result<OutputTarget> PlanOutput(const std::string& path) {
  if (path.empty()) return InvalidArgument("output path is empty");
  OutputTarget t;
  t.path = path;
  struct stat st {};
  const bool exists = ::lstat(path.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) return IoError(path + ": is a folder, expected a file to write");
    // A FIFO, a device, a socket or a symlink: written in place, so it stays what it is.
    t.write_path = path;
    struct stat target {};
    t.regular = ::stat(path.c_str(), &target) != 0 || S_ISREG(target.st_mode);  // a dangling link makes a file
    return t;
  }
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::random_device rd;
  t.write_path = (dir / ("." + p.filename().string() + ".tmp" + std::to_string(rd()) + std::to_string(rd()))).string();
  t.replace = true;
  t.regular = true;
  if (exists) t.keep_mode = static_cast<int>(st.st_mode & 07777);
  return t;
}

Status FinishOutput(const OutputTarget& target) {
  if (!target.replace) return Status::Ok();
  if (target.keep_mode >= 0) (void)::chmod(target.write_path.c_str(), static_cast<mode_t>(target.keep_mode));
  if (std::rename(target.write_path.c_str(), target.path.c_str()) != 0) {
    const std::string err = ErrnoText();
    std::remove(target.write_path.c_str());
    return IoError(target.path + ": cannot rename temporary file into place: " + err);
  }
  return Status::Ok();
}

void AbandonOutput(const OutputTarget& target) {
  if (target.replace) std::remove(target.write_path.c_str());
}

Result<OutputFile> OutputFile::Open(const std::string& path) {
  OutputFile out;
  if (path == "-") {
    out.target_.path = "-";
    out.target_.write_path = "<stdout>";
    out.fd_ = STDOUT_FILENO;
    return out;
  }
  FBA_ASSIGN_OR_RETURN(out.target_, PlanOutput(path));
  const int flags = O_WRONLY | O_CLOEXEC | O_CREAT | (out.target_.replace ? O_EXCL : O_TRUNC);
  out.fd_ = ::open(out.target_.write_path.c_str(), flags, 0666);
  if (out.fd_ < 0) return IoError(path + ": cannot " + (out.target_.replace ? "create" : "open") + " output: " + ErrnoText());
  out.owns_fd_ = true;
  return out;
}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : target_(std::move(other.target_)), fd_(std::exchange(other.fd_, -1)), owns_fd_(std::exchange(other.owns_fd_, false)),
      broken_pipe_(other.broken_pipe_) {
  other.target_.replace = false;
}

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    Close();
    if (target_.replace) AbandonOutput(target_);
    target_ = std::move(other.target_);
    other.target_.replace = false;
    fd_ = std::exchange(other.fd_, -1);
    owns_fd_ = std::exchange(other.owns_fd_, false);
    broken_pipe_ = other.broken_pipe_;
  }
  return *this;
}

OutputFile::~OutputFile() {
  Close();
  AbandonOutput(target_);  // committed outputs have replace cleared
}

void OutputFile::Close() {
  if (fd_ >= 0 && owns_fd_) ::close(fd_);
  fd_ = -1;
  owns_fd_ = false;
}

Status OutputFile::Write(std::string_view bytes) {
  if (fd_ < 0) return InvalidArgument(target_.path + ": output already closed");
  return WriteAllToFd(fd_, bytes, target_.path == "-" ? "<stdout>" : target_.path, &broken_pipe_);
}

Status OutputFile::Commit() {
  if (fd_ < 0) return InvalidArgument(target_.path + ": output already closed");
  if (owns_fd_) {
    const int rc = ::close(fd_);
    fd_ = -1;
    owns_fd_ = false;
    if (rc != 0) return IoError(target_.path + ": close failed: " + ErrnoText());
  }
  fd_ = -1;
  const Status st = FinishOutput(target_);
  target_.replace = false;  // renamed, or removed by FinishOutput on failure
  return st;
}

Status WriteFileAtomic(const std::string& path, std::string_view bytes) {
  FBA_ASSIGN_OR_RETURN(OutputFile out, OutputFile::Open(path));
  FBA_RETURN_IF_ERROR(out.Write(bytes));
  return out.Commit();
}

}  // namespace fba
