#pragma once
// Internal: the sun's depth map (a comparison-sampled depth texture, so the
// ground shader gets hardware bilinear PCF). One small map keeps llvmpipe fast, and
// each frame clears and draws only the texels its casters can cover.

#include "render/gl/gl_object.h"

namespace papilio::render::detail {

class ShadowMap {
 public:
  explicit ShadowMap(int size_px);

  // Binds the depth FBO, sets its viewport, and clears the texel box
  // [x0, x0 + width) x [y0, y0 + height), leaving GL_SCISSOR_TEST on with
  // that box so the casters draw into it alone (the caller turns it off).
  // Texels outside the box keep older contents: sample only inside it.
  void begin(int x0, int y0, int width, int height) const;
  // Copies the box's depths into `to` (of the same size), then binds this
  // map's FBO again: the set's depths kept before the cast's are drawn over them.
  void copy_to(const ShadowMap& to, int x0, int y0, int width, int height) const;
  GLuint depth_texture() const { return depth_.id(); }
  int size_px() const { return size_px_; }

 private:
  int size_px_;
  GlObject depth_;
  GlObject fbo_;
};

}  // namespace papilio::render::detail
