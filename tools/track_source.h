// A FAP track read frame by frame from a .fap or .fba file, or from standard input ("-"), for
// the commands that play tracks (render, compare). Input is read in chunks as it arrives and
// each frame is handed out as soon as it is complete, in constant memory, so a pipe plays
// while it is being written. Warnings go to stderr as they appear; errors are thrown.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "fba/bap_track.h"
#include "fba/fap_track.h"

namespace fba::cli {

class TrackSource {
 public:
  // A file is read by its extension (.fap or .fba). Standard input is told by its first byte:
  // an .fba stream starts with the start code 0x000001BA, whose first byte is 0, and .fap
  // text never starts with a NUL.
  explicit TrackSource(const std::string& path);
  ~TrackSource();
  TrackSource(const TrackSource&) = delete;
  TrackSource& operator=(const TrackSource&) = delete;

  // The next frame, or false at the end of the track. Throws CliError on bad input.
  bool Next(FapFrame& frame);

  // Whether the input is an .fba stream whose first plane with data carries a body part (object
  // mask 2 or 3): such a stream plays as a figure (ReadFigure). Reads as far as that plane; a
  // face stream then plays through Next as before. A face stream whose body part starts later
  // plays its face only, with a warning when the body appears.
  bool IsFigureStream();
  // The whole of a figure stream (IsFigureStream), decoded as `fba decode` writes its .bap and
  // .fap tracks, on the body's frames: body.frames[i] and face.frames[i - face_offset] share a
  // frame slot. Reading it whole lets the camera frame the whole motion.
  struct Figure {
    BapTrack body;  // fps: its first plane's rate; angle_unit 1e-5 rad (the stream carries none)
    FapTrack face;  // empty for a body-only stream
    size_t face_offset = 0;  // body frames before the face's first
  };
  Figure ReadFigure();

  // The frame rate: a .fap file's header (or the headerless default), or the first plane's
  // rate of an .fba stream (D's default when it sends none). Known once Next returned a frame.
  double fps() const;
  // Frames the input announces (a .fap header's count), 0 when it does not say.
  int64_t announced_frames() const;
  const std::string& name() const { return name_; }  // as errors and warnings name it

  struct Reader;  // the .fap text reader or the .fba decoder, fed chunks

 private:
  bool Fill();  // reads one chunk into the reader; false at end of input

  std::string name_;
  int fd_ = -1;
  bool owns_fd_ = false;
  bool input_ended_ = false;
  std::unique_ptr<Reader> reader_;
};

// The whole track, for commands that need every frame at once (compare).
FapTrack ReadTrack(const std::string& path);

}  // namespace fba::cli
