#include "render/frame/readback.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "base/srgb.h"

namespace papilio::render::detail {
namespace {

const std::array<float, 256>& srgb_decode_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (std::size_t i = 0; i < t.size(); ++i) {
      t[i] = srgb_to_linear(static_cast<float>(i) / 255.0f);
    }
    return t;
  }();
  return table;
}

}  // namespace

void flip_rows_in_place(Image& image) {
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 4u;
  std::uint8_t* data = image.rgba.data();
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(data + static_cast<std::size_t>(top) * row_bytes,
                     data + static_cast<std::size_t>(top + 1) * row_bytes,
                     data + static_cast<std::size_t>(bottom) * row_bytes);
  }
}

void unpremultiply_srgb_in_place(Image& image) {
  const std::array<float, 256>& decode = srgb_decode_table();
  std::uint8_t* p = image.rgba.data();
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  for (std::size_t i = 0; i < pixels; ++i, p += 4) {
    const std::uint8_t alpha = p[3];
    if (alpha == 255) continue;
    if (alpha == 0) {
      p[0] = p[1] = p[2] = 0;
      continue;
    }
    const float coverage = static_cast<float>(alpha) / 255.0f;
    for (int c = 0; c < 3; ++c) p[c] = linear_to_srgb_byte(decode[p[c]] / coverage);
  }
}

}  // namespace papilio::render::detail
