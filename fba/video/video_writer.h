// Writes rendered frames as a video: MP4 (H.264 through libx264 when FFmpeg has it, else
// MPEG-4 Part 2; yuv420p), Y4M (raw yuv420p), or a folder of numbered PNG frames. The output is
// chosen by the path. A regular file is written under a temporary name and renamed on Close(),
// so a failure never leaves a half-written video; a FIFO, a device or a symlink is written in
// place (fba/file_io.h), an MP4 there as fragmented MP4, which needs no seeking.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "fba/render/image.h"
#include "fba/status.h"

namespace fba::video {

enum class OutputKind { kMp4, kY4m, kPngFolder };

// ".mp4" -> MP4, ".y4m" -> Y4M, a path ending in '/' or naming an existing folder -> PNGs,
// "-" -> Y4M on standard output (each frame flushed as it is written, for a pipe).
Result<OutputKind> OutputKindForPath(const std::string& path);

struct Rational {
  int num = 25, den = 1;
  double value() const { return static_cast<double>(num) / den; }
};
// A frame rate as a fraction: rates within 1e-4 of n * 1000/1001 (29.97, 23.976, 59.94) become
// n*1000/1001; others the simplest fraction with denominator up to 1000 that equals them.
Result<Rational> FrameRateFraction(double fps);

struct VideoOptions {
  int crf = 18;         // libx264 constant-rate factor (MPEG-4 Part 2 uses qscale 3)
  bool force_mpeg4 = false;  // skip libx264 even when present (tests of the fallback)
};

class VideoWriter {
 public:
  static Result<std::unique_ptr<VideoWriter>> Open(const std::string& path, int width, int height, double fps,
                                                   const VideoOptions& options = {});
  virtual ~VideoWriter() = default;  // without Close(): the partial output is removed

  // Frames must have the size given to Open.
  virtual Status Write(const render::Image& frame) = 0;
  // Flushes, finishes the container and moves it into place.
  virtual Status Close() = 0;

  int64_t frames_written() const { return frames_; }
  const std::string& encoder_name() const { return encoder_; }  // "libx264", "mpeg4", "y4m", "png"
  // The last Write/Close failed because the reading end of a pipe was closed (EPIPE; with
  // SIGPIPE ignored): the consumer has gone, and a player quitting is no error.
  bool broken_pipe() const { return broken_pipe_; }

 protected:
  Status CheckFrame(const render::Image& frame) const;
  int width_ = 0, height_ = 0;
  int64_t frames_ = 0;
  bool broken_pipe_ = false;
  std::string path_, encoder_;
};

struct VideoInfo {
  int width = 0, height = 0;
  int64_t frames = 0;   // packets of the video stream, counted by demuxing
  double fps = 0;
  std::string codec;    // FFmpeg codec name, e.g. "h264"
};
// Reads a video file's geometry, frame count and rate with libavformat.
Result<VideoInfo> ProbeVideo(const std::string& path);

}  // namespace fba::video
