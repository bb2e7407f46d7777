#include "golden_image.h"

#include "io/model_image_codec.h"

namespace papilio::golden {

scene::Image decode_png(const std::vector<std::uint8_t>& encoded, const std::string& what) {
  // The same decoder that reads model textures (stb_image, RGBA8).
  scene::Texture t = io::detail::decode_image(encoded, "PNG " + what);
  return scene::Image{t.width, t.height, std::move(t.rgba)};
}

}  // namespace papilio::golden
