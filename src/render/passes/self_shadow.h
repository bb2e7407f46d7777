#pragma once
// Internal (CPU only): the sun's view fitted to the model alone, for the
// shadows the butterfly casts on itself (wings onto the body, one wing onto
// the other). The ground's map spans metres at ~6 mm a texel, wider than the
// body is thick; this one spans the model's bounding sphere, so a 10 cm
// butterfly gets ~0.2 mm texels from a 512^2 map.

#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "render/frame/frame_bounds.h"

namespace papilio::render::detail {

struct SelfShadowView {
  glm::mat4 world_to_light_clip{1.0f};
  glm::mat4 world_to_uv{1.0f};  // light clip remapped to [0,1]^3
  float texel_m = 0.0f;         // one texel's side in metres
};

// Nothing when there are no meshes or their boxes are not finite. The view is
// a function of this frame's boxes alone; its radius is rounded up to a step
// of 2^(1/4) and its centre to whole texels, so the texels stay put while the
// wings sweep the bounds frame to frame.
std::optional<SelfShadowView> fit_self_shadow(std::span<const PlacedBox> meshes,
                                              const glm::vec3& sun_dir, int map_size_px);

}  // namespace papilio::render::detail
