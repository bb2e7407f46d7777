#pragma once
// Internal: draws the frame's items (model meshes) twice: depth-only into the
// shadow map, and lit into the colour target.

#include "render/frame_constants.h"
#include "render/gpu_model.h"
#include "render/shader_program.h"

namespace papilio::render::detail {

class MeshPass {
 public:
  MeshPass();

  void draw_shadow_casters(const GpuModel& model, const scene::FrameDrawList& frame,
                           const FrameConstants& constants) const;
  void draw_lit(const GpuModel& model, const scene::FrameDrawList& frame,
                const FrameConstants& constants) const;

 private:
  ShaderProgram lit_;
  LightingUniforms lighting_;
  GLint model_to_world_, normal_to_world_, world_to_clip_, base_color_, use_texture_, alpha_cutoff_,
      camera_, translucency_, sheen_, fuzz_;
  ShaderProgram shadow_;
  GLint shadow_model_to_world_, shadow_world_to_light_, shadow_base_alpha_, shadow_use_texture_,
      shadow_alpha_cutoff_;
};

}  // namespace papilio::render::detail
