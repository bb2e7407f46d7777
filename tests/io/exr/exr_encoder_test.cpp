// An EXR frame encoded in memory and read back with OpenEXR's own API.
#include "io/exr/exr_encoder.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/command_line.h"
#include "support/read_exr.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

fs::path written(const std::string& name, const std::vector<std::uint8_t>& bytes) {
  const fs::path file = testing::fresh_folder("exr", name) / "f.exr";
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  return file;
}

// 8x4 pixels, 4 interleaved floats each: a ramp, a distance, an id bit pattern.
std::vector<float> pixels() {
  std::vector<float> v(8 * 4 * 4);
  for (int i = 0; i < 32; ++i) {
    v[4 * i] = 0.1f * static_cast<float>(i);
    v[4 * i + 1] = 3.0f + 0.0001234f * static_cast<float>(i);
    std::uint32_t bits = 0x4a3b2c1du + static_cast<std::uint32_t>(i);
    std::memcpy(&v[4 * i + 2], &bits, sizeof bits);
    v[4 * i + 3] = 1.0f;
  }
  return v;
}

ExrFrame frame_of(const std::vector<float>& v) {
  ExrFrame f;
  f.width = 8;
  f.height = 4;
  f.channels = {{"R", false, v.data(), 4},
                {"Z", true, v.data() + 1, 4},
                {"CryptoObject00.R", true, v.data() + 2, 4},
                {"A", false, v.data() + 3, 4}};
  f.strings = {{"cryptomatte/abcdef0/name", "CryptoObject"}};
  f.floats = {{"focalLength_mm", 35.5f}};
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(1.0f, 2.0f, 3.0f, 1.0f);  // a translation, glm column 3
  f.world_to_camera = m;
  return f;
}

TEST(ExrEncoder, ChannelsTypesValuesAndHeaderSurviveTheRoundTrip) {
  for (const ExrCompression compression : {ExrCompression::zip, ExrCompression::dwaa}) {
    const bool dwaa = compression == ExrCompression::dwaa;
    SCOPED_TRACE(dwaa ? "dwaa" : "zip");
    const std::vector<float> v = pixels();
    const testing::ExrContents c =
        testing::read_exr(written(dwaa ? "dwaa" : "zip", encode_exr(frame_of(v), compression)));
    EXPECT_EQ(c.compression, dwaa ? "dwaa" : "zip");
    EXPECT_EQ(c.width, 8);
    EXPECT_EQ(c.height, 4);
    ASSERT_EQ(c.channels.size(), 4u);
    EXPECT_FALSE(c.full_float.at("R"));
    EXPECT_TRUE(c.full_float.at("Z"));
    for (int i = 0; i < 32; ++i) {
      const int x = i % 8, y = i / 8;
      // Half keeps 11 bits; DWAA's loss is for half colour channels only.
      EXPECT_NEAR(c.at("R", x, y), v[4 * i], dwaa ? 0.02 : 0.002 * v[4 * i] + 1e-3);
      EXPECT_EQ(c.at("Z", x, y), v[4 * i + 1]);  // float, bit for bit
      float id = c.at("CryptoObject00.R", x, y);
      EXPECT_EQ(std::memcmp(&id, &v[4 * i + 2], sizeof id), 0) << "id bits changed at " << i;
    }
    EXPECT_EQ(c.strings.at("cryptomatte/abcdef0/name"), "CryptoObject");
    EXPECT_FLOAT_EQ(c.floats.at("focalLength_mm"), 35.5f);
    // Imath's row-vector matrix keeps the translation in its last row.
    const Imath::M44f& w = c.matrices.at("worldToCamera");
    EXPECT_FLOAT_EQ(w[3][0], 1.0f);
    EXPECT_FLOAT_EQ(w[3][1], 2.0f);
    EXPECT_FLOAT_EQ(w[3][2], 3.0f);
  }
}

}  // namespace
}  // namespace papilio::io
