#include "io/video/video_writer.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "base/environment_error.h"
#include "base/input_error.h"
#include "io/file/staging.h"

namespace papilio::io {
namespace {

std::string av_error_text(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// CRF ranges: x264 0..51, libvpx 0..63; ProRes has none (its profile fixes the rate).
int max_crf(VideoCodec codec) { return codec == VideoCodec::vp9 ? 63 : 51; }

AVPixelFormat pixel_format(const VideoFormat& f) {
  if (f.codec == VideoCodec::prores_4444)
    return f.alpha ? AV_PIX_FMT_YUVA444P10LE : AV_PIX_FMT_YUV444P10LE;
  return AV_PIX_FMT_YUV420P;
}

}  // namespace

void check_video_options(const VideoFormat& format, const VideoWriterOptions& o,
                         const std::filesystem::path& target) {
  const std::string name = video_format_name(format);
  if (format.codec != VideoCodec::prores_4444 && (o.width_px % 2 != 0 || o.height_px % 2 != 0)) {
    throw InputError(target.string() + ": " + name + " (4:2:0) needs an even width and height; " +
                     std::to_string(o.width_px) + "x" + std::to_string(o.height_px) +
                     " is odd (set --size to even numbers, or render a .mov)");
  }
  if (format.codec != VideoCodec::prores_4444 && (o.crf < 0 || o.crf > max_crf(format.codec))) {
    throw InputError("render.video_crf " + std::to_string(o.crf) + ": " + name +
                     " allows 0 (lossless) to " + std::to_string(max_crf(format.codec)));
  }
  if (!(o.fps > 0) || !std::isfinite(o.fps))
    throw InputError("render.fps " + std::to_string(o.fps) + " must be > 0 for a video");
}

struct VideoWriter::Encoder {
  std::filesystem::path target, temp_path;
  VideoFormat format;
  VideoWriterOptions options;
  AVFormatContext* muxer = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::int64_t next_pts = 0;
  bool file_open = false;

  ~Encoder() {
    sws_freeContext(scaler);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    if (muxer != nullptr) {
      if (file_open) avio_closep(&muxer->pb);
      avformat_free_context(muxer);
    }
  }

  // A failing libav call while writing is the machine's (a full disk, a
  // folder removed under the render), named with libav's cause: exit 1,
  // not an internal error.
  [[noreturn]] void fail(const std::string& what, int code) const {
    throw EnvironmentError("writing " + target.string() + ": " + what + ": " + av_error_text(code));
  }

  void open() {
    // Our own messages name the file and the failing step; the encoders'
    // statistics would only clutter the progress line.
    av_log_set_level(AV_LOG_ERROR);
    const AVCodec* encoder = avcodec_find_encoder_by_name(format.encoder.c_str());
    if (encoder == nullptr)
      throw EnvironmentError("this FFmpeg has no " + format.encoder + " encoder for " +
                             video_format_name(format) + " (Debian's libavcodec59 has it)");
    int r = avformat_alloc_output_context2(&muxer, nullptr, format.container.c_str(),
                                           temp_path.c_str());
    if (r < 0 || muxer == nullptr) fail("no " + format.container + " muxer", r);
    stream = avformat_new_stream(muxer, nullptr);
    codec = avcodec_alloc_context3(encoder);
    frame = av_frame_alloc();
    packet = av_packet_alloc();
    if (stream == nullptr || codec == nullptr || frame == nullptr || packet == nullptr)
      throw std::bad_alloc();

    const AVRational rate = av_d2q(options.fps, 1 << 20);
    codec->width = options.width_px;
    codec->height = options.height_px;
    codec->time_base = av_inv_q(rate);
    codec->framerate = rate;
    codec->pix_fmt = pixel_format(format);
    // sRGB frames, tagged as HD video is: BT.709 primaries, matrix and curve,
    // studio range for the YUV codecs (what players assume).
    codec->color_primaries = AVCOL_PRI_BT709;
    codec->color_trc = AVCOL_TRC_BT709;
    codec->colorspace = AVCOL_SPC_BT709;
    codec->color_range = AVCOL_RANGE_MPEG;
    // One encode thread: the other core draws (llvmpipe), and a frame-threaded
    // encoder would hold more frames to flush when the render is stopped.
    codec->thread_count = 1;
    if ((muxer->oformat->flags & AVFMT_GLOBALHEADER) != 0)
      codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    AVDictionary* settings = nullptr;
    const std::string crf = std::to_string(options.crf);
    switch (format.codec) {
      case VideoCodec::h264:
        av_dict_set(&settings, "crf", crf.c_str(), 0);
        av_dict_set(&settings, "preset", "veryfast", 0);
        break;
      case VideoCodec::vp9:
        av_dict_set(&settings, "crf", crf.c_str(), 0);
        av_dict_set(&settings, "b", "0", 0);  // constant quality, no bitrate cap
        av_dict_set(&settings, "deadline", "good", 0);
        av_dict_set(&settings, "cpu-used", "4", 0);
        av_dict_set(&settings, "row-mt", "1", 0);
        break;
      case VideoCodec::prores_4444:
        av_dict_set(&settings, "profile", "4444", 0);
        av_dict_set(&settings, "vendor", "apl0", 0);  // what Apple's decoders expect
        break;
    }
    r = avcodec_open2(codec, encoder, &settings);
    av_dict_free(&settings);
    if (r < 0) fail("opening the " + format.encoder + " encoder", r);
    r = avcodec_parameters_from_context(stream->codecpar, codec);
    if (r < 0) fail("stream parameters", r);
    stream->time_base = codec->time_base;
    stream->avg_frame_rate = rate;

    frame->format = codec->pix_fmt;
    frame->width = codec->width;
    frame->height = codec->height;
    // ProRes writes each frame's own tags into its header.
    frame->color_primaries = codec->color_primaries;
    frame->color_trc = codec->color_trc;
    frame->colorspace = codec->colorspace;
    frame->color_range = codec->color_range;
    r = av_frame_get_buffer(frame, 0);
    if (r < 0) fail("frame buffer", r);
    scaler = sws_getContext(options.width_px, options.height_px, AV_PIX_FMT_RGBA, options.width_px,
                            options.height_px, codec->pix_fmt, SWS_BICUBIC | SWS_ACCURATE_RND,
                            nullptr, nullptr, nullptr);
    if (scaler == nullptr) throw std::runtime_error("swscale has no RGBA to YUV conversion");
    const int full_range = 1, studio_range = 0;
    sws_setColorspaceDetails(scaler, sws_getCoefficients(SWS_CS_DEFAULT), full_range,
                             sws_getCoefficients(SWS_CS_ITU709), studio_range, 0, 1 << 16, 1 << 16);

    r = avio_open(&muxer->pb, temp_path.c_str(), AVIO_FLAG_WRITE);
    if (r < 0) fail("creating " + temp_path.string(), r);
    file_open = true;
    AVDictionary* mux = nullptr;
    // The index first, so a player can start before the whole file has arrived.
    // And the colour tags in a 'colr' atom, which the MOV muxer leaves out
    // unless asked (ProRes players read them there).
    if (format.container == "mp4" || format.container == "mov")
      av_dict_set(&mux, "movflags", "+faststart+write_colr", 0);
    r = avformat_write_header(muxer, &mux);
    av_dict_free(&mux);
    if (r < 0) fail("the container header", r);
  }

  // Hands every packet the encoder has ready to the muxer; returns their bytes.
  std::uint64_t drain() {
    std::uint64_t bytes = 0;
    for (;;) {
      int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return bytes;
      if (r < 0) fail("encoding", r);
      // One frame each (the rate is constant): the muxer takes the last
      // sample's length from it.
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      bytes += static_cast<std::uint64_t>(packet->size);
      r = av_interleaved_write_frame(muxer, packet);  // takes the packet's data
      if (r < 0) fail("writing a packet", r);
    }
  }

  std::uint64_t encode(const Image& image) {
    int r = av_frame_make_writable(frame);
    if (r < 0) fail("frame buffer", r);
    // sws_scale reads four plane pointers and strides whatever the format.
    const std::uint8_t* rows[4] = {image.rgba.data(), nullptr, nullptr, nullptr};
    const int stride[4] = {image.width * 4, 0, 0, 0};
    sws_scale(scaler, rows, stride, 0, image.height, frame->data, frame->linesize);
    frame->pts = next_pts++;
    r = avcodec_send_frame(codec, frame);
    if (r < 0) fail("encoding frame " + std::to_string(frame->pts), r);
    return drain();
  }

  std::uint64_t finalize() {
    int r = avcodec_send_frame(codec, nullptr);  // flush
    if (r < 0) fail("flushing the encoder", r);
    const std::uint64_t bytes = drain();
    r = av_write_trailer(muxer);
    if (r < 0) fail("the container trailer", r);
    r = avio_closep(&muxer->pb);
    file_open = false;
    if (r < 0) fail("closing " + temp_path.string(), r);
    return bytes;
  }
};

VideoWriter::VideoWriter(std::filesystem::path target, VideoFormat format,
                         VideoWriterOptions options)
    : target_(std::move(target)),
      capacity_(options.queue_capacity == 0 ? 1 : options.queue_capacity),
      encoder_(std::make_unique<Encoder>()) {
  check_video_options(format, options, target_);
  encoder_->target = target_;
  encoder_->temp_path = temporary_path_for(target_);
  encoder_->format = std::move(format);
  encoder_->options = options;
  try {
    encoder_->open();
    thread_ = std::thread([this] { run(); });
  } catch (...) {
    const std::filesystem::path temp = encoder_->temp_path;
    encoder_.reset();  // closes the file first
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
}

VideoWriter::~VideoWriter() {
  {
    std::lock_guard lock(mutex_);
    cancelled_ = stopping_ = true;
    queue_.clear();
  }
  not_empty_.notify_all();
  not_full_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (encoder_ && !finished_) {
    const std::filesystem::path temp = encoder_->temp_path;
    encoder_.reset();  // closes the file first
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
  }
}

void VideoWriter::submit(Image&& image) {
  std::unique_lock lock(mutex_);
  if (finished_) throw std::logic_error("VideoWriter::submit after finish");
  if (image.width != encoder_->options.width_px || image.height != encoder_->options.height_px)
    throw std::logic_error("VideoWriter::submit: frame size differs from the video's");
  not_full_.wait(lock, [this] { return queue_.size() < capacity_ || cancelled_ || error_; });
  if (error_) std::rethrow_exception(error_);
  if (cancelled_) {
    ++frames_dropped_;
    return;
  }
  queue_.push_back(std::move(image));
  not_empty_.notify_one();
}

void VideoWriter::cancel() {
  std::lock_guard lock(mutex_);
  cancelled_ = true;
  frames_dropped_ += static_cast<std::int64_t>(queue_.size());
  queue_.clear();
  not_full_.notify_all();
}

void VideoWriter::run() {
  for (;;) {
    Image image;
    {
      std::unique_lock lock(mutex_);
      not_empty_.wait(lock, [this] { return !queue_.empty() || stopping_; });
      if (queue_.empty()) return;
      image = std::move(queue_.front());
      queue_.pop_front();
      not_full_.notify_one();
    }
    try {
      bytes_written_ += encoder_->encode(image);
      ++frames_written_;
      if (encoder_->options.on_encoded) encoder_->options.on_encoded();
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      cancelled_ = true;
      queue_.clear();
      not_full_.notify_all();
      return;
    }
  }
}

void VideoWriter::finish() {
  {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    stopping_ = true;
  }
  not_empty_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (error_) std::rethrow_exception(error_);
  // Stopped before its first frame: no clip, rather than an empty one over
  // whatever the target held (the destructor removes the temporary file).
  if (frames_written_ == 0) {
    const std::filesystem::path temp = encoder_->temp_path;
    encoder_.reset();  // closes the file first
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    finished_ = true;
    return;
  }
  bytes_written_ += encoder_->finalize();
  std::error_code error;
  std::filesystem::rename(encoder_->temp_path, target_, error);
  if (error)
    throw EnvironmentError("writing " + target_.string() + ": cannot move the finished clip " +
                           encoder_->temp_path.string() + " into place: " + error.message());
  finished_ = true;
}

}  // namespace papilio::io
