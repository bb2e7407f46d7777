#pragma once
// The PNG encoder, in memory (the caller writes the file): rendered frames at
// a fast level, model textures (embedded in exports) at the smallest.
//
// Colour type follows the flag only, never the pixels: with_alpha -> 8-bit RGBA
// (straight alpha, as Image holds it); otherwise 8-bit RGB with alpha
// dropped. Deciding per frame by "is it fully opaque" would make one frame of a
// transparent sequence RGB and the next RGBA, and compositors (Nuke's Read,
// Blender's image strips) then treat the missing alpha inconsistently.
//
// The bytes depend only on (image, with_alpha, deflate_level): no timestamps,
// no text chunks, a fixed row filter. Safe to call from several threads at once.

#include <cstdint>
#include <vector>

#include "base/image.h"

namespace papilio::io {

// libdeflate levels (1..12). Frames: level 6 is ~5% smaller but ~1.8x slower,
// level 9 is 5-15x slower. Textures are encoded once per export: smallest wins.
inline constexpr int kFrameDeflateLevel = 4;
inline constexpr int kTextureDeflateLevel = 12;

std::vector<std::uint8_t> encode_png(const Image& image, bool with_alpha,
                                     int deflate_level = kFrameDeflateLevel);

// The same bytes, consuming the image: RGB is packed in place in its own
// buffer, which spares a frame-sized copy per encode thread.
std::vector<std::uint8_t> encode_png(Image&& image, bool with_alpha,
                                     int deflate_level = kFrameDeflateLevel);

}  // namespace papilio::io
