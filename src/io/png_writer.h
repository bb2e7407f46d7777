#pragma once
// PNG encoding of rendered frames, in memory (the caller writes the file).
//
// Colour type follows the flag only, never the pixels: with_alpha -> 8-bit RGBA
// (straight alpha, as scene::Image holds it); otherwise 8-bit RGB with alpha
// dropped. Deciding per frame by "is it fully opaque" would make one frame of a
// transparent sequence RGB and the next RGBA, and compositors (Nuke's Read,
// Blender's image strips) then treat the missing alpha inconsistently.
//
// The bytes depend only on (image, with_alpha): no timestamps, no text chunks,
// a fixed row filter and a fixed compression level. Safe to call from several
// threads at once.

#include <cstdint>
#include <vector>

#include "scene/image.h"

namespace papilio::io {

std::vector<std::uint8_t> encode_png(const scene::Image& image, bool with_alpha);

// The same bytes, consuming the image: RGB is packed in place in its own
// buffer, which spares a frame-sized copy per encode thread.
std::vector<std::uint8_t> encode_png(scene::Image&& image, bool with_alpha);

}  // namespace papilio::io
