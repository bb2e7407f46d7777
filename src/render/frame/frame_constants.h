#pragma once
// Internal: per-frame values derived once from a FrameDrawList (matrices,
// normalised sun, shadow projection) and the checks on its user-facing values.

#include <glm/glm.hpp>

#include "render/gl/shader_program.h"
#include "scene/draw_list.h"

namespace papilio::render::detail {

struct FrameConstants {
  glm::mat4 world_to_clip{1.0f};
  glm::mat4 clip_to_world{1.0f};
  glm::mat4 world_to_light_clip{1.0f};
  glm::mat4 world_to_shadow_uv{1.0f};  // light clip remapped to [0,1]^3
  glm::vec3 sun_dir{0.0f, 1.0f, 0.0f};
  glm::vec3 sun_radiance{0.0f};
  bool ground = false;       // the ground is drawn (not transparent, not style none)
  bool shadows = false;      // ground receives a shadow this frame
  bool has_set = false;      // the frame has set items (a set's clip has them in every frame)
  bool set_shadows = false;  // ... and shadows: the set receives the sun's map too
  // The sun's map is drawn: something receives it.
  bool sun_map() const { return shadows || set_shadows; }
};

// Throws InputError for values no frame can be drawn with (mesh index out of
// range, zero sun direction, non-positive tile/radius/trail width, ...).
FrameConstants prepare_frame(const scene::FrameDrawList& frame, int mesh_count,
                             int shadow_map_size_px);

// Uniforms of lighting.glsl, looked up once per program.
struct LightingUniforms {
  explicit LightingUniforms(const ShaderProgram& program);
  void set(const scene::FrameDrawList& frame, const FrameConstants& constants) const;

  GLint sun_dir, sun_radiance, ambient, sky_zenith, sky_horizon, exposure, filmic, extra_dir,
      extra_radiance;
};

}  // namespace papilio::render::detail
