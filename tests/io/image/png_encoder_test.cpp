#include "io/image/png_encoder.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <vector>

// Decoder for round trips, and stb's own deflate as the baseline the
// libdeflate hook must beat. Static, so they cannot clash with papilio_io's copy.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#define STBI_WRITE_NO_STDIO
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace papilio::io {
namespace {

// A small stand-in for a render: smooth gradient, checkered "ground", a noisy
// patch, and (optionally) varying alpha.
papilio::Image test_image(int width, int height, bool varying_alpha) {
  papilio::Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
  std::uint32_t rng = 1234567;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &image.rgba[(std::size_t(y) * width + x) * 4];
      rng = rng * 1664525u + 1013904223u;
      const bool ground = y > height / 2;
      const bool dark = ((x / 8) + (y / 8)) % 2 == 0;
      const int noise = (x < width / 4) ? int(rng >> 28) : 0;
      p[0] = std::uint8_t(ground ? (dark ? 70 : 120) + noise : 90 + y / 2);
      p[1] = std::uint8_t(ground ? (dark ? 90 : 140) : 140 + y / 3 + noise);
      p[2] = std::uint8_t(ground ? 60 : 230 - x / 4);
      p[3] = varying_alpha ? std::uint8_t((x * 255) / (width - 1)) : 255;
    }
  }
  return image;
}

struct Decoded {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;  // as stored in the file
};

Decoded decode(const std::vector<std::uint8_t>& png) {
  Decoded d;
  unsigned char* pixels =
      stbi_load_from_memory(png.data(), int(png.size()), &d.width, &d.height, &d.channels, 0);
  if (pixels == nullptr) throw std::runtime_error(std::string("decode: ") + stbi_failure_reason());
  d.pixels.assign(pixels, pixels + std::size_t(d.width) * d.height * d.channels);
  stbi_image_free(pixels);
  return d;
}

TEST(PngWriter, RgbRoundTripDropsAlpha) {
  const papilio::Image image = test_image(97, 61, /*varying_alpha=*/true);
  const Decoded d = decode(encode_png(image, /*with_alpha=*/false));
  ASSERT_EQ(d.width, 97);
  ASSERT_EQ(d.height, 61);
  ASSERT_EQ(d.channels, 3);
  for (std::size_t i = 0; i < std::size_t(97 * 61); ++i) {
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(d.pixels[i * 3 + c], image.rgba[i * 4 + c]) << "pixel " << i << " channel " << c;
    }
  }
}

TEST(PngWriter, RgbaRoundTripKeepsStraightAlpha) {
  const papilio::Image image = test_image(64, 40, /*varying_alpha=*/true);
  const Decoded d = decode(encode_png(image, /*with_alpha=*/true));
  ASSERT_EQ(d.channels, 4);
  EXPECT_EQ(d.pixels, image.rgba);
}

TEST(PngWriter, ColourTypeFollowsTheFlagNotThePixels) {
  // An opaque frame of a transparent sequence stays RGBA, like its neighbours.
  const papilio::Image opaque = test_image(16, 16, /*varying_alpha=*/false);
  EXPECT_EQ(decode(encode_png(opaque, true)).channels, 4);
  EXPECT_EQ(decode(encode_png(opaque, false)).channels, 3);
}

TEST(PngWriter, RowsAreTopDown) {
  papilio::Image image{2, 2, {255, 0, 0, 255, 255, 0, 0, 255, 0, 0, 255, 255, 0, 0, 255, 255}};
  const Decoded d = decode(encode_png(image, false));
  EXPECT_EQ(d.pixels, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 255}));
}

TEST(PngWriter, BytesAreDeterministicAcrossCallsAndThreads) {
  const papilio::Image image = test_image(128, 96, true);
  const std::vector<std::uint8_t> reference = encode_png(image, true);
  EXPECT_EQ(encode_png(image, true), reference);

  std::vector<std::vector<std::uint8_t>> results(4);
  std::vector<std::thread> threads;
  for (auto& result : results) {
    threads.emplace_back([&] {
      for (int i = 0; i < 5; ++i) result = encode_png(image, true);
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& result : results) EXPECT_EQ(result, reference);
}

TEST(PngWriter, UsesLibdeflateNotStbsOwnDeflate) {
  // stb's built-in deflate uses only fixed Huffman codes; libdeflate's dynamic
  // codes are markedly smaller on the same filtered rows. If the
  // STBIW_ZLIB_COMPRESS hook were lost, the sizes would match stb's.
  const papilio::Image image = test_image(160, 120, false);
  std::vector<std::uint8_t> rgb;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    rgb.insert(rgb.end(), image.rgba.begin() + long(i), image.rgba.begin() + long(i) + 3);
  }
  std::vector<std::uint8_t> stb_own;
  stbi_write_force_png_filter = 1;  // the same "sub" filter papilio_io fixes
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(context);
        out->insert(out->end(), static_cast<std::uint8_t*>(data),
                    static_cast<std::uint8_t*>(data) + size);
      },
      &stb_own, image.width, image.height, 3, rgb.data(), image.width * 3);
  const std::vector<std::uint8_t> ours = encode_png(image, false);
  EXPECT_NE(ours, stb_own);
  EXPECT_LT(double(ours.size()), 0.9 * double(stb_own.size()))
      << "ours " << ours.size() << " bytes, stb's deflate " << stb_own.size();
  EXPECT_EQ(decode(ours).pixels, decode(stb_own).pixels);
}

TEST(PngWriter, ConsumingOverloadGivesTheSameBytes) {
  for (bool alpha : {false, true}) {
    const papilio::Image image = test_image(97, 41, true);
    papilio::Image copy = image;
    EXPECT_EQ(encode_png(std::move(copy), alpha), encode_png(image, alpha)) << alpha;
  }
}

TEST(PngWriter, RejectsMalformedImages) {
  EXPECT_THROW(encode_png(papilio::Image{}, false), std::runtime_error);
  papilio::Image short_buffer{4, 4, std::vector<std::uint8_t>(10)};
  EXPECT_THROW(encode_png(short_buffer, false), std::runtime_error);
}

}  // namespace
}  // namespace papilio::io
