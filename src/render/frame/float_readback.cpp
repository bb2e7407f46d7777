#include "render/frame/float_readback.h"

#include <algorithm>
#include <cstddef>

#include <glad/gl.h>

#include "render/gl/gl_check.h"

namespace papilio::render::detail {

void read_float_pixels(int width_px, int height_px, LinearImage& out) {
  out.width = width_px;
  out.height = height_px;
  out.channels = 4;
  const std::size_t row = static_cast<std::size_t>(width_px) * 4u;
  out.values.resize(row * static_cast<std::size_t>(height_px));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_px, height_px, GL_RGBA, GL_FLOAT, out.values.data());
  check_gl("reading back float pixels");
  float* data = out.values.data();
  for (int top = 0, bottom = height_px - 1; top < bottom; ++top, --bottom)
    std::swap_ranges(data + static_cast<std::size_t>(top) * row,
                     data + static_cast<std::size_t>(top + 1) * row,
                     data + static_cast<std::size_t>(bottom) * row);
}

}  // namespace papilio::render::detail
