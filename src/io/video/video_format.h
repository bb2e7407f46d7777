#pragma once
// Which video a render's output path asks for, by its extension (lower case):
//   .mp4  H.264 (libx264), yuv420p, CRF render.video_crf;
//   .webm VP9 (libvpx-vp9), yuv420p, constant quality at the same CRF;
//   .mov  ProRes 4444 (prores_ks), 10-bit 4:4:4, with alpha when transparent.
// Anything else is not a video (the PNG sequence takes it).

#include <filesystem>
#include <optional>
#include <string>

namespace papilio::io {

enum class VideoCodec { h264, vp9, prores_4444 };

struct VideoFormat {
  VideoCodec codec = VideoCodec::h264;
  std::string container;  // libavformat's muxer name: "mp4", "webm", "mov"
  std::string encoder;    // libavcodec's encoder name
  bool alpha = false;     // ProRes 4444 carries the transparent render's alpha
};

std::optional<VideoFormat> video_format_for(const std::filesystem::path& output, bool transparent);

// A human name for messages: "H.264 MP4", "VP9 WebM", "ProRes 4444 MOV".
std::string video_format_name(const VideoFormat& format);

}  // namespace papilio::io
