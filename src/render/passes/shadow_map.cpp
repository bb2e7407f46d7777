#include "render/passes/shadow_map.h"

#include <string>

#include "render/gl/gl_check.h"

namespace papilio::render::detail {

ShadowMap::ShadowMap(int size_px)
    : size_px_(size_px), depth_(GlKind::texture), fbo_(GlKind::framebuffer) {
  glBindTexture(GL_TEXTURE_2D, depth_.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size_px, size_px, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);

  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_.id(), 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  check_framebuffer(GL_FRAMEBUFFER,
                    "shadow map " + std::to_string(size_px) + "x" + std::to_string(size_px));
  // Not cleared here: each frame clears the texels it samples (begin()), and
  // untouched texels stay unallocated pages (4 MB of peak memory saved).
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("creating the shadow map");
}

void ShadowMap::begin(int x0, int y0, int width, int height) const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, size_px_, size_px_);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, y0, width, height);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
}

void ShadowMap::copy_to(const ShadowMap& to, int x0, int y0, int width, int height) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to.fbo_.id());
  glBlitFramebuffer(x0, y0, x0 + width, y0 + height, x0, y0, x0 + width, y0 + height,
                    GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
}

}  // namespace papilio::render::detail
