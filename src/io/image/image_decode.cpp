#include "io/image/image_decode.h"

#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "base/input_error.h"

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
#pragma GCC diagnostic pop

namespace papilio::io {
Image decode_image(std::span<const std::uint8_t> encoded, const std::string& what_for_messages) {
  if (encoded.empty() ||
      encoded.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw InputError("image " + what_for_messages +
                     " is empty or too large; expected a PNG or JPEG");
  }
  int width = 0;
  int height = 0;
  int channels_in_file = 0;
  stbi_uc* pixels = stbi_load_from_memory(encoded.data(), static_cast<int>(encoded.size()), &width,
                                          &height, &channels_in_file, 4);
  if (pixels == nullptr) {
    throw InputError("image " + what_for_messages + " cannot be decoded (" + stbi_failure_reason() +
                     "); expected a PNG or JPEG");
  }
  Image texture;
  texture.width = width;
  texture.height = height;
  texture.rgba.assign(
      pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  stbi_image_free(pixels);
  return texture;
}

Image read_image_file(const std::filesystem::path& path) {
  // Only a regular file of bounded size: a FIFO would block, /dev/zero never ends.
  constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t{256} << 20;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw InputError("image file " + path.string() + " is missing or not a regular file");
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, error);
  if (error || file_bytes > kMaxImageFileBytes)
    throw InputError("image file " + path.string() + " is " + std::to_string(file_bytes) +
                     " bytes; an image file is at most " + std::to_string(kMaxImageFileBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError("image file " + path.string() + " cannot be opened (missing or unreadable)");
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  return decode_image(bytes, path.string());
}

}  // namespace papilio::io
