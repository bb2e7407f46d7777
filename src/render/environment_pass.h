#pragma once
// Internal: the ground plane (checker, sun shadow), the sky gradient and the
// composite of the model layer over them. None is drawn in transparent mode.

#include "render/frame_constants.h"
#include "render/shader_program.h"
#include "render/shadow_map.h"

namespace papilio::render::detail {

class EnvironmentPass {
 public:
  EnvironmentPass();

  void draw_ground(const scene::FrameDrawList& frame, const FrameConstants& constants,
                   const ShadowMap& shadow_map) const;
  // Draw last, depth test GL_LEQUAL: the sky sits exactly at the far plane.
  void draw_sky(const scene::FrameDrawList& frame, const FrameConstants& constants) const;
  // Blends the resolved model layer (premultiplied) over what is drawn.
  void composite_layer(GLuint layer_texture) const;

 private:
  GlObject empty_vertex_array_;  // core profile needs a VAO bound even without attributes

  ShaderProgram ground_;
  LightingUniforms ground_lighting_;
  GLint center_xz_, half_extent_, ground_y_, ground_world_to_clip_, tile_, ground_a_, ground_b_,
      camera_, fade_start_, fade_end_, shadows_, world_to_shadow_uv_, shadow_texel_;

  ShaderProgram sky_;
  LightingUniforms sky_lighting_;
  GLint clip_to_world_;

  ShaderProgram composite_;
};

}  // namespace papilio::render::detail
