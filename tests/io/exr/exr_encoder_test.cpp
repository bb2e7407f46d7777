// An EXR frame encoded in memory and read back with OpenEXR's own API.
#include "io/exr/exr_encoder.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <Imath/half.h>
#include <ImfCompression.h>
#include <ImfInputFile.h>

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

// The lossless codecs on a frame bigger than their blocks (PIZ's 32 rows,
// ZIP's 16) and not a multiple of them, with noise that no codec shrinks:
// the float channels come back bit for bit, the half ones exactly as the
// half they were rounded to.
TEST(ExrEncoder, TheLosslessCodecsGiveBackEveryBit) {
  const int w = 61, h = 45;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<float> v(4 * n);
  std::mt19937 random(22);
  for (std::size_t i = 0; i < n; ++i) {
    const int x = static_cast<int>(i) % w, y = static_cast<int>(i) / w;
    v[4 * i] = 0.013f * static_cast<float>(x) - 0.4f + 1e-3f * static_cast<float>(random() % 100);
    v[4 * i + 1] = y < h / 2 ? 1e10f : 2.0f + std::ldexp(static_cast<float>(random() % 4096), -10);
    // Any bits a Cryptomatte id can have: every exponent but 0 and 255.
    std::uint32_t bits = static_cast<std::uint32_t>(random());
    if (((bits >> 23) & 255u) == 0 || ((bits >> 23) & 255u) == 255) bits ^= 1u << 23;
    std::memcpy(&v[4 * i + 2], &bits, sizeof bits);
    v[4 * i + 3] = x < w / 3 ? 0.0f : 1.0f;
  }
  ExrFrame f;
  f.width = w;
  f.height = h;
  f.channels = {{"R", false, v.data(), 4},
                {"Z", true, v.data() + 1, 4},
                {"CryptoObject00.R", true, v.data() + 2, 4},
                {"A", false, v.data() + 3, 4}};
  const std::pair<ExrCompression, Imf::Compression> codecs[] = {
      {ExrCompression::zip, Imf::ZIP_COMPRESSION},
      {ExrCompression::piz, Imf::PIZ_COMPRESSION},
      {ExrCompression::rle, Imf::RLE_COMPRESSION},
      {ExrCompression::zips, Imf::ZIPS_COMPRESSION},
      {ExrCompression::none, Imf::NO_COMPRESSION}};
  for (const auto& [compression, imf] : codecs) {
    const std::string name = exr_compression_name(compression);
    SCOPED_TRACE(name);
    const fs::path file = written("lossless_" + name, encode_exr(f, compression));
    EXPECT_EQ(Imf::InputFile(file.c_str()).header().compression(), imf);
    const testing::ExrContents c = testing::read_exr(file);
    ASSERT_EQ(c.width, w);
    ASSERT_EQ(c.height, h);
    ASSERT_EQ(c.channels.size(), 4u);
    EXPECT_TRUE(c.full_float.at("Z"));
    EXPECT_TRUE(c.full_float.at("CryptoObject00.R"));
    EXPECT_FALSE(c.full_float.at("R"));
    int wrong = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const int x = static_cast<int>(i) % w, y = static_cast<int>(i) / w;
      const float z = c.at("Z", x, y), id = c.at("CryptoObject00.R", x, y);
      wrong += std::memcmp(&z, &v[4 * i + 1], sizeof z) != 0;
      wrong += std::memcmp(&id, &v[4 * i + 2], sizeof id) != 0;
      wrong += c.at("R", x, y) != static_cast<float>(Imath::half(v[4 * i]));
      wrong += c.at("A", x, y) != v[4 * i + 3];
    }
    EXPECT_EQ(wrong, 0);
  }
}

TEST(ExrEncoder, EachCodecHasOpenExrsName) {
  EXPECT_STREQ(exr_compression_name(ExrCompression::zip), "zip");
  EXPECT_STREQ(exr_compression_name(ExrCompression::dwaa), "dwaa");
  EXPECT_STREQ(exr_compression_name(ExrCompression::piz), "piz");
  EXPECT_STREQ(exr_compression_name(ExrCompression::rle), "rle");
  EXPECT_STREQ(exr_compression_name(ExrCompression::zips), "zips");
  EXPECT_STREQ(exr_compression_name(ExrCompression::none), "none");
}

}  // namespace
}  // namespace papilio::io
