#pragma once
// Internal: draws the frame's items (model meshes) depth-only into the shadow
// maps (the ground's and the model's own), and lit into the colour target.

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
  ShaderProgram lit_;
  LightingUniforms lighting_;
  // One per pass: refilling the buffer a queued pass still reads would make
  // llvmpipe finish that pass first.
  InstanceBuffer shadow_instances_, lit_instances_;
  GLint world_to_clip_, base_color_, use_texture_, alpha_cutoff_, camera_, translucency_, sheen_,
      fuzz_, self_shadow_, world_to_self_uv_, self_texel_uv_, self_offset_m_, sun_shadow_,
      world_to_sun_uv_, sun_texel_uv_, sun_offset_m_, sun_region_uv_;
  ShaderProgram shadow_;
  GLint shadow_world_to_light_, shadow_base_alpha_, shadow_use_texture_, shadow_alpha_cutoff_;
};

}  // namespace papilio::render::detail
