#include "tools/body_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "fba/bap_file.h"
#include "fba/file_io.h"
#include "tools/bench_core.h"
#include "tools/bench_inputs.h"
#include "tools/bench_report.h"
#include "tools/text_format.h"

namespace fba::bench {
namespace {

using cli::FormatPrintf;

// Frames out of the streaming decoder (what a player consumes), without building a track.
size_t DecodeFrames(const std::vector<uint8_t>& bytes) {
  codec::StreamDecoder decoder;
  decoder.Push(bytes);
  decoder.PushEnd();
  codec::DecodedFrame frame;
  size_t frames = 0;
  for (;;) {
    auto ev = decoder.Next(frame);
    if (!ev.ok() || *ev != codec::DecodeEvent::kFrame) break;
    ++frames;
  }
  return frames;
}

void FillErrors(const BapTrack& in, const BapTrack& out, BodyBenchRow& row) {
  double sum = 0, sum_deg = 0;
  size_t n = 0, n_deg = 0;
  for (size_t i = 0; i < in.frames.size() && i < out.frames.size(); ++i)
    for (int bap = 1; bap <= kNumBaps; ++bap) {
      if (!in.frames[i].has(bap)) continue;
      const double d = std::fabs(static_cast<double>(in.frames[i].value(bap)) - out.frames[i].value(bap));
      row.max_error = std::max(row.max_error, d);
      sum += d * d;
      ++n;
      if (Bap(bap).kind == BapKind::kRotation) {
        const double deg = d * BapRadiansPerUnit(in.angle_unit) * 180.0 / M_PI;
        row.max_degrees = std::max(row.max_degrees, deg);
        sum_deg += deg * deg;
        ++n_deg;
      }
    }
  row.rms_error = n ? std::sqrt(sum / static_cast<double>(n)) : 0;
  row.rms_degrees = n_deg ? std::sqrt(sum_deg / static_cast<double>(n_deg)) : 0;
}

void FillSize(BodyBenchRow& row, uint64_t bits) {
  row.bits = bits;
  row.bits_per_frame = static_cast<double>(bits) / static_cast<double>(row.frames);
  row.kbit_per_s = row.bits_per_frame * row.fps / 1000.0;
}

}  // namespace

BodyBenchInput FullBodyInput() {
  BodyBenchInput in;
  in.name = "synth:body186";
  in.track.name = "body186";
  in.track.fps = 25;
  for (int i = 0; i < 250; ++i) {
    BapFrame f;
    f.frame_number = i;
    const double t = i / 25.0;
    for (int bap = 1; bap <= kNumStandardBaps; ++bap) {
      // Every joint its own slow swing (0.2 .. 1.1 Hz) and phase.
      const double freq = 0.2 + 0.05 * (bap % 19), phase = 0.37 * bap;
      const double amplitude = Bap(bap).kind == BapKind::kRotation ? 20000 + 800 * (bap % 50) : 3000;
      f.set(bap, static_cast<int32_t>(std::lround(amplitude * std::sin(2 * M_PI * freq * t + phase))));
    }
    in.track.frames.push_back(f);
  }
  in.text = WriteBapText(in.track)->text;
  return in;
}

Result<std::vector<BodyBenchInput>> LoadBodyInputs(const std::vector<std::string>& paths,
                                                   std::vector<std::string>& warnings) {
  namespace fs = std::filesystem;
  std::vector<BodyBenchInput> out;
  auto add = [&](const std::string& path, const std::string& name) -> Status {
    FBA_ASSIGN_OR_RETURN(std::string text, ReadWholeFile(path));
    BapReadOptions options;
    options.source_name = path;
    FBA_ASSIGN_OR_RETURN(BapReadResult read, ReadBapText(text, options));
    warnings.insert(warnings.end(), read.warnings.begin(), read.warnings.end());
    out.push_back({name, std::move(read.track), std::move(text)});
    return Status::Ok();
  };
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      FBA_ASSIGN_OR_RETURN(const std::vector<fs::path> files, FilesBelow(path, ".bap"));
      for (const fs::path& f : files)
        FBA_RETURN_IF_ERROR(add(f.string(), f.lexically_relative(path).generic_string()));
    } else {
      FBA_RETURN_IF_ERROR(add(path, fs::path(path).filename().string()));
    }
  }
  return out;
}

Result<std::vector<BodyBenchRow>> RunBodyBench(const std::vector<BodyBenchInput>& inputs,
                                               const BodyBenchOptions& options) {
  std::vector<BodyBenchRow> rows;
  for (const BodyBenchInput& in : inputs) {
    const size_t first = rows.size();
    BapMask used;
    for (const BapFrame& f : in.track.frames) used |= f.mask;
    auto row_for = [&](std::string setting) {
      BodyBenchRow& row = rows.emplace_back();
      row.input = in.name;
      row.setting = std::move(setting);
      row.frames = in.track.frames.size();
      row.fps = in.track.fps;
      return &row;
    };
    for (const int period : options.intra_periods)
      for (const int q : options.bap_quants) {
        BodyBenchRow* row = row_for("bq" + std::to_string(q) + " i" + std::to_string(period));
        row->bap_quant = q;
        row->intra_period = period;
        for (int bap = 1; bap <= kNumBaps; ++bap)
          if (used.test(static_cast<size_t>(bap - 1)))
            row->bound = std::max<int64_t>(row->bound, BapStep(bap, q, BqpTable::kReference) / 2);
        if (row->frames == 0) {
          row->not_available = "the track has no frames";
          continue;
        }
        codec::EncoderOptions opt;
        opt.bap_quant = q;
        opt.intra_period = period;
        opt.source_name = in.name;
        Result<codec::EncodedStream> enc = codec::EncodeBodyTrack(in.track, opt);
        if (!enc.ok()) {
          row->not_available = enc.status().message();
          continue;
        }
        FillSize(*row, enc->bytes.size() * 8);
        const codec::DecodeResult dec = codec::DecodeStream(enc->bytes);
        if (!dec.error.ok()) return dec.error;  // a broken codec, not an input it cannot code
        if (dec.body_track.frames.size() != in.track.frames.size())
          return BitstreamError(in.name + ": decoded " + std::to_string(dec.body_track.frames.size()) + " frames of " +
                               std::to_string(in.track.frames.size()));
        FillErrors(in.track, dec.body_track, *row);
        if (options.timing) {
          row->encode_fps = FramesPerSecond(row->frames, options.min_timing_seconds, 3,
                                            [&] { (void)codec::EncodeBodyTrack(in.track, opt); });
          row->decode_fps =
              FramesPerSecond(row->frames, options.min_timing_seconds, 3, [&] { (void)DecodeFrames(enc->bytes); });
        }
      }
    BodyBenchRow* text = row_for("bap text");
    FillSize(*text, in.text.size() * 8);
    BodyBenchRow* zlib = row_for(std::string(kZlibTextSettingName));
    FBA_ASSIGN_OR_RETURN(const std::vector<uint8_t> deflated, ZlibCompress9(in.text));
    FillSize(*zlib, deflated.size() * 8);
    for (size_t r = first; r < rows.size(); ++r)
      if (!rows[r].not_available && rows[r].bits > 0)
        rows[r].vs_zlib9 = static_cast<double>(zlib->bits) / static_cast<double>(rows[r].bits);
  }
  return rows;
}

std::string FormatBodyTable(const std::vector<BodyBenchRow>& rows) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-28s %-11s %8s %8s %7s %9s %9s %8s %8s %6s %9s %9s\n", "body input", "setting",
                "bits/fr", "kbit/s", "x zlib9", "max err", "rms err", "max deg", "rms deg", "bound", "enc f/s",
                "dec f/s");
  out += line;
  std::string last;
  for (const BodyBenchRow& r : rows) {
    const std::string input = r.input == last ? "" : r.input;
    last = r.input;
    if (r.not_available) {
      std::snprintf(line, sizeof line, "%-28s %-11s %s\n", input.c_str(), r.setting.c_str(), r.not_available->c_str());
      out += line;
      continue;
    }
    const bool coded = r.bap_quant >= 0;
    auto speed = [](const std::optional<double>& v) { return v ? FormatPrintf("%.0f", *v) : std::string("-"); };
    std::snprintf(line, sizeof line, "%-28s %-11s %8.1f %8.3f %7.2f %9s %9s %8s %8s %6s %9s %9s\n", input.c_str(),
                  r.setting.c_str(), r.bits_per_frame, r.kbit_per_s, r.vs_zlib9,
                  coded ? FormatPrintf("%.0f", r.max_error).c_str() : "0", coded ? FormatPrintf("%.1f", r.rms_error).c_str() : "0",
                  coded ? FormatPrintf("%.3f", r.max_degrees).c_str() : "0", coded ? FormatPrintf("%.3f", r.rms_degrees).c_str() : "0",
                  coded ? std::to_string(r.bound).c_str() : "", speed(r.encode_fps).c_str(), speed(r.decode_fps).c_str());
    out += line;
  }
  return out;
}

std::string BodyCsv(const std::vector<BodyBenchRow>& rows) {
  std::string out =
      "input,setting,bap_quant,intra_period,frames,fps,bits,bits_per_frame,kbit_s,vs_zlib9,max_error,rms_error,"
      "max_degrees,rms_degrees,quant_bound,encode_fps,decode_fps,note\n";
  for (const BodyBenchRow& r : rows) {
    const bool coded = r.bap_quant >= 0 && !r.not_available;
    auto opt = [](const std::optional<double>& v) { return v ? FormatPrintf("%.0f", *v) : std::string(); };
    out += CsvField(r.input) + "," + r.setting + "," + (r.bap_quant >= 0 ? std::to_string(r.bap_quant) : "") + "," +
           (r.intra_period ? std::to_string(r.intra_period) : "") + "," + std::to_string(r.frames) + "," +
           FormatPrintf("%g", r.fps) + ",";
    if (r.not_available) {
      out += ",,,,,,,,,,," + CsvField("n/a: " + *r.not_available) + "\n";
      continue;
    }
    out += std::to_string(r.bits) + "," + FormatPrintf("%.2f", r.bits_per_frame) + "," + FormatPrintf("%.4f", r.kbit_per_s) + "," +
           FormatPrintf("%.3f", r.vs_zlib9) + "," + FormatPrintf("%.0f", r.max_error) + "," + FormatPrintf("%.3f", r.rms_error) + "," +
           FormatPrintf("%.4f", r.max_degrees) + "," + FormatPrintf("%.4f", r.rms_degrees) + "," +
           (coded ? std::to_string(r.bound) : "") + "," + opt(r.encode_fps) + "," + opt(r.decode_fps) + ",\n";
  }
  return out;
}

}  // namespace fba::bench
