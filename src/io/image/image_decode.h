#pragma once
// Image decoding (PNG, JPEG, ... through stb_image, the one copy in papilio,
// compiled with static linkage): model textures, and frames read back by tests.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "base/image.h"

namespace papilio::io {

// Decodes a PNG/JPEG/... held in memory to 8-bit RGBA. `what_for_messages`
// names the image in the InputError thrown when it cannot be decoded.
Image decode_image(std::span<const std::uint8_t> encoded, const std::string& what_for_messages);

// Reads and decodes an image file; InputError naming the path on failure.
Image read_image_file(const std::filesystem::path& path);

}  // namespace papilio::io
