#include "fba/video/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>

#include "fba/file_io.h"
#include "fba/video/png.h"

namespace fba::video {
namespace {

namespace fs = std::filesystem;

std::string AvError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

// RGB24 -> yuv420p (BT.601, limited range) with swscale, shared by MP4 and Y4M.
class YuvConverter {
 public:
  ~YuvConverter() {
    sws_freeContext(sws_);
    av_frame_free(&frame_);
  }
  Status Init(int w, int h) {
    sws_ = sws_getContext(w, h, AV_PIX_FMT_RGB24, w, h, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
    frame_ = av_frame_alloc();
    if (!sws_ || !frame_) return Unsupported("swscale cannot convert RGB24 to yuv420p here");
    frame_->format = AV_PIX_FMT_YUV420P;
    frame_->width = w;
    frame_->height = h;
    if (av_frame_get_buffer(frame_, 0) < 0) return IoError("out of memory for a video frame");
    return Status::Ok();
  }
  Result<AVFrame*> Convert(const render::Image& image) {
    if (av_frame_make_writable(frame_) < 0) return IoError("out of memory for a video frame");
    const uint8_t* src[1] = {image.rgb.data()};
    const int stride[1] = {image.width * 3};
    sws_scale(sws_, src, stride, 0, image.height, frame_->data, frame_->linesize);
    return frame_;
  }

 private:
  SwsContext* sws_ = nullptr;
  AVFrame* frame_ = nullptr;
};

class Mp4Writer final : public VideoWriter {
 public:
  ~Mp4Writer() override {
    avcodec_free_context(&codec_);
    if (format_) {
      if (format_->pb) avio_closep(&format_->pb);
      avformat_free_context(format_);
    }
    av_packet_free(&packet_);
    if (!closed_) AbandonOutput(target_);
  }

  Status Init(const std::string& path, int w, int h, Rational rate, const VideoOptions& options) {
    path_ = path;
    width_ = w;
    height_ = h;
    if (w % 2 || h % 2) return InvalidArgument(path + ": MP4 (yuv420p) needs an even width and height, got " +
                                               std::to_string(w) + "x" + std::to_string(h));
    FBA_ASSIGN_OR_RETURN(target_, PlanOutput(path));
    const std::string& out_path = target_.write_path;
    const AVCodec* codec = options.force_mpeg4 ? nullptr : avcodec_find_encoder_by_name("libx264");
    if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    if (!codec) return Unsupported(path + ": FFmpeg has neither libx264 nor an MPEG-4 Part 2 encoder");
    encoder_ = codec->name;
    if (avformat_alloc_output_context2(&format_, nullptr, "mp4", out_path.c_str()) < 0 || !format_)
      return Unsupported(path + ": FFmpeg has no MP4 muxer");
    stream_ = avformat_new_stream(format_, nullptr);
    codec_ = avcodec_alloc_context3(codec);
    packet_ = av_packet_alloc();
    if (!stream_ || !codec_ || !packet_) return IoError("out of memory opening " + path);
    codec_->width = w;
    codec_->height = h;
    codec_->pix_fmt = AV_PIX_FMT_YUV420P;
    codec_->framerate = {rate.num, rate.den};
    codec_->time_base = {rate.den, rate.num};
    codec_->gop_size = std::max(1, static_cast<int>(std::lround(2 * rate.value())));
    codec_->color_range = AVCOL_RANGE_MPEG;
    codec_->colorspace = AVCOL_SPC_SMPTE170M;
    codec_->color_primaries = AVCOL_PRI_SMPTE170M;
    codec_->color_trc = AVCOL_TRC_SMPTE170M;
    if (encoder_ == "libx264") {
      av_opt_set(codec_->priv_data, "preset", "medium", 0);
      av_opt_set(codec_->priv_data, "crf", std::to_string(options.crf).c_str(), 0);
    } else {
      codec_->flags |= AV_CODEC_FLAG_QSCALE;
      codec_->global_quality = FF_QP2LAMBDA * 3;
      codec_->max_b_frames = 0;
    }
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    int err = avcodec_open2(codec_, codec, nullptr);
    if (err < 0) return Unsupported(path + ": cannot open the " + encoder_ + " encoder: " + AvError(err));
    if (avcodec_parameters_from_context(stream_->codecpar, codec_) < 0) return IoError("cannot set stream parameters");
    stream_->time_base = codec_->time_base;
    stream_->avg_frame_rate = codec_->framerate;
    if ((err = avio_open(&format_->pb, out_path.c_str(), AVIO_FLAG_WRITE)) < 0)
      return IoError(path + ": cannot create the file: " + AvError(err));
    AVDictionary* mux = nullptr;
    // Into a file: the index first, so players can start at once (a second pass rewrites the
    // file). Into a FIFO or a device, which cannot seek: fragmented MP4, playable as it streams.
    av_dict_set(&mux, "movflags", target_.regular ? "+faststart" : "frag_keyframe+empty_moov+default_base_moof", 0);
    err = avformat_write_header(format_, &mux);
    av_dict_free(&mux);
    if (err < 0) return IoError(path + ": cannot write the MP4 header: " + AvError(err));
    return yuv_.Init(w, h);
  }

  Status Write(const render::Image& frame) override {
    FBA_RETURN_IF_ERROR(CheckFrame(frame));
    FBA_ASSIGN_OR_RETURN(AVFrame * yuv, yuv_.Convert(frame));
    yuv->pts = frames_;
    FBA_RETURN_IF_ERROR(Send(yuv));
    ++frames_;
    return Status::Ok();
  }

  Status Close() override {
    if (closed_) return Status::Ok();
    FBA_RETURN_IF_ERROR(Send(nullptr));
    const int err = av_write_trailer(format_);
    if (err < 0) return IoError(path_ + ": cannot finish the MP4: " + AvError(err));
    avio_closep(&format_->pb);
    closed_ = true;
    return FinishOutput(target_);
  }

 private:
  Status Send(AVFrame* frame) {
    int err = avcodec_send_frame(codec_, frame);
    if (err < 0) return IoError(path_ + ": the encoder refused a frame: " + AvError(err));
    while ((err = avcodec_receive_packet(codec_, packet_)) >= 0) {
      av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      err = av_interleaved_write_frame(format_, packet_);
      if (err < 0) return IoError(path_ + ": cannot write a packet: " + AvError(err));
    }
    if (err != AVERROR(EAGAIN) && err != AVERROR_EOF) return IoError(path_ + ": encoder error: " + AvError(err));
    return Status::Ok();
  }

  AVFormatContext* format_ = nullptr;
  AVStream* stream_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVPacket* packet_ = nullptr;
  YuvConverter yuv_;
  OutputTarget target_;
  bool closed_ = false;
};

// YUV4MPEG2: a text header, then "FRAME\n" and the three planes per frame. On standard
// output ("-") each frame is flushed as soon as it is written.
class Y4mWriter final : public VideoWriter {
 public:
  Status Init(const std::string& path, int w, int h, Rational rate) {
    path_ = path;
    width_ = w;
    height_ = h;
    encoder_ = "y4m";
    if (w % 2 || h % 2) return InvalidArgument(path + ": Y4M 4:2:0 needs an even width and height");
    FBA_ASSIGN_OR_RETURN(file_, OutputFile::Open(path));
    char header[128];
    std::snprintf(header, sizeof header, "YUV4MPEG2 W%d H%d F%d:%d Ip A1:1 C420jpeg XCOLORRANGE=LIMITED\n", w, h,
                  rate.num, rate.den);
    FBA_RETURN_IF_ERROR(file_->Write(header));
    return yuv_.Init(w, h);
  }
  Status Write(const render::Image& frame) override {
    FBA_RETURN_IF_ERROR(CheckFrame(frame));
    FBA_ASSIGN_OR_RETURN(AVFrame * yuv, yuv_.Convert(frame));
    // One write per frame: a FIFO reader gets whole frames.
    std::string out = "FRAME\n";
    for (int plane = 0; plane < 3; ++plane) {
      const int pw = plane == 0 ? width_ : width_ / 2, ph = plane == 0 ? height_ : height_ / 2;
      for (int y = 0; y < ph; ++y)
        out.append(reinterpret_cast<const char*>(yuv->data[plane] + static_cast<ptrdiff_t>(y) * yuv->linesize[plane]),
                   static_cast<size_t>(pw));
    }
    if (Status st = file_->Write(out); !st.ok()) {
      broken_pipe_ = file_->broken_pipe();
      return st;
    }
    ++frames_;
    return Status::Ok();
  }
  Status Close() override {
    if (!file_) return Status::Ok();
    const Status st = file_->Commit();
    file_.reset();
    return st;
  }

 private:
  std::optional<OutputFile> file_;  // destroyed without Commit: the temporary file goes
  YuvConverter yuv_;
};

// Numbered PNGs (frame_000000.png, ...), each written atomically.
class PngFolderWriter final : public VideoWriter {
 public:
  Status Init(const std::string& path, int w, int h) {
    path_ = path;
    width_ = w;
    height_ = h;
    encoder_ = "png";
    std::error_code ec;
    fs::create_directories(path, ec);
    if (!fs::is_directory(path)) return IoError(path + ": cannot create the folder");
    return Status::Ok();
  }
  Status Write(const render::Image& frame) override {
    FBA_RETURN_IF_ERROR(CheckFrame(frame));
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(frames_));
    FBA_RETURN_IF_ERROR(WritePng((fs::path(path_) / name).string(), frame));
    ++frames_;
    return Status::Ok();
  }
  Status Close() override { return Status::Ok(); }
};

}  // namespace

Status VideoWriter::CheckFrame(const render::Image& frame) const {
  if (frame.width != width_ || frame.height != height_)
    return InvalidArgument(path_ + ": frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                           ", the video is " + std::to_string(width_) + "x" + std::to_string(height_));
  return Status::Ok();
}

Result<OutputKind> OutputKindForPath(const std::string& path) {
  if (path.empty()) return InvalidArgument("output path is empty");
  if (path == "-") return OutputKind::kY4m;
  if (path.back() == '/' || fs::is_directory(path)) return OutputKind::kPngFolder;
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".mp4") return OutputKind::kMp4;
  if (ext == ".y4m") return OutputKind::kY4m;
  return InvalidArgument(path + ": unknown output type; use .mp4, .y4m or a folder ending in '/'");
}

Result<Rational> FrameRateFraction(double fps) {
  if (!std::isfinite(fps) || fps <= 0 || fps > 1000)
    return InvalidArgument("frame rate " + std::to_string(fps) + " is not in (0, 1000]");
  const double ntsc = std::round(fps * 1.001);
  if (ntsc >= 1 && std::fabs(ntsc * 1000.0 / 1001.0 - fps) < 1e-4 * fps && std::fabs(ntsc - fps) > 1e-9)
    return Rational{static_cast<int>(ntsc) * 1000, 1001};
  for (int den = 1; den <= 1000; ++den) {
    const double num = std::round(fps * den);
    if (num >= 1 && std::fabs(num / den - fps) < 1e-9 * fps) return Rational{static_cast<int>(num), den};
  }
  return Rational{static_cast<int>(std::round(fps * 1000)), 1000};
}

Result<std::unique_ptr<VideoWriter>> VideoWriter::Open(const std::string& path, int width, int height, double fps,
                                                       const VideoOptions& options) {
  if (width < 1 || height < 1) return InvalidArgument(path + ": picture size must be positive");
  // FFmpeg's encoders chat on stderr (x264 statistics); keep only real errors.
  av_log_set_level(AV_LOG_ERROR);
  FBA_ASSIGN_OR_RETURN(OutputKind kind, OutputKindForPath(path));
  FBA_ASSIGN_OR_RETURN(Rational rate, FrameRateFraction(fps));
  switch (kind) {
    case OutputKind::kMp4: {
      auto w = std::make_unique<Mp4Writer>();
      FBA_RETURN_IF_ERROR(w->Init(path, width, height, rate, options));
      return std::unique_ptr<VideoWriter>(std::move(w));
    }
    case OutputKind::kY4m: {
      auto w = std::make_unique<Y4mWriter>();
      FBA_RETURN_IF_ERROR(w->Init(path, width, height, rate));
      return std::unique_ptr<VideoWriter>(std::move(w));
    }
    case OutputKind::kPngFolder: {
      auto w = std::make_unique<PngFolderWriter>();
      FBA_RETURN_IF_ERROR(w->Init(path, width, height));
      return std::unique_ptr<VideoWriter>(std::move(w));
    }
  }
  return InvalidArgument(path + ": unknown output type");
}

Result<VideoInfo> ProbeVideo(const std::string& path) {
  AVFormatContext* fmt = nullptr;
  int err = avformat_open_input(&fmt, path.c_str(), nullptr, nullptr);
  if (err < 0) return IoError(path + ": cannot open as a video: " + AvError(err));
  struct Closer {
    AVFormatContext** f;
    ~Closer() { avformat_close_input(f); }
  } closer{&fmt};
  if ((err = avformat_find_stream_info(fmt, nullptr)) < 0) return ParseError(path + ": no stream information: " + AvError(err));
  const int index = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) return ParseError(path + ": no video stream");
  const AVStream* st = fmt->streams[index];
  VideoInfo info;
  info.width = st->codecpar->width;
  info.height = st->codecpar->height;
  const AVRational rate = st->avg_frame_rate.num > 0 ? st->avg_frame_rate : st->r_frame_rate;
  info.fps = rate.den > 0 ? av_q2d(rate) : 0;
  info.codec = avcodec_get_name(st->codecpar->codec_id);
  AVPacket* pkt = av_packet_alloc();
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == index) ++info.frames;
    av_packet_unref(pkt);
  }
  av_packet_free(&pkt);
  return info;
}

}  // namespace fba::video
