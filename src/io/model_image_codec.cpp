#include "io/model_image_codec.h"

#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "physics/input_error.h"

// stb is third-party code: compile it with static linkage (no symbol clashes
// with other users of stb) and without our warning set.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wpedantic"
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO  // files are read through std::ifstream
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace papilio::io::detail {
namespace {
// Best zlib effort (the texture dominates the .glb size); set once, before main.
[[maybe_unused]] const bool png_level_set = (stbi_write_png_compression_level = 9, true);
}  // namespace

scene::Texture decode_image(std::span<const std::uint8_t> encoded, const std::string& what_for_messages) {
  if (encoded.empty() || encoded.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw InputError("image " + what_for_messages + " is empty or too large; expected a PNG or JPEG");
  }
  int width = 0;
  int height = 0;
  int channels_in_file = 0;
  stbi_uc* pixels = stbi_load_from_memory(encoded.data(), static_cast<int>(encoded.size()), &width, &height,
                                          &channels_in_file, 4);
  if (pixels == nullptr) {
    throw InputError("image " + what_for_messages + " cannot be decoded (" + stbi_failure_reason() +
                     "); expected a PNG or JPEG");
  }
  scene::Texture texture;
  texture.width = width;
  texture.height = height;
  texture.rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  stbi_image_free(pixels);
  return texture;
}

scene::Texture read_image_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError("texture file " + path.string() + " cannot be opened; it must exist next to the model");
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_image(bytes, path.string());
}

std::vector<std::uint8_t> encode_png(const scene::Texture& texture) {
  const std::size_t expected =
      static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.height) * 4;
  if (texture.width <= 0 || texture.height <= 0 || texture.rgba.size() != expected) {
    throw std::runtime_error("encode_png: texture " + std::to_string(texture.width) + "x" +
                             std::to_string(texture.height) + " has " + std::to_string(texture.rgba.size()) +
                             " bytes of RGBA, expected " + std::to_string(expected));
  }
  std::vector<std::uint8_t> png;
  auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
  };
  if (stbi_write_png_to_func(append, &png, texture.width, texture.height, 4, texture.rgba.data(),
                             texture.width * 4) == 0) {
    throw std::runtime_error("encode_png: stb_image_write failed");
  }
  return png;
}

}  // namespace papilio::io::detail
