#pragma once
// Motion blur and depth of field: the mean of sub-frame images, in linear
// light and with premultiplied alpha (averaging sRGB bytes would darken
// moving edges). Image math on base's Image, so it lives beside it.

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "base/image.h"
#include "base/srgb.h"

namespace papilio {

// All images must share one size; returns a straight-alpha sRGB image.
inline Image average_images(const std::vector<Image>& images) {
  if (images.empty()) throw std::invalid_argument("average_images: no images");
  if (images.size() == 1) return images.front();
  static const std::array<double, 256> to_linear = [] {
    std::array<double, 256> t{};
    for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = srgb_to_linear(i / 255.0);
    return t;
  }();
  const Image& first = images.front();
  const std::size_t pixels =
      static_cast<std::size_t>(first.width) * static_cast<std::size_t>(first.height);
  std::vector<double> sum(pixels * 4, 0.0);
  for (const Image& im : images) {
    if (im.width != first.width || im.height != first.height)
      throw std::invalid_argument("average_images: sizes differ");
    for (std::size_t p = 0; p < pixels; ++p) {
      const double a = im.rgba[p * 4 + 3] / 255.0;
      for (std::size_t c = 0; c < 3; ++c) sum[p * 4 + c] += to_linear[im.rgba[p * 4 + c]] * a;
      sum[p * 4 + 3] += a;
    }
  }
  Image out{first.width, first.height, std::vector<std::uint8_t>(pixels * 4)};
  const double n = static_cast<double>(images.size());
  for (std::size_t p = 0; p < pixels; ++p) {
    const double a = sum[p * 4 + 3] / n;
    for (std::size_t c = 0; c < 3; ++c)
      out.rgba[p * 4 + c] = a > 0 ? linear_to_srgb_byte(sum[p * 4 + c] / n / a) : 0;
    out.rgba[p * 4 + 3] = static_cast<std::uint8_t>(std::lround(std::clamp(a, 0.0, 1.0) * 255.0));
  }
  return out;
}

}  // namespace papilio
