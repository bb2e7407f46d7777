#pragma once
// Internal: the bound read buffer back as floats, rows flipped to top-down
// (the EXR path's beauty and data passes).

#include "base/linear_image.h"

namespace papilio::render::detail {

// glReadPixels of the current GL_READ_FRAMEBUFFER's read buffer: 4 channels
// (RGBA) per pixel.
void read_float_pixels(int width_px, int height_px, LinearImage& out);

}  // namespace papilio::render::detail
