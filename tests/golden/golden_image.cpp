#include "golden_image.h"

#include "io/image/image_decode.h"

namespace papilio::golden {

papilio::Image decode_png(const std::vector<std::uint8_t>& encoded, const std::string& what) {
  // The same decoder that reads model textures (stb_image, RGBA8).
  papilio::Image t = io::decode_image(encoded, "PNG " + what);
  return papilio::Image{t.width, t.height, std::move(t.rgba)};
}

}  // namespace papilio::golden
