#include "tools/bench_core.h"

#include <time.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <utility>

#include "codec/decoder.h"
#include "fba/fap_file.h"
#include "fba/render/face_model.h"
#include "fba/render/face_shapes.h"
#include "fba/render/metrics.h"
#include "fba/render/renderer.h"
#include "fba/track_metrics.h"

namespace fba::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string_view AsText(const std::vector<uint8_t>& bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

std::vector<uint8_t> AsBytes(std::string_view text) { return {text.begin(), text.end()}; }

Result<std::vector<uint8_t>> Deflate9(std::string_view text) {
  uLongf size = compressBound(static_cast<uLong>(text.size()));
  std::vector<uint8_t> out(size);
  const int rc = compress2(out.data(), &size, reinterpret_cast<const Bytef*>(text.data()),
                           static_cast<uLong>(text.size()), 9);
  if (rc != Z_OK) return IoError("zlib compress2 failed (code " + std::to_string(rc) + ")");
  out.resize(size);
  return out;
}

Result<std::string> Inflate(const std::vector<uint8_t>& bytes) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return IoError("zlib inflateInit failed");
  z.next_in = const_cast<Bytef*>(bytes.data());
  z.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  int rc = Z_OK;
  char chunk[16384];
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(chunk, sizeof chunk - z.avail_out);
    if (rc == Z_BUF_ERROR && z.avail_in == 0) break;
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END) return IoError("zlib stream is incomplete or corrupt");
  return out;
}

// What the renderer is asked to show at each frame of a track played with held FAPs.
std::vector<render::FapValues> PlayedValues(const FapTrack& track, size_t frames) {
  std::vector<render::FapValues> out;
  out.reserve(frames);
  render::FapHold hold;
  for (size_t i = 0; i < frames && i < track.frames.size(); ++i)
    out.push_back(render::EffectiveFapValues(hold.Apply(track.frames[i])));
  return out;
}

struct RenderAccumulator {
  std::vector<render::FapValues> played;  // empty: lossless by construction
  double mse_sum = 0, ssim_sum = 0;
  bool lossless = false;
};

double PsnrToMse(double psnr) { return std::isinf(psnr) ? 0.0 : 255.0 * 255.0 / std::pow(10.0, psnr / 10.0); }

// Renders the reference once per frame and every distinct decoded pose once per frame (many
// settings decode to the same values; quant 0 and the lossless baselines never need a render).
Status RenderMetrics(const FapTrack& original, std::vector<RenderAccumulator>& acc, render::Renderer& renderer) {
  const size_t frames = original.frames.size();
  const std::vector<render::FapValues> reference = PlayedValues(original, frames);
  render::Image ref_image, image;
  struct Cached {
    const render::FapValues* values;
    double mse, ssim;
  };
  std::vector<Cached> cache;
  for (size_t i = 0; i < frames; ++i) {
    bool ref_rendered = false;
    cache.clear();
    for (RenderAccumulator& a : acc) {
      if (a.lossless) continue;
      const render::FapValues& v = a.played[i];
      if (v == reference[i]) {
        a.ssim_sum += 1;
        continue;
      }
      auto hit = std::find_if(cache.begin(), cache.end(), [&](const Cached& c) { return *c.values == v; });
      if (hit == cache.end()) {
        if (!ref_rendered) {
          renderer.RenderValues(reference[i], ref_image);
          ref_rendered = true;
        }
        renderer.RenderValues(v, image);
        FBA_ASSIGN_OR_RETURN(const double psnr, render::Psnr(ref_image, image));
        FBA_ASSIGN_OR_RETURN(const double ssim, render::Ssim(ref_image, image));
        cache.push_back({&v, PsnrToMse(psnr), ssim});
        hit = cache.end() - 1;
      }
      a.mse_sum += hit->mse;
      a.ssim_sum += hit->ssim;
    }
  }
  return Status::Ok();
}

void FillSize(BenchRow& row, const Coded& coded) {
  row.bits = coded.bits;
  row.bytes = coded.bytes.empty() ? (coded.bits + 7) / 8 : coded.bytes.size();
  row.bits_per_frame = static_cast<double>(coded.bits) / static_cast<double>(row.frames);
  row.kbit_per_s = row.bits_per_frame * row.fps / 1000.0;
}

void FillFapError(BenchRow& row, const TrackError& e) {
  row.fap_max = e.max_abs;
  row.fap_rms = e.rms;
  row.fap_psnr = e.rms > 0 ? 20.0 * std::log10(kFapPsnrPeak / e.rms) : kInf;
}

// One input through every setting.
Status BenchOneInput(const BenchInput& input, const std::vector<BenchSetting>& settings, const BenchOptions& options,
                     render::Renderer* renderer, std::vector<BenchRow>& rows) {
  const FapTrack& track = input.track;
  const size_t first_row = rows.size();
  std::vector<RenderAccumulator> acc;
  std::vector<size_t> acc_row;
  for (size_t s = 0; s < settings.size(); ++s) {
    const BenchSetting& setting = settings[s];
    BenchRow& row = rows.emplace_back();
    row.input = input.name;
    row.setting = s;
    row.frames = track.frames.size();
    row.fps = track.fps;
    if (track.frames.empty()) {
      row.not_available = "the track has no frames";
      continue;
    }
    Result<Coded> coded = setting.encode(track, input.name);
    if (!coded.ok()) {
      row.not_available = coded.status().message();
      continue;
    }
    FillSize(row, *coded);
    if (setting.quant > 0) row.quantiser_bound = QuantiserBound(track, setting.quant);
    RenderAccumulator a;
    if (setting.decode) {
      Result<FapTrack> decoded = setting.decode(*coded);
      if (!decoded.ok()) {
        row.not_available = "the decoder rejected the stream: " + decoded.status().message();
        continue;
      }
      if (decoded->frames.size() != track.frames.size()) {
        row.not_available = "decoded " + std::to_string(decoded->frames.size()) + " frames of " +
                            std::to_string(track.frames.size());
        continue;
      }
      FillFapError(row, CompareTracks(track, *decoded));
      a.played = PlayedValues(*decoded, track.frames.size());
    } else {
      FillFapError(row, CompareTracks(track, track));
      a.lossless = true;
    }
    if (options.timing && setting.timed) {
      const size_t frames = track.frames.size();
      const double min_s = options.min_timing_seconds;
      const int min_runs = options.min_timing_runs;
      row.encode_fps = FramesPerSecond(frames, min_s, min_runs, [&] { (void)setting.encode(track, input.name); });
      if (setting.decode)
        row.decode_fps = FramesPerSecond(frames, min_s, min_runs, [&] { (void)setting.decode(*coded); });
    }
    acc.push_back(std::move(a));
    acc_row.push_back(rows.size() - 1);
  }
  if (renderer && !track.frames.empty()) {
    FBA_RETURN_IF_ERROR(RenderMetrics(track, acc, *renderer));
    const double frames = static_cast<double>(track.frames.size());
    for (size_t k = 0; k < acc.size(); ++k) {
      BenchRow& row = rows[acc_row[k]];
      if (acc[k].lossless) {
        row.psnr = kInf;
        row.ssim = 1.0;
        continue;
      }
      const double mse = acc[k].mse_sum / frames;
      row.psnr = mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : kInf;
      row.ssim = acc[k].ssim_sum / frames;
    }
  }
  const BenchRow* zlib = nullptr;
  for (size_t r = first_row; r < rows.size(); ++r)
    if (settings[rows[r].setting].name == kZlibTextSettingName && !rows[r].not_available) zlib = &rows[r];
  if (zlib)
    for (size_t r = first_row; r < rows.size(); ++r)
      if (!rows[r].not_available && rows[r].bytes > 0)
        rows[r].vs_zlib9 = static_cast<double>(zlib->bytes) / static_cast<double>(rows[r].bytes);
  return Status::Ok();
}

}  // namespace

Result<std::vector<uint8_t>> ZlibCompress9(std::string_view bytes) { return Deflate9(bytes); }

double ThreadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int64_t QuantiserBound(const FapTrack& track, int fap_quant) {
  FapMask used;
  for (const FapFrame& f : track.frames) used |= f.mask;
  int64_t bound = 0;
  for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n)
    if (used.test(static_cast<size_t>(n - 1))) bound = std::max<int64_t>(bound, int64_t{Fap(n).qp} * fap_quant / 2);
  return bound;
}

namespace {

Result<Coded> EncodeWith(codec::EncoderOptions options, const FapTrack& track, const std::string& name) {
  options.source_name = name;
  FBA_ASSIGN_OR_RETURN(codec::EncodedStream stream, codec::EncodeTrack(track, options));
  Coded c;
  c.bits = static_cast<uint64_t>(stream.bytes.size()) * 8;
  c.bytes = std::move(stream.bytes);
  return c;
}

}  // namespace

BenchSetting CodecSetting(std::string name, std::string series, const codec::EncoderOptions& options, bool baseline) {
  BenchSetting s;
  s.name = std::move(name);
  s.series = std::move(series);
  s.baseline = baseline;
  s.quant = options.fap_quant;
  s.intra_period = options.intra_period;
  s.encode = [options](const FapTrack& track, const std::string& name) { return EncodeWith(options, track, name); };
  s.decode = [](const Coded& coded) -> Result<FapTrack> {
    codec::DecoderOptions o;
    o.source_name = "stream";
    o.lr_copy = false;  // D's mirroring of one-sided FAPs is playback, not coding error
    codec::DecodeResult r = codec::DecodeStream(coded.bytes, o);
    if (!r.error.ok()) return r.error;
    return std::move(r.track);
  };
  return s;
}

BenchSetting ErrorBoundedSetting(std::string name, std::string series, const codec::EncoderOptions& options) {
  BenchSetting s = CodecSetting(std::move(name), std::move(series), options);
  s.error_bounded = true;
  s.encode = [options](const FapTrack& track, const std::string& name) {
    codec::EncoderOptions o = options;
    o.max_error = static_cast<int>(QuantiserBound(track, o.fap_quant));
    return EncodeWith(o, track, name);
  };
  return s;
}

BenchSetting Raw16Setting() {
  BenchSetting s;
  s.name = "raw16";
  s.series = "raw16";
  s.baseline = true;
  s.timed = false;  // a definition, not a coder
  s.encode = [](const FapTrack& track, const std::string&) -> Result<Coded> {
    Coded c;
    for (size_t i = 0; i < track.frames.size(); ++i) {
      const FapFrame& f = track.frames[i];
      c.bits += kNumFaps;
      if (f.has(1)) c.bits += 16;  // select1, select2 (4 bits each), blend (6), def (1)
      if (f.has(2)) c.bits += 32;  // two selects (3), two intensities (6), init_face, def
      for (int n = kFirstLowLevelFap; n <= kNumFaps; ++n) {
        if (!f.has(n)) continue;
        const int32_t v = f.value(n);
        if (v < std::numeric_limits<int16_t>::min() || v > std::numeric_limits<int16_t>::max())
          return OutOfRange("frame " + std::to_string(i) + ": FAP " + std::to_string(n) + " value " +
                            std::to_string(v) + " does not fit 16 bits");
        c.bits += 16;
      }
    }
    return c;
  };
  return s;
}

BenchSetting FapTextSetting() {
  BenchSetting s;
  s.name = "fap text";
  s.series = "fap text";
  s.baseline = true;
  s.encode = [](const FapTrack& track, const std::string&) -> Result<Coded> {
    Coded c;
    c.bytes = AsBytes(WriteFapText(track));
    c.bits = c.bytes.size() * 8;
    return c;
  };
  s.decode = [](const Coded& coded) -> Result<FapTrack> {
    FBA_ASSIGN_OR_RETURN(FapReadResult read, ReadFapText(AsText(coded.bytes)));
    return std::move(read.track);
  };
  return s;
}

BenchSetting ZlibTextSetting() {
  BenchSetting s;
  s.name = std::string(kZlibTextSettingName);
  s.series = std::string(kZlibTextSettingName);
  s.baseline = true;
  s.encode = [](const FapTrack& track, const std::string&) -> Result<Coded> {
    Coded c;
    FBA_ASSIGN_OR_RETURN(c.bytes, Deflate9(WriteFapText(track)));
    c.bits = c.bytes.size() * 8;
    return c;
  };
  s.decode = [](const Coded& coded) -> Result<FapTrack> {
    FBA_ASSIGN_OR_RETURN(const std::string text, Inflate(coded.bytes));
    FBA_ASSIGN_OR_RETURN(FapReadResult read, ReadFapText(text));
    return std::move(read.track);
  };
  return s;
}

std::vector<BenchSetting> DefaultSettings(const std::vector<int>& quants, const std::vector<int>& intra_periods) {
  std::vector<BenchSetting> settings;
  for (int period : intra_periods)
    for (int q : quants) {
      codec::EncoderOptions o;
      o.fap_quant = q;
      o.intra_period = period;
      o.ranges = codec::RangeChoice::kTight;
      settings.push_back(CodecSetting("q" + std::to_string(q) + " i" + std::to_string(period),
                                      "codec i" + std::to_string(period), o));
    }
  if (!intra_periods.empty())
    for (int q : quants) {
      if (q == 0) continue;  // its bound is 0: the plain lossless stream
      codec::EncoderOptions o;
      o.fap_quant = q;
      o.intra_period = intra_periods.front();
      o.ranges = codec::RangeChoice::kTight;
      const std::string period = "i" + std::to_string(o.intra_period);
      settings.push_back(ErrorBoundedSetting("eb q" + std::to_string(q) + " " + period, "error-bounded " + period, o));
    }
  // The codec at the encoder's default intra period with every frame coded (skip_static off):
  // what skipping static frames saves, row by row (it never costs bits).
  if (!intra_periods.empty())
    for (int q : quants) {
      codec::EncoderOptions o;
      o.fap_quant = q;
      o.intra_period = intra_periods.back();
      o.ranges = codec::RangeChoice::kTight;
      o.skip_static = false;
      const std::string period = "i" + std::to_string(o.intra_period);
      settings.push_back(CodecSetting("noskip q" + std::to_string(q) + " " + period, "no skip " + period, o,
                                      /*baseline=*/true));
    }
  for (int q : quants) {
    codec::EncoderOptions o;
    o.fap_quant = q;
    o.intra_period = kNaiveIntraPeriod;
    o.ranges = codec::RangeChoice::kFull;
    o.skip_static = false;  // E never emits skip_frames
    settings.push_back(CodecSetting("naive q" + std::to_string(q), "naive i" + std::to_string(kNaiveIntraPeriod), o,
                                    /*baseline=*/true));
  }
  settings.push_back(Raw16Setting());
  settings.push_back(FapTextSetting());
  settings.push_back(ZlibTextSetting());
  return settings;
}

Result<BenchResult> RunBench(const std::vector<BenchInput>& inputs, const std::vector<BenchSetting>& settings,
                             const BenchOptions& options) {
  std::optional<render::Renderer> renderer;
  if (options.render) {
    render::RenderOptions ro;
    ro.width = options.width;
    ro.height = options.height;
    FBA_ASSIGN_OR_RETURN(render::Renderer r, render::Renderer::Create(render::DefaultFace(), ro));
    renderer.emplace(std::move(r));
  }
  BenchResult result;
  for (size_t i = 0; i < inputs.size(); ++i) {
    FBA_RETURN_IF_ERROR(BenchOneInput(inputs[i], settings, options, renderer ? &*renderer : nullptr, result.rows));
    if (options.progress) options.progress(i + 1, inputs.size());
  }
  return result;
}

}  // namespace fba::bench
