#pragma once
// Internal: the environment behind the model layer (ground with the sun's
// shadow, sky), and the composite of the model layer into the output.
// Ground and sky are not drawn in transparent mode; the composite always is.

#include <array>
#include <memory>
#include <vector>

#include "render/frame/frame_bounds.h"
#include "render/frame/frame_constants.h"
#include "render/gl/shader_program.h"
#include "render/passes/shadow_map.h"

namespace papilio::render::detail {

class EnvironmentPass {
 public:
  EnvironmentPass();

  // Ground or sky on every pixel of the bound target, ray cast per pixel (no
  // depth buffer). The work is split by screen boxes, because llvmpipe runs
  // every branch of a shader under a mask and would pay for the ground's
  // noise on the sky and for the shadow taps on unshadowed ground:
  //  - outside bounds.ground, the sky alone;
  //  - inside bounds.ground and bounds.shadow_screen, the ground with PCF
  //    shadow taps where it lies in bounds.shadow_region_uv (one pass, so
  //    the noise is computed once a pixel), when `shadow_map` is given and
  //    something casts a shadow;
  //  - elsewhere in bounds.ground, the unshadowed ground.
  // Each pixel gets what the one-pass shader gave: the boxes are conservative.
  // `beneath`: under what the target holds (premultiplied, "under"), and not
  // where composite_layer marked it covered (its quad's depth, 0.25, passes
  // GL_GREATER where the mark is 0); else written over every pixel.
  void draw_background(const scene::FrameDrawList& frame, const FrameConstants& constants,
                       const FrameBounds& bounds, const ShadowMap* shadow_map, bool beneath) const;
  // The model layer (premultiplied) into the bound output inside `box`:
  // blended over what is drawn, or (`mark_covered`) written with a depth
  // that marks where every sample is covered: there 0.5 + the farthest
  // sample's depth / 2 (in [0.5, 1]), elsewhere 0, for the environment and
  // plants to go beneath, and plants in front to be drawn over
  // (plant_pass.h). `samples` > 0: the layer and its depth are
  // GL_TEXTURE_2D_MULTISAMPLE, averaged here.
  void composite_layer(GLuint layer_texture, GLuint layer_depth_texture, int samples,
                       const PixelBox& box, bool mark_covered) const;

 private:
  struct GroundUniforms {
    GroundUniforms(const ShaderProgram& program);
    void set(const scene::FrameDrawList& frame, const FrameConstants& constants) const;
    LightingUniforms lighting;
    GLint clip_to_world, ground_y, half_extent, tile, ground_a, ground_b, camera, fade_start,
        fade_end;
  };
  // One style's programs: environment.glsl is specialised by STYLE.
  struct StylePrograms {
    explicit StylePrograms(scene::EnvironmentStyle style);
    ShaderProgram sky;
    GroundUniforms sky_uniforms;
    ShaderProgram ground;
    GroundUniforms ground_uniforms;
    ShaderProgram shadowed;
    GroundUniforms shadowed_uniforms;
    GLint world_to_shadow_uv, shadow_texel, region_uv;
  };
  // Compiled on first use: a renderer draws one style, mostly.
  const StylePrograms& programs(scene::EnvironmentStyle style) const;

  GlObject empty_vertex_array_;  // core profile needs a VAO bound even without attributes
  mutable std::array<std::unique_ptr<StylePrograms>, 4> styles_;

  // The composite's programs, [2 * multisampled + mark_covered].
  struct CompositeProgram {
    CompositeProgram(bool multisampled, bool mark_covered);
    ShaderProgram program;
    GLint samples;
  };
  std::vector<CompositeProgram> composites_;
};

}  // namespace papilio::render::detail
