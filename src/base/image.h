#pragma once
// A raster image: 8-bit RGBA, rows top to bottom, sRGB-encoded colour,
// straight (not premultiplied) alpha. Rendered frames and model textures
// alike: render/ produces frames, io/ encodes and decodes both.

#include <cstdint>
#include <vector>

namespace papilio {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes
};

}  // namespace papilio
