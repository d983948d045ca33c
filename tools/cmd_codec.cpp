// fba encode / fba decode, and the .fba part of fba info.
//
//   fba encode IN.fap -o OUT.fba [--quant Q] [--max-error E] [--intra-period N] [--start-codes]
//                                [--ranges R] [--mirror-pairs] [--skip-static | --no-skip-static]
//   fba decode IN.fba -o OUT.fap [--resync] [--no-lr-copy] [--keep-gaps] [--coded-mask-only] [--fps F]
//
// "-" reads standard input / writes standard output. decode reads its input in chunks and
// decodes frame by frame as the bytes arrive (a pipe works). Outputs follow fba/file_io.h:
// regular files are replaced atomically, FIFOs, devices and symlinks are written in place.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "tools/commands.h"

namespace fba::cli {
namespace {

void PrintWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "fba: warning: %s\n", w.c_str());
}

struct EncodeArgs {
  std::string input;
  std::string output;
  int quant = 1;
  int max_error = 0;
  int intra_period = 1000;
  bool start_codes = false;
  bool mirror_pairs = false;
  bool skip_static = codec::EncoderOptions{}.skip_static;
  std::string ranges = "tight";
};

void RunEncode(const EncodeArgs& a) {
  FapReadOptions read_options;
  auto read = ValueOrThrow(ReadFapFile(a.input, read_options));
  PrintWarnings(read.warnings);
  const std::string name = a.input == "-" ? "<stdin>" : a.input;
  if (read.track.frames.empty()) throw CliError(name + ": no frames to encode");

  codec::EncoderOptions opt;
  opt.fap_quant = a.quant;
  opt.max_error = a.max_error;
  opt.intra_period = a.intra_period;
  opt.plane_start_codes = a.start_codes;
  opt.mirror_pairs = a.mirror_pairs;
  opt.skip_static = a.skip_static;
  opt.fps = read.track.fps > 0 ? read.track.fps : 25.0;
  opt.source_name = name;
  static const std::map<std::string, codec::RangeChoice> kRanges = {
      {"tight", codec::RangeChoice::kTight}, {"full", codec::RangeChoice::kFull},
      {"defaults", codec::RangeChoice::kDefaults}};
  opt.ranges = kRanges.at(a.ranges);

  auto encoder = ValueOrThrow(codec::Encoder::Create(opt));
  // Written as it is produced (a pipe or FIFO reader sees the stream grow); a regular file
  // appears only when complete.
  OutputFile out = ValueOrThrow(OutputFile::Open(a.output));
  auto take = [&] {
    const std::vector<uint8_t> bytes = encoder.TakeBytes();
    ThrowIfError(out.Write(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size())));
  };
  for (const FapFrame& frame : read.track.frames) {
    ThrowIfError(encoder.AddFrame(frame));
    take();
  }
  ThrowIfError(encoder.Finish());
  take();
  ThrowIfError(out.Commit());
  PrintWarnings(encoder.warnings());
}

struct DecodeArgs {
  std::string input;
  std::string output;
  bool resync = false;
  bool no_lr_copy = false;
  bool keep_gaps = false;
  bool coded_mask_only = false;
  std::optional<double> fps;
};

void RunDecode(const DecodeArgs& a) {
  const bool is_stdin = a.input == "-";
  const std::string name = is_stdin ? "<stdin>" : a.input;
  const int fd = is_stdin ? STDIN_FILENO : ::open(a.input.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw CliError(a.input + ": cannot open: " + std::strerror(errno));

  codec::DecoderOptions opt;
  opt.source_name = name;
  opt.lr_copy = !a.no_lr_copy;
  opt.resync = a.resync;
  codec::StreamDecoder decoder(opt);
  codec::TrackOutputOptions output;
  output.fill_skipped = !a.keep_gaps;
  output.hold_explicit = !a.coded_mask_only;
  codec::TrackBuilder builder(output);
  FapTrack track;
  track.name = is_stdin ? "fba" : std::filesystem::path(name).stem().string();
  size_t planes = 0;
  codec::DecodedFrame frame;
  std::vector<uint8_t> chunk(1 << 16);
  Status failure;
  bool done = false;
  while (!done) {
    auto ev = decoder.Next(frame);
    if (!ev.ok()) {
      failure = ev.status();
      break;
    }
    switch (*ev) {
      case codec::DecodeEvent::kFrame:
        if (planes++ == 0) track.fps = frame.plane.frame_rate;
        failure = builder.Add(frame, track.frames, name);
        done = !failure.ok();
        break;
      case codec::DecodeEvent::kEndOfStream:
        failure = builder.Finish(decoder.frame_slots(), track.frames, name);
        done = true;
        break;
      case codec::DecodeEvent::kNeedMoreData: {
        const ssize_t n = ::read(fd, chunk.data(), chunk.size());
        if (n < 0) {
          if (errno == EINTR) break;
          failure = IoError(name + ": read failed: " + std::strerror(errno));
          done = true;
          break;
        }
        if (n == 0) decoder.PushEnd();
        else decoder.Push(std::span<const uint8_t>(chunk.data(), static_cast<size_t>(n)));
        break;
      }
    }
  }
  if (!is_stdin) ::close(fd);
  PrintWarnings(decoder.warnings());
  if (!failure.ok())
    throw CliError(failure.message() + " (" + std::to_string(planes) + " frames decoded before it; no output written)");
  if (track.frames.empty()) throw CliError(name + ": stream holds no frames");
  if (a.fps) track.fps = *a.fps;
  PrintWarnings(FapPlayerWarnings(track, a.output == "-" ? "<stdout>" : a.output, "--fps RATE"));
  ThrowIfError(WriteFileAtomic(a.output, WriteFapText(track)));
}

}  // namespace

void AddCodecCommands(CLI::App& app) {
  auto enc_args = std::make_shared<EncodeArgs>();
  CLI::App* enc = app.add_subcommand("encode", "encode a .fap track as an MPEG-4 FAP bitstream (.fba)");
  enc->add_option("input", enc_args->input, "input .fap file ('-' for standard input)")->required();
  enc->add_option("-o,--output", enc_args->output, "output .fba file ('-' for standard output)")->required();
  enc->add_option("--quant", enc_args->quant, "fap_quant 0..31 (0 = lossless; default 1)")
      ->check(CLI::Range(0, 31));
  enc->add_option("--max-error", enc_args->max_error,
                  "error-bounded mode: per value, code the cheapest level within E FAP units (0 = off); each "
                  "value stays within max(E, floor(QP * quant / 2)) of the input (codec/README.md)")
      ->check(CLI::Range(0, codec::kMaxErrorBound));
  enc->add_option("--intra-period", enc_args->intra_period,
                  "at most N frames per intra period (default 1000); mask changes also start one")
      ->check(CLI::Range(1, 1 << 30));
  enc->add_flag("--start-codes", enc_args->start_codes, "plane start code before every intra plane (random access)");
  enc->add_flag("--mirror-pairs", enc_args->mirror_pairs,
                "leave out right FAPs equal to their left twin; the decoder's left/right copy restores them "
                "(about a third fewer bits on symmetric tracks; needs a decoder with that copy)");
  enc->add_flag("--skip-static,!--no-skip-static", enc_args->skip_static,
                "skip frames that would leave every coded value unchanged (within the quantiser's bound or "
                "--max-error): the plane before them carries skip_frames and a decoder holds its values; on by "
                "default (it never costs bits; the decoded track is the same)");
  enc->add_option("--ranges", enc_args->ranges,
                  "min/max choice: tight (smallest codes per period, default), full (code 31), defaults (none sent)")
      ->check(CLI::IsMember({"tight", "full", "defaults"}));
  enc->callback([enc_args] { RunEncode(*enc_args); });

  auto dec_args = std::make_shared<DecodeArgs>();
  CLI::App* dec = app.add_subcommand("decode", "decode an MPEG-4 FAP bitstream (.fba) to a .fap track");
  dec->add_option("input", dec_args->input, "input .fba file ('-' for standard input)")->required();
  dec->add_option("-o,--output", dec_args->output, "output .fap file ('-' for standard output)")->required();
  dec->add_flag("--resync", dec_args->resync, "on a corrupt plane, skip to the next plane start code and go on");
  dec->add_flag("--no-lr-copy", dec_args->no_lr_copy,
                "do not copy a left/right FAP to its missing twin (on by default, as the reference decoder)");
  dec->add_flag("--keep-gaps", dec_args->keep_gaps,
                "write only the coded frames, numbered by their frame slots, so frames the stream skips leave gaps "
                "(default: a skipped frame repeats the held values and frames are numbered 0, 1, 2, ...; Xface, "
                "Greta and VREng misplay gaps)");
  dec->add_flag("--coded-mask-only", dec_args->coded_mask_only,
                "write each frame's coded mask (plus left/right copies) only (default: a FAP stays in the mask with "
                "its held value once the stream has given it one, so players that zero masked-out FAPs, like "
                "Xface and Greta, show the decoder's face)");
  dec->add_option("--fps", dec_args->fps,
                  "write this frame rate in the header instead of the stream's (frames are not resampled); e.g. a "
                  "whole rate for Greta, which reads the rate as an integer")
      ->check(CLI::Range(1e-3, 1000.0));
  dec->callback([dec_args] { RunDecode(*dec_args); });
}

void PrintStreamInfo(const std::string& path) {
  const std::string bytes = ValueOrThrow(ReadWholeFile(path));
  codec::DecoderOptions opt;
  opt.source_name = path;
  const codec::DecodeResult r = codec::DecodeStream(bytes, opt);
  std::printf("%s: MPEG-4 FAP stream, %zu bytes\n", path.c_str(), bytes.size());
  std::printf("%6s %8s %4s %5s %7s %5s %5s %10s %6s\n", "plane", "frame", "type", "start", "bits", "quant", "faps",
              "time (s)", "skip");
  int64_t intra = 0;
  uint64_t plane_bits = 0;
  for (const codec::DecodedFrame& f : r.frames) {
    const codec::PlaneInfo& p = f.plane;
    intra += p.intra;
    plane_bits += p.bits;
    std::printf("%6lld %8lld %4s %5s %7llu %5d %5d %10.3f %6lld\n", static_cast<long long>(p.plane),
                static_cast<long long>(p.frame_index), p.intra ? "I" : "P", p.start_code ? "yes" : "",
                static_cast<unsigned long long>(p.bits), p.fap_quant, p.active_faps, p.time_seconds,
                static_cast<long long>(p.frames_skipped));
  }
  PrintWarnings(r.warnings);
  // Frames are frame slots: a plane's skip_frames skips the slots after it (D's semantics).
  const size_t planes = r.frames.size();
  const size_t frames = planes ? static_cast<size_t>(r.frames.back().plane.frame_index + 1 +
                                                     r.frames.back().plane.frames_skipped)
                               : 0;
  const double fps = planes ? r.frames.front().plane.frame_rate : codec::kDefaultStreamFrameRate;
  const double total_bits = static_cast<double>(bytes.size()) * 8;
  std::printf("total: %zu frames (%lld intra, %lld P", frames, static_cast<long long>(intra),
              static_cast<long long>(planes - static_cast<size_t>(intra)));
  if (frames > planes) std::printf(", %zu skipped", frames - planes);
  std::printf("), %.0f bits", total_bits);
  if (frames) {
    const double per_frame = total_bits / static_cast<double>(frames);
    std::printf(", %.1f bits/frame (%.1f in planes), %.3f kbit/s at %.3f frames/s", per_frame,
                static_cast<double>(plane_bits) / static_cast<double>(frames), per_frame * fps / 1000.0, fps);
  }
  std::printf("\n");
  if (!r.error.ok()) throw CliError(r.error.message());
  if (!r.end_code) throw CliError(path + ": stream has no end code");
}

}  // namespace fba::cli
