#include "golden_image.h"

// stb is third-party code: static linkage (no clash with io/'s own copy) and
// none of our warnings.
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
#define STBI_NO_STDIO
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace papilio::golden {

scene::Image decode_png(const std::vector<std::uint8_t>& encoded, const std::string& what) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(encoded.data(), static_cast<int>(encoded.size()), &w, &h,
                                          &channels, 4);
  if (!pixels) throw std::runtime_error("cannot decode PNG " + what + ": " + stbi_failure_reason());
  scene::Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(pixels, pixels + std::size_t(w) * std::size_t(h) * 4u);
  stbi_image_free(pixels);
  return image;
}

}  // namespace papilio::golden
