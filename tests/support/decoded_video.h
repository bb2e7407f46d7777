#pragma once
// Tests' reader of papilio's videos, through libavformat/libavcodec: what a
// player sees (codec, size, rate, duration) and every frame back as 8-bit
// RGBA, converted with the colour matrix and range the stream is tagged with.
// Link PkgConfig::LIBAV.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include "base/image.h"

namespace papilio::testing {

struct DecodedVideo {
  std::string codec, pixel_format, profile;
  int width = 0, height = 0;
  double fps = 0;         // the stream's average frame rate
  double duration_s = 0;  // the container's
  std::vector<Image> frames;
};

inline DecodedVideo decode_video(const std::filesystem::path& file) {
  DecodedVideo v;
  AVFormatContext* in = nullptr;
  if (avformat_open_input(&in, file.c_str(), nullptr, nullptr) < 0)
    throw std::runtime_error("cannot open " + file.string());
  struct Closer {
    AVFormatContext** in;
    AVCodecContext* codec = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* sws = nullptr;
    ~Closer() {
      sws_freeContext(sws);
      av_packet_free(&packet);
      av_frame_free(&frame);
      avcodec_free_context(&codec);
      avformat_close_input(in);
    }
  } closer{&in};
  if (avformat_find_stream_info(in, nullptr) < 0) throw std::runtime_error("no stream info");
  const int index = av_find_best_stream(in, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) throw std::runtime_error("no video stream in " + file.string());
  const AVStream* stream = in->streams[index];
  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  closer.codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(closer.codec, stream->codecpar);
  if (avcodec_open2(closer.codec, decoder, nullptr) < 0) throw std::runtime_error("no decoder");
  v.codec = avcodec_get_name(stream->codecpar->codec_id);
  v.width = stream->codecpar->width;
  v.height = stream->codecpar->height;
  v.pixel_format = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream->codecpar->format));
  if (const char* p = avcodec_profile_name(stream->codecpar->codec_id, stream->codecpar->profile))
    v.profile = p;
  v.fps = av_q2d(stream->avg_frame_rate);
  v.duration_s = in->duration > 0 ? static_cast<double>(in->duration) / AV_TIME_BASE : 0;
  closer.frame = av_frame_alloc();
  closer.packet = av_packet_alloc();
  auto take_frames = [&] {
    while (avcodec_receive_frame(closer.codec, closer.frame) == 0) {
      AVFrame* f = closer.frame;
      if (closer.sws == nullptr) {
        closer.sws = sws_getContext(f->width, f->height, static_cast<AVPixelFormat>(f->format),
                                    f->width, f->height, AV_PIX_FMT_RGBA,
                                    SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
        const int matrix = f->colorspace == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_DEFAULT;
        sws_setColorspaceDetails(closer.sws, sws_getCoefficients(matrix),
                                 f->color_range == AVCOL_RANGE_JPEG ? 1 : 0,
                                 sws_getCoefficients(SWS_CS_DEFAULT), 1, 0, 1 << 16, 1 << 16);
      }
      Image image;
      image.width = f->width;
      image.height = f->height;
      image.rgba.resize(static_cast<std::size_t>(f->width) * f->height * 4);
      std::uint8_t* out[1] = {image.rgba.data()};
      const int stride[1] = {f->width * 4};
      sws_scale(closer.sws, f->data, f->linesize, 0, f->height, out, stride);
      v.frames.push_back(std::move(image));
    }
  };
  while (av_read_frame(in, closer.packet) >= 0) {
    if (closer.packet->stream_index == index) avcodec_send_packet(closer.codec, closer.packet);
    av_packet_unref(closer.packet);
    take_frames();
  }
  avcodec_send_packet(closer.codec, nullptr);
  take_frames();
  return v;
}

// Peak signal-to-noise ratio of the RGB channels, in dB (alpha ignored).
inline double psnr_rgb(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return 0;
  double squared = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    for (std::size_t c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a.rgba[i + c]) - b.rgba[i + c];
      squared += d * d;
      ++n;
    }
  const double mse = squared / static_cast<double>(n);
  return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace papilio::testing
