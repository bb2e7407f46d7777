// Reading images: only regular files (a FIFO would block, a folder is no
// image), and what the PNG encoder writes reads back to the same pixels.
#include "io/image/image_decode.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "base/input_error.h"
#include "io/image/png_encoder.h"
#include "support/input_error_of.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;
using papilio::testing::input_error_of;

class ImageDecode : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("papilio_image_decode_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ImageDecode, WhatTheEncoderWritesReadsBackToTheSamePixels) {
  Image image{3, 2, {}};
  for (int i = 0; i < 3 * 2 * 4; ++i) image.rgba.push_back(static_cast<std::uint8_t>(i * 10));
  for (const int level : {kFrameDeflateLevel, kTextureDeflateLevel}) {
    const std::vector<std::uint8_t> png = encode_png(image, /*with_alpha=*/true, level);
    std::ofstream(dir_ / "t.png", std::ios::binary)
        .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    const Image back = read_image_file(dir_ / "t.png");
    EXPECT_EQ(back.width, 3);
    EXPECT_EQ(back.height, 2);
    EXPECT_EQ(back.rgba, image.rgba) << "level " << level;
  }
}

TEST_F(ImageDecode, AFolderAFifoOrAMissingFileIsAnInputErrorNamingIt) {
  fs::create_directory(dir_ / "folder.png");
  ASSERT_EQ(::mkfifo((dir_ / "pipe.png").c_str(), 0600), 0);
  for (const char* name : {"folder.png", "pipe.png", "missing.png"}) {
    const std::string message = input_error_of([&] { read_image_file(dir_ / name); });
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_NE(message.find("not a regular file"), std::string::npos) << message;
  }
  EXPECT_NE(input_error_of([] { read_image_file("/dev/zero"); }).find("not a regular file"),
            std::string::npos);
}

}  // namespace
}  // namespace papilio::io
