#pragma once
// Internal: the environment behind the model layer (ground with the sun's
// shadow, sky), and the composite of the model layer over what is drawn.
// Ground and sky are not drawn in transparent mode; the composite always is.

#include "render/frame_bounds.h"
#include "render/frame_constants.h"
#include "render/shader_program.h"
#include "render/shadow_map.h"

namespace papilio::render::detail {

class EnvironmentPass {
 public:
  EnvironmentPass();

  // Ground (unshadowed) or sky on every pixel of the bound target, one
  // full-screen pass ray cast per pixel; no depth buffer needed.
  void draw_background(const scene::FrameDrawList& frame, const FrameConstants& constants) const;
  // The same, with PCF shadow taps where the ground lies in
  // bounds.shadow_region_uv: one pass, so the ground's noise is computed once
  // a pixel (a second pass over the shadowed region cost the meadow ~10 ms a
  // frame at 720p). Draws draw_background's when nothing casts a shadow.
  void draw_background_with_shadow(const scene::FrameDrawList& frame, const FrameConstants& constants,
                          const FrameBounds& bounds, const ShadowMap& shadow_map) const;
  // Blends the model layer (premultiplied) over what is drawn, inside `box`.
  // `samples` > 0: the layer is a GL_TEXTURE_2D_MULTISAMPLE averaged here.
  void composite_layer(GLuint layer_texture, int samples, const PixelBox& box) const;

 private:
  struct GroundUniforms {
    GroundUniforms(const ShaderProgram& program);
    void set(const scene::FrameDrawList& frame, const FrameConstants& constants) const;
    LightingUniforms lighting;
    GLint clip_to_world, ground_y, half_extent, tile, ground_a, ground_b, camera, fade_start,
        fade_end, style;
  };

  GlObject empty_vertex_array_;  // core profile needs a VAO bound even without attributes

  ShaderProgram background_;
  GroundUniforms background_uniforms_;

  ShaderProgram shadowed_;
  GroundUniforms shadowed_uniforms_;
  GLint world_to_shadow_uv_, shadow_texel_, region_uv_;

  ShaderProgram composite_;
  ShaderProgram composite_ms_;
  GLint composite_ms_samples_;
};

}  // namespace papilio::render::detail
