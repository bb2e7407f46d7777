#include "render/passes/self_shadow.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace papilio::render::detail {

std::optional<SelfShadowView> fit_self_shadow(std::span<const PlacedBox> meshes,
                                              const glm::vec3& sun_dir, int map_size_px) {
  if (meshes.empty() || map_size_px <= 0) return std::nullopt;
  glm::vec3 lo{INFINITY}, hi{-INFINITY};
  for (const PlacedBox& box : meshes) {
    for (const glm::vec4& corner : box_corners(box)) {
      const glm::vec3 world(box.model_to_world * corner);
      // min/max would skip a NaN silently.
      if (!std::isfinite(world.x + world.y + world.z)) return std::nullopt;
      lo = glm::min(lo, world);
      hi = glm::max(hi, world);
    }
  }
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float half_diagonal = 0.5f * glm::length(hi - lo);
  if (!std::isfinite(half_diagonal) || !std::isfinite(glm::dot(centre, centre)) ||
      !(half_diagonal > 0.0f)) {
    return std::nullopt;
  }
  // Steps of 2^(1/4) from 1 mm: the texel size changes only when the bounds
  // grow or shrink by 19 %, not on every frame of a flap.
  const float steps = std::ceil(4.0f * std::log2(half_diagonal / 1e-3f));
  // Margin of one texel per side so the PCF taps at the rim stay inside.
  const float radius_m = 1e-3f * std::exp2(std::fmax(steps, 0.0f) / 4.0f) *
                         (1.0f + 2.0f / static_cast<float>(map_size_px));

  const glm::vec3 up = std::fabs(sun_dir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  // Rotation-only view, as the ground map's: world points map to fixed texels.
  const glm::mat4 view = glm::lookAt(sun_dir, glm::vec3(0.0f), up);
  const float texel_m = 2.0f * radius_m / static_cast<float>(map_size_px);
  const glm::vec4 c = view * glm::vec4(centre, 1.0f);
  const float cx = std::round(c.x / texel_m) * texel_m;
  const float cy = std::round(c.y / texel_m) * texel_m;
  // The sphere's depth range, widened by a texel: nearer than a hair's width
  // of depth precision is wasted on empty space.
  const float depth_half_m = radius_m + texel_m;
  SelfShadowView v;
  v.world_to_light_clip = glm::ortho(cx - radius_m, cx + radius_m, cy - radius_m, cy + radius_m,
                                     -c.z - depth_half_m, -c.z + depth_half_m) *
                          view;
  v.world_to_uv = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) *
                  glm::scale(glm::mat4(1.0f), glm::vec3(0.5f)) * v.world_to_light_clip;
  v.texel_m = texel_m;
  return v;
}

}  // namespace papilio::render::detail
