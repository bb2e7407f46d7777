#pragma once
// Internal: our own framebuffers, in two layers.
//
// The model layer (meshes + trail) is drawn into a multisampled FBO
// (GL_SRGB8_ALPHA8 + depth) cleared to alpha 0 and resolved by
// glBlitFramebuffer into a single-sample texture. The environment (ground,
// sky) is drawn at one sample per pixel into the output FBO and the layer is
// composited over it. Why: on llvmpipe, multisampled rasterisation costs about
// 4x per covered pixel, and the environment needs no MSAA (its checker is
// analytically filtered, its far edge fades into the horizon colour).
// With msaa 0 or 1 the layer is drawn single-sample straight into its texture.

#include "render/gl_object.h"

namespace papilio::render::detail {

class RenderTargets {
 public:
  // Throws InputError for sizes outside 1..GL limits or msaa outside 0..GL_MAX_SAMPLES.
  RenderTargets(int width_px, int height_px, int msaa);

  void bind_layer_for_drawing() const;
  // Resolves the layer (if multisampled) into layer_texture().
  void resolve_layer() const;
  GLuint layer_texture() const { return layer_texture_.id(); }
  // Leaves the resolved layer bound for glReadPixels (transparent frames).
  void bind_layer_for_reading() const;

  void bind_output_for_drawing() const;
  void bind_output_for_reading() const;

  int samples() const { return samples_; }  // actual count, 0 = single-sample

 private:
  int width_px_;
  int height_px_;
  int samples_ = 0;
  GlObject msaa_fbo_, msaa_color_, msaa_depth_;        // only when multisampled
  GlObject layer_fbo_, layer_texture_, layer_depth_;   // depth only when single-sample
  GlObject output_fbo_, output_color_, output_depth_;
};

}  // namespace papilio::render::detail
