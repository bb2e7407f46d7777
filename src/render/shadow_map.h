#pragma once
// Internal: the sun's depth map (a comparison-sampled depth texture, so the
// ground shader gets hardware bilinear PCF). One small map keeps llvmpipe fast.

#include "render/gl_object.h"

namespace papilio::render::detail {

class ShadowMap {
 public:
  explicit ShadowMap(int size_px);

  // Binds the depth FBO, sets its viewport and clears it.
  void begin() const;
  GLuint depth_texture() const { return depth_.id(); }
  int size_px() const { return size_px_; }

 private:
  int size_px_;
  GlObject depth_;
  GlObject fbo_;
};

}  // namespace papilio::render::detail
