#pragma once
// A float raster, rows top to bottom: `channels` floats per pixel. The EXR
// path's beauty (linear light, premultiplied RGBA) and its data passes.

#include <cstddef>
#include <vector>

namespace papilio {

struct LinearImage {
  int width = 0;
  int height = 0;
  int channels = 4;
  std::vector<float> values;  // width * height * channels

  float* pixel(int x, int y) {
    return values.data() + (static_cast<std::size_t>(y) * width + x) * channels;
  }
  const float* pixel(int x, int y) const {
    return values.data() + (static_cast<std::size_t>(y) * width + x) * channels;
  }
};

}  // namespace papilio
