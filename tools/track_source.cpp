#include "tools/track_source.h"

#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "codec/decoder.h"
#include "fba/fap_file.h"
#include "tools/commands.h"

namespace fba::cli {
namespace {

enum class Kind { kFapText, kBitstream };
enum class Event { kFrame, kNeedMoreData, kEnd };

constexpr size_t kChunkBytes = 1 << 16;

void PrintNewWarnings(const std::vector<std::string>& warnings, size_t& printed) {
  for (; printed < warnings.size(); ++printed) std::fprintf(stderr, "fba: warning: %s\n", warnings[printed].c_str());
}

}  // namespace

struct TrackSource::Reader {
  virtual ~Reader() = default;
  virtual void Push(std::string_view bytes) = 0;
  virtual void PushEnd() = 0;
  virtual Event Next(FapFrame& frame) = 0;  // throws CliError on bad input
  virtual double fps() const = 0;
  virtual int64_t announced_frames() const { return 0; }
  // Figure streams (.fba only): kFrame once the first plane with data is decoded and kept for
  // Next or NextFigure; is_figure() says whether it carries body data.
  virtual Event Probe() { return Event::kFrame; }
  virtual bool is_figure() const { return false; }
  // Adds the next plane's frames to `figure`; kEnd after the stream's end.
  virtual Event NextFigure(TrackSource::Figure& /*figure*/) { return Event::kEnd; }
};

namespace {

class FapTextReader final : public TrackSource::Reader {
 public:
  explicit FapTextReader(const std::string& name) : reader_(Options(name)) {}
  void Push(std::string_view bytes) override { reader_.Push(bytes); }
  void PushEnd() override { reader_.PushEnd(); }
  Event Next(FapFrame& frame) override {
    auto event = reader_.Next(frame);
    PrintNewWarnings(reader_.warnings(), printed_);
    switch (ValueOrThrow(std::move(event))) {
      case FapReadEvent::kFrame: return Event::kFrame;
      case FapReadEvent::kNeedMoreData: return Event::kNeedMoreData;
      case FapReadEvent::kEndOfFile: return Event::kEnd;
    }
    return Event::kEnd;
  }
  double fps() const override { return reader_.header().fps; }
  int64_t announced_frames() const override { return reader_.declared_frames(); }

 private:
  static FapReadOptions Options(const std::string& name) {
    FapReadOptions options;
    options.source_name = name;
    return options;
  }
  FapStreamReader reader_;
  size_t printed_ = 0;
};

// The stream's planes become frames as `fba decode` writes them (codec::TrackBuilder): the
// frame slots skip_frames skips repeat the held frame, so the picture keeps the stream's time.
class BitstreamReader final : public TrackSource::Reader {
 public:
  explicit BitstreamReader(const std::string& name) : name_(name), decoder_(Options(name)) {}
  void Push(std::string_view bytes) override { decoder_.Push(bytes); }
  void PushEnd() override { decoder_.PushEnd(); }

  Event Probe() override {
    while (!probed_) {
      const Event event = NextPlane();
      if (event == Event::kNeedMoreData) return event;
      if (event == Event::kEnd) {
        probed_ = true;
        break;
      }
      if (decoded_.has_face || decoded_.has_body) {
        probed_ = pending_ = true;
        figure_ = decoded_.has_body;
      }
    }
    return Event::kFrame;
  }
  bool is_figure() const override { return figure_; }

  Event Next(FapFrame& frame) override {
    while (next_ == ready_.size()) {
      ready_.clear();
      next_ = 0;
      if (ended_) return Event::kEnd;
      const Event event = pending_ ? Event::kFrame : NextPlane();
      pending_ = false;
      if (event == Event::kNeedMoreData) return event;
      if (event == Event::kEnd) {
        ThrowIfError(builder_.Finish(decoder_.frame_slots(), ready_, name_));
        ended_ = true;
        continue;
      }
      if (decoded_.has_body && !warned_body_) {
        std::fprintf(stderr, "fba: warning: %s: the body part that starts at frame %lld is not shown (its stream "
                     "starts with face planes); fba decode --bap-out BODY.bap writes it\n", name_.c_str(),
                     static_cast<long long>(decoded_.plane.frame_index));
        warned_body_ = true;
      }
      if (!decoded_.has_face) continue;  // planes before any face data: no face to show yet
      if (!have_fps_) fps_ = decoded_.plane.frame_rate;
      have_fps_ = true;
      ThrowIfError(builder_.Add(decoded_, ready_, name_));
    }
    frame = ready_[next_++];
    return Event::kFrame;
  }

  Event NextFigure(TrackSource::Figure& figure) override {
    if (ended_) return Event::kEnd;
    const Event event = pending_ ? Event::kFrame : NextPlane();
    pending_ = false;
    if (event == Event::kNeedMoreData) return event;
    if (event == Event::kEnd) {
      ThrowIfError(body_builder_.Finish(decoder_.frame_slots(), figure.body.frames, name_));
      ThrowIfError(builder_.Finish(decoder_.frame_slots(), figure.face.frames, name_));
      ended_ = true;
      return Event::kEnd;
    }
    // The first plane has body data (Probe), so the body's frames start at the first slot.
    if (decoded_.has_body) {
      if (figure.body.frames.empty()) {
        figure.body.fps = decoded_.plane.frame_rate;
        body_first_slot_ = decoded_.plane.frame_index;
      }
      ThrowIfError(body_builder_.Add(decoded_, figure.body.frames, name_));
    }
    if (decoded_.has_face) {
      if (figure.face.frames.empty()) {
        figure.face.fps = decoded_.plane.frame_rate;
        figure.face_offset = static_cast<size_t>(decoded_.plane.frame_index - body_first_slot_);
      }
      ThrowIfError(builder_.Add(decoded_, figure.face.frames, name_));
    }
    return Event::kFrame;
  }
  double fps() const override { return fps_; }

 private:
  static codec::DecoderOptions Options(const std::string& name) {
    codec::DecoderOptions options;
    options.source_name = name;
    return options;
  }
  // The next decoded plane into decoded_ (kFrame), or kNeedMoreData, or kEnd.
  Event NextPlane() {
    auto event = decoder_.Next(decoded_);
    PrintNewWarnings(decoder_.warnings(), printed_);
    switch (ValueOrThrow(std::move(event))) {
      case codec::DecodeEvent::kFrame: return Event::kFrame;
      case codec::DecodeEvent::kNeedMoreData: return Event::kNeedMoreData;
      case codec::DecodeEvent::kEndOfStream: return Event::kEnd;
    }
    return Event::kEnd;
  }

  std::string name_;
  codec::StreamDecoder decoder_;
  codec::DecodedFrame decoded_;
  codec::TrackBuilder builder_;
  codec::BodyTrackBuilder body_builder_;
  std::vector<FapFrame> ready_;  // frames of the last plane (and the slots skipped before it)
  size_t next_ = 0;
  bool ended_ = false;
  bool probed_ = false;
  bool pending_ = false;  // decoded_ holds the probed plane, not yet used
  bool figure_ = false;
  bool warned_body_ = false;
  int64_t body_first_slot_ = 0;
  double fps_ = codec::kDefaultStreamFrameRate;
  bool have_fps_ = false;
  size_t printed_ = 0;
};

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

TrackSource::TrackSource(const std::string& path) {
  const bool is_stdin = path == "-";
  name_ = is_stdin ? "<stdin>" : path;
  Kind kind = Kind::kFapText;
  if (!is_stdin) {
    const std::string ext = Lower(std::filesystem::path(path).extension().string());
    if (ext == ".fba") kind = Kind::kBitstream;
    else if (ext != ".fap") throw CliError(path + ": expected a .fap or .fba file");
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw CliError(path + ": cannot open: " + std::strerror(errno));
    owns_fd_ = true;
  } else {
    fd_ = STDIN_FILENO;
  }
  // The first chunk tells standard input's kind; it becomes the reader's first input.
  std::string first;
  if (is_stdin) {
    first.resize(kChunkBytes);
    ssize_t n;
    do n = ::read(fd_, first.data(), first.size());
    while (n < 0 && errno == EINTR);
    if (n < 0) throw CliError(name_ + ": read failed: " + std::strerror(errno));
    first.resize(static_cast<size_t>(n));
    if (!first.empty() && first[0] == '\0') kind = Kind::kBitstream;
  }
  if (kind == Kind::kBitstream) reader_ = std::make_unique<BitstreamReader>(name_);
  else reader_ = std::make_unique<FapTextReader>(name_);
  if (is_stdin) {
    if (first.empty()) {
      input_ended_ = true;
      reader_->PushEnd();
    } else {
      reader_->Push(first);
    }
  }
}

TrackSource::~TrackSource() {
  if (owns_fd_) ::close(fd_);
}

bool TrackSource::Fill() {
  char chunk[kChunkBytes];
  for (;;) {
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw CliError(name_ + ": read failed: " + std::strerror(errno));
    if (n == 0) {
      if (input_ended_) throw CliError(name_ + ": internal error: the reader asked for input after its end");
      input_ended_ = true;
      reader_->PushEnd();
      return false;
    }
    reader_->Push(std::string_view(chunk, static_cast<size_t>(n)));
    return true;
  }
}

bool TrackSource::Next(FapFrame& frame) {
  for (;;) {
    switch (reader_->Next(frame)) {
      case Event::kFrame: return true;
      case Event::kEnd: return false;
      case Event::kNeedMoreData: Fill(); break;
    }
  }
}

bool TrackSource::IsFigureStream() {
  while (reader_->Probe() == Event::kNeedMoreData) Fill();
  return reader_->is_figure();
}

TrackSource::Figure TrackSource::ReadFigure() {
  if (!IsFigureStream()) throw CliError(name_ + ": internal error: not a stream with body data");
  Figure figure;
  for (;;) {
    switch (reader_->NextFigure(figure)) {
      case Event::kFrame: break;
      case Event::kEnd: return figure;
      case Event::kNeedMoreData: Fill(); break;
    }
  }
}

double TrackSource::fps() const { return reader_->fps(); }
int64_t TrackSource::announced_frames() const { return reader_->announced_frames(); }

FapTrack ReadTrack(const std::string& path) {
  TrackSource source(path);
  FapTrack track;
  FapFrame frame;
  while (source.Next(frame)) track.frames.push_back(frame);
  track.fps = source.fps();
  return track;
}

}  // namespace fba::cli
