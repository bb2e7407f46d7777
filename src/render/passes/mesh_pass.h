#pragma once
// Internal: draws the frame's items (model meshes) depth-only into the shadow
// maps (the ground's and the model's own), and lit into the colour target.

#include <array>
#include <optional>

#include "render/frame/frame_constants.h"
#include "render/gl/shader_program.h"
#include "render/model/gpu_model.h"
#include "render/model/instances.h"
#include "render/passes/self_shadow.h"

namespace papilio::render::detail {

// The model's shadow on itself this frame: the sun's view and its depth map.
struct SelfShadowMap {
  SelfShadowView view;
  GLuint depth_texture = 0;
  int size_px = 0;
};

// The sun's map over the ground and the set this frame (the ground's map,
// renderer.cpp): the set receives every caster's shadow from `world`, the
// butterflies the set's alone from `set_only` (their own come from the
// finer self-shadow map).
struct SetShadowMaps {
  glm::mat4 world_to_uv{1.0f};  // light clip remapped to [0,1]^3
  GLuint world = 0, set_only = 0;
  int size_px = 0;
  float texel_m = 0;          // one texel's side in metres
  glm::vec4 region_uv{0.0f};  // (u0, v0, u1, v1): the texels drawn this frame
};

class MeshPass {
 public:
  MeshPass();

  // Depth from the sun through `world_to_light_clip`, into the bound map.
  // `self_map` offsets the depth by the slope: the model then receives its
  // own shadow without shadowing a surface with itself.
  // Only the items that can reach the map are drawn, instanced.
  // `filter` picks the casters (instances.h).
  void draw_shadow_casters(const GpuModel& model, const scene::FrameDrawList& frame,
                           const glm::mat4& world_to_light_clip, int map_size_px, bool self_map,
                           ItemFilter filter = ItemFilter::all);
  // `self_shadow`: the map the model cast on itself (null: the sun is
  // unoccluded); `set_shadow`: the sun's map where the frame has a set.
  void draw_lit(const GpuModel& model, const scene::FrameDrawList& frame,
                const FrameConstants& constants, const SelfShadowMap* self_shadow,
                const SetShadowMaps* set_shadow, int target_height_px);

 private:
  // mesh.frag in one variant: the set's surfaces or a butterfly's, with a
  // texture or without (the file says why). Made on first use: most frames
  // need one or two of the four.
  struct LitProgram {
    LitProgram(bool set_surface, bool textured);
    ShaderProgram program;
    LightingUniforms lighting;
    GLint world_to_clip, base_color, alpha_cutoff, camera, translucency, sheen, fuzz, self_shadow,
        world_to_self_uv, self_texel_uv, self_offset_m, sun_shadow, world_to_sun_uv, sun_texel_uv,
        sun_offset_m, sun_region_uv;
    bool set_surface, textured;
  };
  // The variant, made if need be.
  const LitProgram& lit_program(bool set_surface, bool textured);

  std::array<std::optional<LitProgram>, 4> lit_;
  // One per pass: refilling the buffer a queued pass still reads would make
  // llvmpipe finish that pass first.
  InstanceBuffer shadow_instances_, lit_instances_;
  ShaderProgram shadow_;
  GLint shadow_world_to_light_, shadow_base_alpha_, shadow_use_texture_, shadow_alpha_cutoff_;
};

}  // namespace papilio::render::detail
