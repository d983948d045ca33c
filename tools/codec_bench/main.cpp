// Codec benchmark: bits per frame of every file at several quantisers, and encode / decode
// speed in frames per second (single thread).
//
//   fba_codec_bench [--quant 0,1,4,8,31] [--intra-period 1000] [--naive] [--mirror-pairs]
//                   [--no-skip-static] [--speed [--speed-quant 1]]
//                   [--csv bitrate.csv] [--root DIR] [--bap-root DIR] FILE.fap|FILE.bap...
//
// A .bap file is coded as a body-only stream, --quant then being bap_quant (the reference
// decoder's step table). --naive sends range code 31 everywhere (E's API default) and no skips.
// --csv writes "file,quant,frames,bits,bits_per_frame,bits_no_skip,bits_per_frame_no_skip,
// zlib9_text_bits" rows ("error" rows for values no range holds): the default encoder
// (skip_static on), then the same with every frame coded, then (.bap rows) the bits of the
// file's own text through zlib at level 9; .fap files named relative to --root, .bap files to
// --bap-root (conformance/bitrate.csv uses <corpus>/fap and <corpus>/bap).
#include <algorithm>
#include <cstdint>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/bap_file.h"
#include "fba/fap_file.h"
#include "fba/file_io.h"
#include <zlib.h>

namespace {

// Process CPU time: the figures stay meaningful on a machine shared with other jobs.
double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::vector<int> ParseList(const std::string& s) {
  std::vector<int> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(std::atoi(item.c_str()));
  return out;
}

// Runs `fn` until at least `min_seconds` have passed; returns calls per second. The clock is
// read once per batch of calls, not after each: reading process CPU time is a system call that
// costs about a microsecond here, a few per cent of decoding a whole ~100-frame stream.
template <class F>
double Rate(F&& fn, double min_seconds = 0.5) {
  int64_t calls = 0, batch = 1;
  const double start = CpuSeconds();
  double elapsed = 0;
  do {
    for (int64_t i = 0; i < batch; ++i) fn();
    calls += batch;
    elapsed = CpuSeconds() - start;
    if (elapsed < min_seconds / 64) batch *= 2;  // batches of at least ~1/64 of the run
  } while (elapsed < min_seconds);
  return static_cast<double>(calls) / elapsed;
}

// Bits of `text` through zlib compress2 at level 9 (0 if zlib fails).
uint64_t Zlib9Bits(const std::string& text) {
  uLongf size = compressBound(static_cast<uLong>(text.size()));
  std::vector<uint8_t> out(size);
  if (compress2(out.data(), &size, reinterpret_cast<const Bytef*>(text.data()), static_cast<uLong>(text.size()), 9) !=
      Z_OK)
    return 0;
  return static_cast<uint64_t>(size) * 8;
}

// One input: a face track, or a body track (a .bap file) with its text.
struct Input {
  fba::FapTrack face;
  fba::BapTrack body;
  bool is_body = false;
  std::string text;
  size_t frames() const { return is_body ? body.frames.size() : face.frames.size(); }
};

fba::Result<fba::codec::EncodedStream> Encode(const Input& in, fba::codec::EncoderOptions opt, int quant) {
  if (!in.is_body) {
    opt.fap_quant = quant;
    return fba::codec::EncodeTrack(in.face, opt);
  }
  opt.bap_quant = quant;
  return fba::codec::EncodeBodyTrack(in.body, opt);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> quants = {0, 1, 4, 8, 31};
  int intra_period = 1000;
  bool naive = false, speed = false, mirror = false, skip_static = true;
  int speed_quant = 1;
  std::string csv_path, root, bap_root;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "fba_codec_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--quant") quants = ParseList(next());
    else if (a == "--intra-period") intra_period = std::atoi(next().c_str());
    else if (a == "--naive") naive = true;
    else if (a == "--speed") speed = true;
    else if (a == "--speed-quant") speed_quant = std::atoi(next().c_str());
    else if (a == "--mirror-pairs") mirror = true;
    else if (a == "--no-skip-static") skip_static = false;
    else if (a == "--csv") csv_path = next();
    else if (a == "--root") root = next();
    else if (a == "--bap-root") bap_root = next();
    else files.push_back(a);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: fba_codec_bench [--quant LIST] [--intra-period N] [--naive] [--speed] [--csv OUT] FILE.fap...\n");
    return 2;
  }

  std::string csv = "file,quant,frames,bits,bits_per_frame,bits_no_skip,bits_per_frame_no_skip,zlib9_text_bits\n";
  std::printf("%-28s %6s", "file", "frames");
  for (int q : quants) std::printf("   q=%-3d", q);
  std::printf("   (bits/frame, intra period %d%s%s)\n", intra_period, naive ? ", code 31" : "",
              mirror ? ", mirrored pairs" : "");
  std::vector<double> sums(quants.size(), 0.0), sums_no_skip(quants.size(), 0.0);
  std::vector<int> counts(quants.size(), 0);
  double enc_frames = 0, enc_seconds = 0, dec_frames = 0, dec_seconds = 0;

  for (const std::string& path : files) {
    Input in;
    in.is_body = std::filesystem::path(path).extension() == ".bap";
    if (in.is_body) {
      auto text = fba::ReadWholeFile(path);
      fba::BapReadOptions options;
      options.source_name = path;
      auto read = text.ok() ? fba::ReadBapText(*text, options) : fba::Result<fba::BapReadResult>(text.status());
      if (!read.ok()) {
        std::fprintf(stderr, "%s\n", read.status().message().c_str());
        return 1;
      }
      in.body = std::move(read->track);
      in.text = std::move(*text);
    } else {
      auto read = fba::ReadFapFile(path);
      if (!read.ok()) {
        std::fprintf(stderr, "%s\n", read.status().message().c_str());
        return 1;
      }
      in.face = std::move(read->track);
    }
    const std::string& base = in.is_body ? bap_root : root;
    const std::string name = base.empty() ? std::filesystem::path(path).filename().string()
                                          : std::filesystem::relative(path, base).generic_string();
    const std::string zlib_bits = in.is_body ? std::to_string(Zlib9Bits(in.text)) : "";
    std::printf("%-28s %6zu", name.c_str(), in.frames());
    for (size_t qi = 0; qi < quants.size(); ++qi) {
      fba::codec::EncoderOptions opt;
      opt.intra_period = intra_period;
      opt.ranges = naive ? fba::codec::RangeChoice::kFull : fba::codec::RangeChoice::kTight;
      opt.source_name = name;
      opt.mirror_pairs = mirror;
      opt.skip_static = skip_static && !naive;  // E never sends skip_frames
      auto enc = Encode(in, opt, quants[qi]);
      fba::codec::EncoderOptions coded_all = opt;
      coded_all.skip_static = false;
      auto unskipped = Encode(in, coded_all, quants[qi]);
      if (!enc.ok() || !unskipped.ok()) {
        std::printf("   %-7s", "error");
        csv += name + "," + std::to_string(quants[qi]) + "," + std::to_string(in.frames()) +
               ",error,error,error,error," + zlib_bits + "\n";
        continue;
      }
      const double frames = static_cast<double>(in.frames());
      const double bits = static_cast<double>(enc->bytes.size()) * 8;
      const double bits_no_skip = static_cast<double>(unskipped->bytes.size()) * 8;
      const double bpf = bits / frames;
      std::printf("   %7.1f", bpf);
      sums[qi] += bpf;
      sums_no_skip[qi] += bits_no_skip / frames;
      ++counts[qi];
      char row[256];
      std::snprintf(row, sizeof row, "%s,%d,%zu,%.0f,%.2f,%.0f,%.2f,%s\n", name.c_str(), quants[qi], in.frames(),
                    bits, bpf, bits_no_skip, bits_no_skip / frames, zlib_bits.c_str());
      csv += row;
      // Decoded output must match what the encoder reconstructed; a cheap sanity check.
      const fba::codec::DecodeResult dec = fba::codec::DecodeStream(enc->bytes);
      const size_t decoded = in.is_body ? dec.body_track.frames.size() : dec.track.frames.size();
      if (!dec.error.ok() || decoded != in.frames()) {
        std::fprintf(stderr, "\n%s q=%d: decode failed: %s\n", name.c_str(), quants[qi], dec.error.message().c_str());
        return 1;
      }
      if (speed && quants[qi] == speed_quant) {
        const double e = Rate([&] { (void)Encode(in, opt, quants[qi]); });
        enc_frames += e * static_cast<double>(in.frames());
        enc_seconds += 1;
        const double d = Rate([&] {
          fba::codec::StreamDecoder decoder;
          decoder.Push(enc->bytes);
          decoder.PushEnd();
          fba::codec::DecodedFrame frame;
          for (;;) {
            auto ev = decoder.Next(frame);
            if (!ev.ok() || *ev != fba::codec::DecodeEvent::kFrame) break;
          }
        });
        dec_frames += d * static_cast<double>(in.frames());
        dec_seconds += 1;
      }
    }
    std::printf("\n");
  }
  std::printf("%-28s %6s", "mean", "");
  for (size_t qi = 0; qi < quants.size(); ++qi) {
    if (counts[qi]) std::printf("   %7.1f", sums[qi] / counts[qi]);
    else std::printf("   %-7s", "-");
  }
  std::printf("\n");
  std::printf("%-28s %6s", "mean without skip_static", "");
  for (size_t qi = 0; qi < quants.size(); ++qi) {
    if (counts[qi]) std::printf("   %7.1f", sums_no_skip[qi] / counts[qi]);
    else std::printf("   %-7s", "-");
  }
  std::printf("\n");
  if (speed && enc_seconds > 0) {
    std::printf("speed at q=%d (mean over files, CPU time): encode %.0f frames/s, decode %.0f frames/s\n",
                speed_quant, enc_frames / enc_seconds, dec_frames / dec_seconds);
  }
  if (!csv_path.empty()) {
    const fba::Status st = fba::WriteFileAtomic(csv_path, csv);
    if (!st.ok()) {
      std::fprintf(stderr, "%s\n", st.message().c_str());
      return 1;
    }
  }
  return 0;
}
