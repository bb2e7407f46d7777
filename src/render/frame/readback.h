#pragma once
// Internal (CPU only): turns the bytes glReadPixels gave into a Image:
// bottom-up rows -> top-down, and premultiplied -> straight alpha.
//
// Why un-premultiply: we clear to alpha 0 and MSAA averages coverage, so an
// edge pixel holds linear colour * coverage with alpha = coverage. Dividing in
// linear space (not on the sRGB bytes) restores the surface colour exactly.

#include "base/image.h"

namespace papilio::render::detail {

void flip_rows_in_place(Image& image);

// Pixels with alpha 255 are untouched, alpha 0 become (0,0,0,0).
void unpremultiply_srgb_in_place(Image& image);

}  // namespace papilio::render::detail
