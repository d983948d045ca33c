// fba encode / fba decode, and the .fba part of fba info.
//
//   fba encode IN.fap|IN.bap -o OUT.fba [--bap BODY.bap] [--quant Q] [--bap-quant Q] [--bqp-table T]
//              [--max-error E] [--intra-period N] [--start-codes] [--ranges R] [--mirror-pairs]
//              [--skip-static | --no-skip-static] [--bap-angle-unit U]
//   fba decode IN.fba -o OUT.fap|OUT.bap [--bap-out BODY.bap] [--bap-dialect D] [--bqp-table T]
//              [--bap-angle-unit U] [--resync] [--no-lr-copy] [--keep-gaps] [--coded-mask-only] [--fps F]
//
// A .bap input makes a body-only stream (object mask 2); a .fap input with --bap a face + body
// stream (mask 3, one plane per frame of both). The BAP step table is not in the stream: encode
// and decode must agree (--bqp-table, default the reference decoder's).
//
// "-" reads standard input / writes standard output. decode reads its input in chunks and
// decodes frame by frame as the bytes arrive (a pipe works). Outputs follow fba/file_io.h:
// regular files are replaced atomically, FIFOs, devices and symlinks are written in place.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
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
#include "codec/track_align.h"
#include "fba/bap_file.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include "tools/bap_options.h"
#include "tools/commands.h"
#include "tools/track_summary.h"

namespace fba::cli {
namespace {

// Whether a path or its text is a .bap file: by extension, else (standard input, other names)
// by its first mask line.
bool IsBapInput(const std::string& path, std::string_view text) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".bap" || ext == ".BAP") return true;
  if (ext == ".fap" || ext == ".FAP") return false;
  return LooksLikeBapText(text);
}

BapTrack ReadBapInput(const std::string& path, const std::string& text, const std::string& unit) {
  BapReadOptions options;
  options.source_name = path == "-" ? "<stdin>" : path;
  options.angle_unit = ParseBapAngleUnit(unit);
  BapReadResult read = ValueOrThrow(ReadBapText(text, options));
  PrintWarnings(read.warnings);
  if (read.track.frames.empty()) throw CliError(options.source_name + ": no frames to encode");
  // The stream carries the numbers, not their unit (fba-bap.md §7.6): say what a decoder needs.
  if (read.track.angle_unit != BapAngleUnit::kRadian1e5)
    PrintWarnings({options.source_name + ": rotations in " + std::string(BapAngleUnitName(read.track.angle_unit)) +
                   " (" + read.angle_unit_source +
                   ") are coded as written; the stream does not say so, and a decoder assumes 1e-5 rad: decode with "
                   "--bap-angle-unit " + std::string(BapAngleUnitOption(read.track.angle_unit))});
  return std::move(read.track);
}

struct EncodeArgs {
  std::string input;
  std::string output;
  std::string bap;  // face + body: the body track
  int quant = 1;
  int bap_quant = codec::EncoderOptions{}.bap_quant;
  std::string bqp_table = "reference";
  std::string bap_angle_unit;
  int max_error = 0;
  int intra_period = 1000;
  bool start_codes = false;
  bool mirror_pairs = false;
  bool skip_static = codec::EncoderOptions{}.skip_static;
  std::string ranges = "tight";
};

void RunEncode(const EncodeArgs& a) {
  const std::string name = a.input == "-" ? "<stdin>" : a.input;
  const std::string text = ValueOrThrow(ReadWholeFile(a.input));
  const bool body_only = IsBapInput(a.input, text);
  if (body_only && !a.bap.empty()) throw CliError(name + ": --bap needs a .fap input (the face part); this is a .bap");
  FapTrack face;
  BapTrack body;
  if (body_only) {
    body = ReadBapInput(a.input, text, a.bap_angle_unit);
  } else {
    FapReadOptions read_options;
    read_options.source_name = name;
    auto read = ValueOrThrow(ReadFapText(text, read_options));
    PrintWarnings(read.warnings);
    if (read.track.frames.empty()) throw CliError(name + ": no frames to encode");
    face = std::move(read.track);
    if (!a.bap.empty()) {
      if (a.bap == "-" && a.input == "-") throw CliError("--bap -: standard input is already the face input");
      const BapTrack read_body = ReadBapInput(a.bap, ValueOrThrow(ReadWholeFile(a.bap)), a.bap_angle_unit);
      if (!(face.fps > 0)) face.fps = 25.0;
      codec::AlignedTracks aligned = codec::AlignBodyToFace(face, read_body, name, a.bap == "-" ? "<stdin>" : a.bap);
      PrintWarnings(aligned.warnings);
      face = std::move(aligned.face);
      body = std::move(aligned.body);
    } else if (!a.bap_angle_unit.empty()) {
      throw CliError("--bap-angle-unit applies to .bap input only");
    }
  }
  const bool has_face = !body_only, has_body = body_only || !a.bap.empty();

  codec::EncoderOptions opt;
  opt.object_mask = has_face && has_body ? codec::kObjectMaskFaceAndBody
                    : has_body           ? codec::kObjectMaskBaps
                                         : codec::kObjectMaskFaps;
  opt.fap_quant = a.quant;
  opt.bap_quant = a.bap_quant;
  opt.bqp_table = ParseBqpTable(a.bqp_table);
  opt.max_error = a.max_error;
  opt.intra_period = a.intra_period;
  opt.plane_start_codes = a.start_codes;
  opt.mirror_pairs = a.mirror_pairs;
  opt.skip_static = a.skip_static;
  const double fps = has_face ? face.fps : body.fps;
  opt.fps = fps > 0 ? fps : 25.0;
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
  const size_t frames = has_face ? face.frames.size() : body.frames.size();
  for (size_t i = 0; i < frames; ++i) {
    if (has_face && has_body) ThrowIfError(encoder.AddFrames(face.frames[i], body.frames[i]));
    else if (has_body) ThrowIfError(encoder.AddBodyFrame(body.frames[i]));
    else ThrowIfError(encoder.AddFrame(face.frames[i]));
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
  std::string bap_out;  // the body part (also -o X.bap for a body-only stream)
  std::string bap_dialect = "canonical";
  std::string bqp_table = "reference";
  std::string bap_angle_unit = "rad1e5";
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
  opt.bqp_table = ParseBqpTable(a.bqp_table);
  const std::optional<BapDialect> dialect = BapDialectByName(a.bap_dialect);
  if (!dialect) throw CliError("--bap-dialect " + a.bap_dialect + ": expected one of " + BapDialectNames());
  const bool output_is_bap = std::filesystem::path(a.output).extension() == ".bap";
  if (output_is_bap && !a.bap_out.empty())
    throw CliError(a.output + ": -o is a .bap file and --bap-out is given; write the face with -o X.fap");
  const std::string body_path = output_is_bap ? a.output : a.bap_out;
  codec::StreamDecoder decoder(opt);
  codec::TrackOutputOptions output;
  output.fill_skipped = !a.keep_gaps;
  output.hold_explicit = !a.coded_mask_only;
  codec::TrackBuilder builder(output);
  codec::BodyTrackBuilder body_builder(output);
  FapTrack track;
  track.name = is_stdin ? "fba" : std::filesystem::path(name).stem().string();
  BapTrack body;
  body.name = track.name;
  body.angle_unit = *ParseBapAngleUnit(a.bap_angle_unit);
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
        ++planes;
        if (frame.has_face) {
          if (track.frames.empty()) track.fps = frame.plane.frame_rate;
          failure = builder.Add(frame, track.frames, name);
        }
        if (frame.has_body && failure.ok()) {
          if (body.frames.empty()) body.fps = frame.plane.frame_rate;
          failure = body_builder.Add(frame, body.frames, name);
        }
        done = !failure.ok();
        break;
      case codec::DecodeEvent::kEndOfStream:
        failure = builder.Finish(decoder.frame_slots(), track.frames, name);
        if (failure.ok()) failure = body_builder.Finish(decoder.frame_slots(), body.frames, name);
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
  if (track.frames.empty() && body.frames.empty()) throw CliError(name + ": stream holds no frames");
  if (a.fps) track.fps = body.fps = *a.fps;
  // Both texts are made before either file is written: an error leaves no output.
  std::string face_text, body_text;
  if (!output_is_bap) {
    if (track.frames.empty())
      throw CliError(name + ": stream holds no face data, only body data: write it with -o BODY.bap or --bap-out "
                            "BODY.bap");
    PrintWarnings(FapPlayerWarnings(track, a.output == "-" ? "<stdout>" : a.output, "--fps RATE"));
    face_text = WriteFapText(track);
  }
  if (!body_path.empty()) {
    if (body.frames.empty()) throw CliError(name + ": stream holds no body data for " + body_path);
    BapWriteOptions write;
    write.dialect = *dialect;
    BapWriteResult written = ValueOrThrow(WriteBapText(body, write));
    PrintWarnings(written.warnings);
    body_text = std::move(written.text);
  } else if (!body.frames.empty()) {
    std::fprintf(stderr, "fba: warning: %s: the stream's body part (%zu frames) is not written; add --bap-out BODY.bap\n",
                 name.c_str(), body.frames.size());
  }
  if (!output_is_bap) ThrowIfError(WriteFileAtomic(a.output, face_text));
  if (!body_path.empty()) ThrowIfError(WriteFileAtomic(body_path, body_text));
}

}  // namespace

void AddCodecCommands(CLI::App& app) {
  auto enc_args = std::make_shared<EncodeArgs>();
  CLI::App* enc = app.add_subcommand(
      "encode", "encode a .fap (face) or .bap (body) track, or both, as an MPEG-4 FBA bitstream (.fba)");
  enc->add_option("input", enc_args->input,
                  "input .fap file, or a .bap file for a body-only stream ('-' for standard input)")
      ->required();
  enc->add_option("--bap", enc_args->bap,
                  "a .bap body track to code with the .fap input in face + body planes (one stream, frame-aligned: "
                  "a body at another rate is resampled to the face's, with a warning; the shorter track holds its "
                  "last frame)");
  enc->add_option("--bap-quant", enc_args->bap_quant, "bap_quant 0..31 for body planes (default 1; 0 = unquantised, "
                                                      "for values within +-1860 only)")
      ->check(CLI::Range(0, 31));
  AddBqpTableOption(enc, enc_args->bqp_table,
                    "BAP step table: reference (the reference decoder's, default) or standard (the disabled one); "
                    "not in the stream, so decode with the same --bqp-table");
  AddBapAngleUnitOption(enc, enc_args->bap_angle_unit,
                        "unit of the .bap file's rotations (rad1e5 or halfturn; default: the file's comment, else by "
                        "its version); values are coded as written");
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
  CLI::App* dec =
      app.add_subcommand("decode", "decode an MPEG-4 FBA bitstream (.fba) to a .fap track and/or a .bap track");
  dec->add_option("input", dec_args->input, "input .fba file ('-' for standard input)")->required();
  dec->add_option("-o,--output", dec_args->output,
                  "output .fap file ('-' for standard output), or a .bap file for the body part")
      ->required();
  dec->add_option("--bap-out", dec_args->bap_out, "write the body part to this .bap file as well");
  dec->add_option("--bap-dialect", dec_args->bap_dialect,
                  "dialect of the .bap written: canonical (default), visage, vreng, greta (fba/bap_file.h)")
      ->check(CLI::IsMember({"canonical", "visage", "vreng", "greta"}));
  AddBqpTableOption(dec, dec_args->bqp_table,
                    "BAP step table the stream was made with: reference (default) or standard; nothing in a stream "
                    "says which, and the other table scales 102 BAPs");
  AddBapAngleUnitOption(dec, dec_args->bap_angle_unit,
                        "unit of the decoded rotations (the stream has none): rad1e5 (1e-5 rad, default) or "
                        "halfturn; used when a dialect converts units");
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

void PrintStreamInfo(const std::string& path, BqpTable bqp_table) {
  const std::string bytes = ValueOrThrow(ReadWholeFile(path));
  codec::DecoderOptions opt;
  opt.source_name = path;
  opt.bqp_table = bqp_table;
  const codec::DecodeResult r = codec::DecodeStream(bytes, opt);
  int masks = 0;  // object masks seen, or-ed
  for (const codec::DecodedFrame& f : r.frames) masks |= f.plane.object_mask;
  const bool body = (masks & codec::kObjectMaskBaps) != 0;
  const char* kind = masks == codec::kObjectMaskFaps ? "face (FAP) planes"
                     : masks == codec::kObjectMaskBaps ? "body (BAP) planes"
                     : masks == 0                      ? "no planes"
                     : (r.frames.front().plane.object_mask == codec::kObjectMaskFaceAndBody &&
                        std::all_of(r.frames.begin(), r.frames.end(),
                                    [](const codec::DecodedFrame& f) { return f.plane.object_mask == 3; }))
                         ? "face + body planes"
                         : "face, body and face + body planes";
  std::printf("%s: MPEG-4 FBA stream, %zu bytes, %s\n", path.c_str(), bytes.size(), kind);
  if (body)
    std::printf("BAP step table: %s (assumed: nothing in a stream says which; the reference decoder's table unless "
                "--bqp-table says otherwise; with the wrong one 102 BAPs come out scaled)\n",
                std::string(BqpTableName(bqp_table)).c_str());
  // The body part of each plane: its object mask, bap_quant and coded BAPs (0 where the plane has
  // no body data).
  std::printf("%6s %8s %4s %5s %7s %5s %5s", "plane", "frame", "type", "start", "bits", "quant", "faps");
  if (body) std::printf(" %4s %6s %5s", "mask", "bquant", "baps");
  std::printf(" %10s %6s\n", "time (s)", "skip");
  int64_t intra = 0;
  uint64_t plane_bits = 0;
  for (const codec::DecodedFrame& f : r.frames) {
    const codec::PlaneInfo& p = f.plane;
    const bool has_body = (p.object_mask & codec::kObjectMaskBaps) != 0;
    intra += p.intra;
    plane_bits += p.bits;
    std::printf("%6lld %8lld %4s %5s %7llu %5d %5d", static_cast<long long>(p.plane),
                static_cast<long long>(p.frame_index), p.intra ? "I" : "P", p.start_code ? "yes" : "",
                static_cast<unsigned long long>(p.bits), p.fap_quant, p.active_faps);
    if (body) std::printf(" %4d %6d %5d", p.object_mask, has_body ? p.bap_quant : 0, has_body ? p.active_baps : 0);
    std::printf(" %10.3f %6lld\n", p.time_seconds, static_cast<long long>(p.frames_skipped));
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
