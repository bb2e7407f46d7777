#pragma once
// Internal: draws the frame's items (model meshes) depth-only into the shadow
// maps (the ground's and the model's own), and lit into the colour target.

#include "render/frame_constants.h"
#include "render/gpu_model.h"
#include "render/instances.h"
#include "render/self_shadow.h"
#include "render/shader_program.h"

namespace papilio::render::detail {

// The model's shadow on itself this frame: the sun's view and its depth map.
struct SelfShadowMap {
  SelfShadowView view;
  GLuint depth_texture = 0;
  int size_px = 0;
};

class MeshPass {
 public:
  MeshPass();

  // Depth from the sun through `world_to_light_clip`, into the bound map.
  // `self_map` offsets the depth by the slope: the model then receives its
  // own shadow without shadowing a surface with itself.
  // Only the items that can reach the map are drawn, instanced.
  void draw_shadow_casters(const GpuModel& model, const scene::FrameDrawList& frame,
                           const glm::mat4& world_to_light_clip, int map_size_px, bool self_map);
  // `self_shadow`: the map the model cast on itself (null: the sun is unoccluded).
  void draw_lit(const GpuModel& model, const scene::FrameDrawList& frame,
                const FrameConstants& constants, const SelfShadowMap* self_shadow,
                int target_height_px);

 private:
  ShaderProgram lit_;
  LightingUniforms lighting_;
  // One per pass: refilling the buffer a queued pass still reads would make
  // llvmpipe finish that pass first.
  InstanceBuffer shadow_instances_, lit_instances_;
  GLint world_to_clip_, base_color_, use_texture_, alpha_cutoff_, camera_, translucency_, sheen_,
      fuzz_, self_shadow_, world_to_self_uv_, self_texel_uv_, self_offset_m_;
  ShaderProgram shadow_;
  GLint shadow_world_to_light_, shadow_base_alpha_, shadow_use_texture_, shadow_alpha_cutoff_;
};

}  // namespace papilio::render::detail
