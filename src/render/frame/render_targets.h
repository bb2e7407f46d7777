#pragma once
// Internal: our own framebuffers, in two layers.
//
// The model layer (meshes + trail) is drawn into its own FBO (GL_SRGB8_ALPHA8
// + depth) cleared to alpha 0: a multisampled texture when msaa > 1, else a
// plain texture. The environment (ground, sky) is drawn at one sample per
// pixel into the output FBO (colour, and a depth the composite marks) and the
// layer is composited with it, its samples averaged in the composite shader
// (no resolve blit). Why: on
// llvmpipe, multisampled rasterisation costs about 4x per covered pixel, and
// the environment needs no MSAA (its checker is analytically filtered, its far
// edge fades into the horizon colour).

#include "render/gl/gl_object.h"

namespace papilio::render::detail {

class RenderTargets {
 public:
  // Throws InputError for sizes outside 1..GL limits, msaa outside
  // 0..GL_MAX_SAMPLES, or more GL memory than gl_memory.h allows (counting the
  // data passes' targets at `data_pass_samples`, though the renderer makes
  // them), or mattes at more samples than they take.
  // `float_color`: RGBA16F instead of sRGB8 (the EXR path's linear beauty).
  RenderTargets(int width_px, int height_px, int msaa, bool float_color = false,
                int data_pass_samples = 0);

  void bind_layer_for_drawing() const;
  // GL_TEXTURE_2D_MULTISAMPLE when samples() > 0, else GL_TEXTURE_2D.
  GLuint layer_texture() const { return layer_texture_.id(); }
  GLuint layer_depth_texture() const { return layer_depth_.id(); }  // as multisampled as the layer

  void bind_output_for_drawing() const;
  void bind_output_for_reading() const;

  int samples() const { return samples_; }  // actual count, 0 = single-sample

 private:
  int width_px_;
  int height_px_;
  int samples_ = 0;
  GlObject layer_fbo_, layer_texture_, layer_depth_;
  GlObject output_fbo_, output_color_, output_depth_;
};

}  // namespace papilio::render::detail
