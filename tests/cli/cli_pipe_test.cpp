// `fba render - -o -`: playback through pipes. A frame leaves before the input has ended (the
// input's end is held back until a frame has come out: ordering, no timing); standard input
// is told .fba from .fap by its first byte; `fba decode -o - | fba render -` works; a reader
// that goes away ends the render quietly with exit 0.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "test_support.h"

extern char** environ;

namespace fba::testing {
namespace {

std::string Q(const std::string& s) { return "'" + s + "'"; }

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

constexpr int kSide = 16;
constexpr size_t kY4mFrameBytes = 6 + kSide * kSide * 3 / 2;  // "FRAME\n" + yuv420p

// The CLI with both standard streams on pipes, fed and drained by the test.
class PipedCli {
 public:
  explicit PipedCli(const std::vector<std::string>& args) {
    std::signal(SIGPIPE, SIG_IGN);  // a child that fails early must not kill the test
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) ADD_FAILURE() << "pipe: " << std::strerror(errno);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_.file("err").c_str(), O_WRONLY | O_CREAT, 0644);
    for (int fd : {in[0], in[1], out[0], out[1]}) posix_spawn_file_actions_addclose(&actions, fd);
    std::vector<std::string> argv_strings = {CliPath()};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_strings) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) ADD_FAILURE() << "spawn failed";
    posix_spawn_file_actions_destroy(&actions);
    close(in[0]);
    close(out[1]);
    to_child_ = in[1];
    from_child_ = out[0];
  }
  ~PipedCli() {
    CloseInput();
    if (from_child_ >= 0) close(from_child_);
    if (pid_ > 0) Wait();
  }

  void Write(const std::string& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = write(to_child_, bytes.data() + done, bytes.size() - done);
      ASSERT_GT(n, 0) << "write to the CLI failed: " << std::strerror(errno);
      done += static_cast<size_t>(n);
    }
  }
  void CloseInput() {
    if (to_child_ >= 0) close(to_child_);
    to_child_ = -1;
  }
  // Reads until `bytes` bytes have come (true) or the output ended. A stall of a minute
  // counts as "nothing came" (a deadlock guard, not a timing measure).
  bool ReadAtLeast(size_t bytes, std::string& out) {
    char buf[4096];
    while (out.size() < bytes) {
      pollfd p{from_child_, POLLIN, 0};
      if (poll(&p, 1, 60000) <= 0) return false;
      const ssize_t n = read(from_child_, buf, sizeof buf);
      if (n <= 0) return false;
      out.append(buf, static_cast<size_t>(n));
    }
    return true;
  }
  std::string ReadToEnd() {
    std::string out;
    ReadAtLeast(SIZE_MAX, out);
    return out;
  }
  int Wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::string err() const { return Slurp(err_.file("err")); }

 private:
  TempDir err_;
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
};

size_t Y4mHeaderBytes(const std::string& y4m) { return y4m.find('\n') + 1; }

// A synthesized track (60 frames at 25 fps) as .fap text and as an .fba stream.
struct Inputs {
  TempDir dir;
  std::string fap = dir.file("talk.fap"), fba = dir.file("talk.fba");
  Inputs() {
    EXPECT_EQ(RunCli("synth --emotion joy --duration 2.4 --blinks -o " + Q(fap)).exit_code, 0);
    EXPECT_EQ(RunCli("encode " + Q(fap) + " -o " + Q(fba)).exit_code, 0);
  }
};

// Feeds `head`, waits for the first frame, then feeds `tail`: a render that waited for the end
// of its input would never show that frame.
void ExpectFrameBeforeTheEnd(const std::string& head, const std::string& tail, const std::string& reference) {
  PipedCli cli({"render", "-", "-o", "-", "--size", std::to_string(kSide) + "x" + std::to_string(kSide)});
  cli.Write(head);
  std::string out;
  ASSERT_TRUE(cli.ReadAtLeast(Y4mHeaderBytes(reference) + kY4mFrameBytes, out))
      << "no frame came out before the end of the input; stderr: " << cli.err();
  EXPECT_EQ(out, reference.substr(0, out.size()));
  cli.Write(tail);
  cli.CloseInput();
  out += cli.ReadToEnd();
  EXPECT_EQ(cli.Wait(), 0) << cli.err();
  EXPECT_EQ(out, reference);  // the same video as from the file
}

TEST(CliPipe, AnFbaStreamPlaysBeforeItHasEnded) {
  Inputs in;
  const std::string ref = in.dir.file("ref.y4m");
  ASSERT_EQ(RunCli("render " + Q(in.fba) + " -o " + Q(ref) + " --size 16x16").exit_code, 0);
  const std::string stream = Slurp(in.fba), reference = Slurp(ref);
  ASSERT_GT(stream.size(), 400u);
  // A quarter of the stream (some fifteen of its 60 planes) goes in; the rest, with the end
  // code, only once a frame has come out. (The decoder itself waits for no more than one
  // plane's worst case beyond the plane it decodes: codec/decoder.h.)
  ExpectFrameBeforeTheEnd(stream.substr(0, stream.size() / 4), stream.substr(stream.size() / 4), reference);
}

TEST(CliPipe, FapTextPlaysFrameByFrame) {
  Inputs in;
  const std::string ref = in.dir.file("ref.y4m");
  ASSERT_EQ(RunCli("render " + Q(in.fap) + " -o " + Q(ref) + " --size 16x16").exit_code, 0);
  const std::string text = Slurp(in.fap), reference = Slurp(ref);
  // Exactly the header and the first frame's mask and value lines: one frame's worth.
  size_t end = 0;
  for (int line = 0; line < 3; ++line) end = text.find('\n', end) + 1;
  ExpectFrameBeforeTheEnd(text.substr(0, end), text.substr(end), reference);
}

TEST(CliPipe, DecodeIntoRenderAndEitherKindOnStdin) {
  Inputs in;
  const std::string ref = in.dir.file("ref.y4m"), from_fap = in.dir.file("fap.y4m"), piped = in.dir.file("p.y4m");
  ASSERT_EQ(RunCli("render " + Q(in.fba) + " -o " + Q(ref) + " --size 16x16").exit_code, 0);
  // .fba on stdin, told by its first byte.
  auto r = RunCli("render - -o " + Q(piped) + " --size 16x16", in.fba);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Slurp(piped), Slurp(ref));
  // The decoder's .fap text on stdin.
  const std::string cmd = "'" + CliPath() + "' decode " + Q(in.fba) + " -o - | '" + CliPath() + "' render - -o " +
                          Q(from_fap) + " --size 16x16 >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(Slurp(from_fap), Slurp(ref));
}

TEST(CliPipe, AReaderThatGoesAwayEndsTheRenderQuietly) {
  Inputs in;
  // 60 frames of 64x64 Y4M (370 kB) into `head`, which leaves after 1000 bytes: the render's
  // next writes fail with EPIPE once the pipe's buffer is full.
  TempDir tmp;
  const std::string err = tmp.file("err"), status = tmp.file("status");
  const std::string cmd = "bash -c \"'" + CliPath() + "' render " + Q(in.fap) + " -o - --size 64x64 2>'" + err +
                          "' | head -c 1000 >/dev/null; echo \\${PIPESTATUS[0]} >'" + status + "'\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(Slurp(status), "0\n");
  EXPECT_EQ(Slurp(err), "");
}

TEST(CliPipe, RealtimePacingChangesNoByte) {
  TempDir tmp;
  std::string text = "2.1 quick 500 10\n";
  std::string mask;
  for (int n = 1; n <= 68; ++n) mask += (n == 3 ? "1" : "0") + std::string(n < 68 ? " " : "");
  for (int i = 0; i < 10; ++i) text += mask + "\n" + std::to_string(i) + " " + std::to_string(40 * i) + "\n";
  const std::string fap = tmp.file("quick.fap"), a = tmp.file("a.y4m"), b = tmp.file("b.y4m");
  std::ofstream(fap) << text;
  ASSERT_EQ(RunCli("render " + Q(fap) + " -o " + Q(a) + " --size 16x16").exit_code, 0);
  const std::string err = tmp.file("err");
  const std::string cmd =
      "'" + CliPath() + "' render - -o - --size 16x16 --realtime <" + Q(fap) + " >" + Q(b) + " 2>" + Q(err);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Slurp(err);
  EXPECT_EQ(Slurp(a), Slurp(b));
  EXPECT_EQ(Slurp(err), "<stdout>: 10 frames, 16x16, 500 fps, y4m\n");
}

TEST(CliPipe, BadInputOnStdinIsAOneLineError) {
  TempDir tmp;
  const std::string bad = tmp.file("bad");
  std::ofstream(bad) << std::string("\0\0\1\xBB", 4) << "junk";
  auto r = RunCli("render - -o - --size 16x16", bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("fba: <stdin>: bit 0: bad start code", 0), 0u) << r.err;
  EXPECT_EQ(r.out, "");
  r = RunCli("render - -o - --size 16x16", "/dev/null");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fba: <stdin>:1: expected a header 'version name fps nframes' or a mask line, found end of file\n");
}

}  // namespace
}  // namespace fba::testing
