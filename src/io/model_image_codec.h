#pragma once
// PNG/JPEG <-> scene::Texture for the model importer and the glTF writer.
// Internal to io/: stb lives here, compiled with static linkage so it cannot
// clash with another copy of stb elsewhere in the program.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "scene/model.h"

namespace papilio::io::detail {

// Decodes a PNG/JPEG/... held in memory to 8-bit RGBA. `what_for_messages`
// names the image in the InputError thrown when it cannot be decoded.
scene::Texture decode_image(std::span<const std::uint8_t> encoded, const std::string& what_for_messages);

// Reads and decodes an image file; InputError naming the path on failure.
scene::Texture read_image_file(const std::filesystem::path& path);

// Encodes RGBA as PNG. Deterministic: the same texture gives the same bytes.
std::vector<std::uint8_t> encode_png(const scene::Texture& texture);

}  // namespace papilio::io::detail
