#pragma once
// A rendered frame: 8-bit RGBA, rows top to bottom, sRGB-encoded colour,
// straight (not premultiplied) alpha. render/ produces it, io/ encodes it.

#include <cstdint>
#include <vector>

namespace papilio::scene {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes
};

}  // namespace papilio::scene
