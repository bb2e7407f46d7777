#pragma once
// Motion blur: the mean of sub-frame images, in linear light and with
// premultiplied alpha (averaging sRGB bytes would darken moving edges).

#include <vector>

#include "base/image.h"

namespace papilio::scene {

// All images must share one size; returns a straight-alpha sRGB image.
Image average_images(const std::vector<Image>& images);

}  // namespace papilio::scene
