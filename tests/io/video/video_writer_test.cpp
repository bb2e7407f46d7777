// Videos written by io::VideoWriter and read back by libavformat/libavcodec:
// what a player sees, frame for frame; stopped early, a shorter clip that
// still plays; broken, nothing left on disk.
#include "io/video/video_writer.h"

#include <signal.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "support/command_line.h"
#include "support/decoded_video.h"
#include "support/input_error_of.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

// Frame k: a gradient with a yellow square that moves k pixels right, its
// edges ramped over 4 px as a rendered, antialiased edge is (a hard edge of
// saturated colour at an odd column is what 4:2:0 chroma cannot hold), and an
// alpha ramp from left (0) to right (255).
Image test_frame(int w, int h, int k) {
  Image image;
  image.width = w;
  image.height = h;
  image.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      const auto inside = [](double t, double lo, double hi) {
        return std::clamp(std::min(t - lo, hi - t) / 4.0 + 0.5, 0.0, 1.0);
      };
      const double square = inside(x + 0.5, 10.0 + k, 30.0 + k) * inside(y + 0.5, 20.0, 40.0);
      const auto mix = [square](double background, double fill) {
        return static_cast<std::uint8_t>(std::lround(background + square * (fill - background)));
      };
      p[0] = mix(40 + 150.0 * x / w, 230);
      p[1] = mix(60 + 120.0 * y / h, 200);
      p[2] = mix(140, 30);
      p[3] = static_cast<std::uint8_t>(255 * x / (w - 1));
    }
  return image;
}

fs::path write_clip(const std::string& name, bool transparent, int frames, int w = 96, int h = 64) {
  const fs::path dir = testing::fresh_folder("video", name);
  const fs::path target = dir / name;
  const auto format = video_format_for(target, transparent);
  EXPECT_TRUE(format.has_value());
  VideoWriterOptions o;
  o.width_px = w;
  o.height_px = h;
  o.fps = 24;
  VideoWriter writer(target, *format, o);
  for (int k = 0; k < frames; ++k) writer.submit(test_frame(w, h, k));
  writer.finish();
  EXPECT_EQ(writer.frames_written(), frames);
  return target;
}

std::size_t entries_in(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

TEST(VideoFormat, ChosenByTheExtension) {
  EXPECT_EQ(video_format_for("a/clip.mp4", false)->encoder, "libx264");
  EXPECT_EQ(video_format_for("clip.WEBM", false)->encoder, "libvpx-vp9");
  EXPECT_EQ(video_format_for("clip.mov", false)->encoder, "prores_ks");
  EXPECT_FALSE(video_format_for("clip.mov", false)->alpha);
  EXPECT_TRUE(video_format_for("clip.mov", true)->alpha);
  EXPECT_FALSE(video_format_for("clip.mp4", true)->alpha);  // H.264 has no alpha
  EXPECT_FALSE(video_format_for("f_####.png", false).has_value());
  EXPECT_FALSE(video_format_for("clip.mkv", false).has_value());
}

TEST(VideoWriter, EachFormatPlaysBackItsFramesAtItsRate) {
  struct Case {
    const char* name;
    const char* codec;
    const char* pixel_format;
  };
  for (const Case c : {Case{"clip.mp4", "h264", "yuv420p"}, Case{"clip.webm", "vp9", "yuv420p"},
                       Case{"clip.mov", "prores", "yuv444p12le"}}) {
    SCOPED_TRACE(c.name);
    const fs::path file = write_clip(c.name, false, 12);
    EXPECT_EQ(entries_in(file.parent_path()), 1u) << "a temporary file is left";
    const testing::DecodedVideo v = testing::decode_video(file);
    EXPECT_EQ(v.codec, c.codec);
    EXPECT_EQ(v.pixel_format, c.pixel_format);
    EXPECT_EQ(v.width, 96);
    EXPECT_EQ(v.height, 64);
    EXPECT_NEAR(v.fps, 24.0, 1e-9);
    EXPECT_NEAR(v.duration_s, 0.5, 1e-3);
    ASSERT_EQ(v.frames.size(), 12u);
    for (int k : {0, 6, 11}) {
      const double psnr =
          testing::psnr_rgb(v.frames[static_cast<std::size_t>(k)], test_frame(96, 64, k));
      EXPECT_GT(psnr, 35.0) << "frame " << k;
    }
  }
}

TEST(VideoWriter, ProResCarriesTheTransparentRendersAlpha) {
  const testing::DecodedVideo v = testing::decode_video(write_clip("alpha.mov", true, 3));
  EXPECT_EQ(v.pixel_format, "yuva444p12le");
  EXPECT_EQ(v.profile, "4444");
  ASSERT_EQ(v.frames.size(), 3u);
  const Image expected = test_frame(96, 64, 1);
  int worst = 0;
  for (std::size_t i = 3; i < expected.rgba.size(); i += 4)
    worst = std::max(worst, std::abs(v.frames[1].rgba[i] - expected.rgba[i]));
  EXPECT_LE(worst, 1);
}

TEST(VideoWriter, StoppedEarlyItFinalizesTheFramesAlreadyEncoded) {
  const fs::path dir = testing::fresh_folder("video", "cancelled");
  VideoWriterOptions o;
  o.width_px = 96;
  o.height_px = 64;
  o.fps = 24;
  VideoWriter writer(dir / "clip.mp4", *video_format_for("clip.mp4", false), o);
  for (int k = 0; k < 5; ++k) writer.submit(test_frame(96, 64, k));
  writer.cancel();
  writer.submit(test_frame(96, 64, 5));  // after the stop: dropped
  writer.finish();
  const testing::DecodedVideo v = testing::decode_video(dir / "clip.mp4");
  EXPECT_EQ(static_cast<std::int64_t>(v.frames.size()), writer.frames_written());
  EXPECT_LE(v.frames.size(), 5u);
  EXPECT_EQ(writer.frames_written() + writer.frames_dropped(), 6);
  EXPECT_EQ(entries_in(dir), 1u);
}

// Stopped before its first frame: no empty clip over what the target held.
TEST(VideoWriter, StoppedBeforeAnyFrameKeepsTheOldFile) {
  const fs::path dir = testing::fresh_folder("video", "none_encoded");
  { std::ofstream(dir / "clip.mp4") << "an older clip"; }
  VideoWriterOptions o;
  o.width_px = 96;
  o.height_px = 64;
  VideoWriter writer(dir / "clip.mp4", *video_format_for("clip.mp4", false), o);
  writer.cancel();
  writer.submit(test_frame(96, 64, 0));
  writer.finish();
  EXPECT_EQ(writer.frames_written(), 0);
  EXPECT_EQ(testing::file_text(dir / "clip.mp4"), "an older clip");
  EXPECT_EQ(entries_in(dir), 1u);
}

TEST(VideoWriter, NotFinishedLeavesNothing) {
  const fs::path dir = testing::fresh_folder("video", "unfinished");
  {
    VideoWriterOptions o;
    o.width_px = 96;
    o.height_px = 64;
    VideoWriter writer(dir / "clip.webm", *video_format_for("clip.webm", false), o);
    writer.submit(test_frame(96, 64, 0));
  }
  EXPECT_EQ(entries_in(dir), 0u);
}

TEST(VideoWriter, AFolderRemovedUnderItFailsAndLeavesNoFile) {
  const fs::path dir = testing::fresh_folder("video", "removed");
  VideoWriterOptions o;
  o.width_px = 96;
  o.height_px = 64;
  fs::create_directory(dir / "out");
  VideoWriter writer(dir / "out" / "clip.mp4", *video_format_for("clip.mp4", false), o);
  fs::remove_all(dir / "out");
  EXPECT_THROW(
      {
        for (int k = 0; k < 30; ++k) writer.submit(test_frame(96, 64, k));
        writer.finish();
      },
      std::exception);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A full disk, as the file-size limit makes it: writes fail with EFBIG.
TEST(VideoWriter, AFullDiskFailsAndLeavesNoFile) {
  const fs::path dir = testing::fresh_folder("video", "full");
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 64 * 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    VideoWriterOptions o;
    o.width_px = 256;
    o.height_px = 128;
    VideoWriter writer(dir / "clip.mov", *video_format_for("clip.mov", false), o);
    for (int k = 0; k < 40; ++k) writer.submit(test_frame(256, 128, k));
    writer.finish();
  } catch (const std::exception& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("clip.mov"), std::string::npos) << e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(entries_in(dir), 0u);
}

TEST(VideoWriter, RefusesWhatTheFormatCannotCarry) {
  VideoWriterOptions odd;
  odd.width_px = 97;
  odd.height_px = 64;
  const std::string msg = testing::input_error_of(
      [&] { check_video_options(*video_format_for("c.mp4", false), odd, "c.mp4"); });
  EXPECT_NE(msg.find("97x64"), std::string::npos) << msg;
  EXPECT_NE(msg.find("even"), std::string::npos) << msg;
  EXPECT_NO_THROW(check_video_options(*video_format_for("c.mov", false), odd, "c.mov"));
  VideoWriterOptions crf;
  crf.width_px = 96;
  crf.height_px = 64;
  crf.crf = 55;
  EXPECT_NE(testing::input_error_of([&] {
              check_video_options(*video_format_for("c.mp4", false), crf, "c.mp4");
            }).find("0 (lossless) to 51"),
            std::string::npos);
  EXPECT_NO_THROW(check_video_options(*video_format_for("c.webm", false), crf, "c.webm"));
}

}  // namespace
}  // namespace papilio::io
