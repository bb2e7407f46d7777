// render --output clip.mp4|.webm|.mov: one video through FFmpeg's libraries,
// read back with libavformat/libavcodec as a player would.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "io/image/image_decode.h"
#include "support/command_line.h"
#include "support/decoded_video.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

std::size_t entries_in(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

TEST(VideoGLTest, AnMp4HoldsTheFramesTheirRateAndTheirPictures) {
  const fs::path dir = fresh_folder("video_cli", "mp4");
  const std::string common = "render --quiet --size 320x180 --frames 0-59";
  ASSERT_EQ(run_papilio(common + " --output " + (dir / "clip.mp4").string()).exit_code, 0);
  ASSERT_EQ(run_papilio("render --quiet --size 320x180 --frames 30 --output " +
                        (dir / "f_####.png").string())
                .exit_code,
            0);
  const DecodedVideo v = decode_video(dir / "clip.mp4");
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.pixel_format, "yuv420p");
  EXPECT_EQ(v.width, 320);
  EXPECT_EQ(v.height, 180);
  EXPECT_NEAR(v.fps, 60.0, 1e-9);
  EXPECT_NEAR(v.duration_s, 1.0, 1e-3);
  ASSERT_EQ(v.frames.size(), 60u);
  const double psnr = psnr_rgb(v.frames[30], io::read_image_file(dir / "f_0030.png"));
  std::printf("middle frame against its PNG: PSNR %.1f dB\n", psnr);
  EXPECT_GT(psnr, 35.0);
  EXPECT_EQ(entries_in(dir), 2u) << "only the clip and the PNG";
}

// --frames picks the frames; each still shows its own instant, and the
// container runs at the render's rate.
TEST(VideoGLTest, FramesAndRateCarryIntoTheClip) {
  const fs::path dir = fresh_folder("video_cli", "frames");
  const std::string common = "render --quiet --size 320x180 --fps 30";
  ASSERT_EQ(
      run_papilio(common + " --frames 150-164 --output " + (dir / "clip.webm").string()).exit_code,
      0);
  ASSERT_EQ(
      run_papilio(common + " --frames 157 --output " + (dir / "f_####.png").string()).exit_code, 0);
  const DecodedVideo v = decode_video(dir / "clip.webm");
  EXPECT_EQ(v.codec, "vp9");
  EXPECT_NEAR(v.fps, 30.0, 1e-9);
  EXPECT_NEAR(v.duration_s, 0.5, 1e-3);
  ASSERT_EQ(v.frames.size(), 15u);
  EXPECT_GT(psnr_rgb(v.frames[7], io::read_image_file(dir / "f_0157.png")), 35.0);
  EXPECT_LT(psnr_rgb(v.frames[6], io::read_image_file(dir / "f_0157.png")),
            psnr_rgb(v.frames[7], io::read_image_file(dir / "f_0157.png")));
}

TEST(VideoGLTest, ATransparentMovKeepsItsAlpha) {
  const fs::path dir = fresh_folder("video_cli", "mov");
  const std::string common = "render --quiet --size 320x180 --transparent --frames 300";
  ASSERT_EQ(run_papilio(common + " --output " + (dir / "clip.mov").string()).exit_code, 0);
  ASSERT_EQ(run_papilio(common + " --output " + (dir / "f_####.png").string()).exit_code, 0);
  const DecodedVideo v = decode_video(dir / "clip.mov");
  EXPECT_EQ(v.profile, "4444");
  ASSERT_EQ(v.frames.size(), 1u);
  const Image png = io::read_image_file(dir / "f_0300.png");
  int worst_alpha = 0, opaque = 0;
  for (std::size_t i = 3; i < png.rgba.size(); i += 4) {
    worst_alpha = std::max(worst_alpha, std::abs(v.frames[0].rgba[i] - png.rgba[i]));
    opaque += png.rgba[i] == 255;
  }
  EXPECT_GT(opaque, 100) << "the butterfly is in the frame";
  EXPECT_LE(worst_alpha, 1);
}

TEST(VideoGLTest, WhatAVideoCannotBeIsExit2BeforeAnythingIsWritten) {
  const fs::path dir = fresh_folder("video_cli", "refused");
  const CommandResult odd = run_papilio("render --quiet --size 321x180 --frames 0-2 --output " +
                                        (dir / "clip.mp4").string());
  EXPECT_EQ(odd.exit_code, 2);
  EXPECT_NE(odd.err.find("321x180 is odd"), std::string::npos) << odd.err;
  const CommandResult crf = run_papilio("render --quiet --set render.video_crf=64 --output " +
                                        (dir / "clip.mp4").string());
  EXPECT_EQ(crf.exit_code, 2);
  EXPECT_NE(crf.err.find("render.video_crf"), std::string::npos) << crf.err;
  const CommandResult sidecar =
      run_papilio("render --quiet --sidecar --frames 0-2 --output " + (dir / "clip.mp4").string());
  EXPECT_EQ(sidecar.exit_code, 2);
  EXPECT_NE(sidecar.err.find("--sidecar clip"), std::string::npos) << sidecar.err;
  EXPECT_EQ(entries_in(dir), 0u);
}

// The probe's "internal error"s: a full disk during a .mov render and the
// output folder removed during an mp4 render are the machine's failures,
// exit 1 with the cause named, and leave no temporary file.
TEST(VideoGLTest, AFullDiskIsExitOneNamedNotAnInternalError) {
  const fs::path dir = fresh_folder("video_cli", "full_disk");
  // ulimit -f 64: writes past 64 KB fail with EFBIG, as a full disk fails with ENOSPC.
  const CommandResult r =
      run_command("bash -c 'trap \"\" XFSZ; ulimit -f 64; exec " + std::string(PAPILIO_BINARY_DIR) +
                  "/papilio render --quiet --size 320x180 --frames 0-59 --output " +
                  (dir / "clip.mov").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("papilio: error: writing " + (dir / "clip.mov").string()), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_EQ(entries_in(dir), 0u) << "a temporary file was left behind";
}

TEST(VideoGLTest, AnOutputFolderRemovedMidRenderIsExitOneNamed) {
  const fs::path dir = fresh_folder("video_cli", "removed");
  const fs::path out = dir / "sub";
  // In the background; the folder goes once the clip's temporary file is there.
  const std::string log = (dir / "err.txt").string();
  const std::string command = "bash -c '" + std::string(PAPILIO_BINARY_DIR) +
                              "/papilio render --quiet --size 320x180 --frames 0-299 --output " +
                              (out / "clip.mp4").string() + " 2>" + log + "; echo $? > " +
                              (dir / "code.txt").string() + "' &";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  auto started = [&] {
    std::error_code ec;
    return fs::exists(out, ec) && !fs::is_empty(out, ec);
  };
  while (!started() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  fs::remove_all(out);
  while (!fs::exists(dir / "code.txt") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the echo's write
  EXPECT_EQ(file_text(dir / "code.txt"), "1\n") << file_text(log);
  EXPECT_NE(file_text(log).find("papilio: error: writing"), std::string::npos) << file_text(log);
  EXPECT_EQ(file_text(log).find("internal error"), std::string::npos) << file_text(log);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace papilio::testing
