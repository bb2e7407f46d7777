#include "io/video/video_format.h"

#include "io/file/file_names.h"
#include "io/file/output_format.h"

namespace papilio::io {

std::optional<VideoFormat> video_format_for(const std::filesystem::path& output, bool transparent) {
  const std::string ext = lowercase_extension(output);
  const std::optional<OutputFormat> format =
      ext.size() > 1 ? output_format_named(ext.substr(1), kVideo) : std::nullopt;
  if (format == OutputFormat::mp4) return VideoFormat{VideoCodec::h264, "mp4", "libx264", false};
  if (format == OutputFormat::webm)
    return VideoFormat{VideoCodec::vp9, "webm", "libvpx-vp9", false};
  if (format == OutputFormat::mov)
    return VideoFormat{VideoCodec::prores_4444, "mov", "prores_ks", transparent};
  return std::nullopt;
}

std::string video_format_name(const VideoFormat& format) {
  switch (format.codec) {
    case VideoCodec::h264:
      return "H.264 MP4";
    case VideoCodec::vp9:
      return "VP9 WebM";
    case VideoCodec::prores_4444:
      return "ProRes 4444 MOV";
  }
  return "video";
}

}  // namespace papilio::io
