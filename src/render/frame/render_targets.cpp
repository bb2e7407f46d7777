#include "render/frame/render_targets.h"

#include <algorithm>
#include <string>

#include "base/input_error.h"
#include "render/frame/gl_memory.h"
#include "render/gl/gl_check.h"

namespace papilio::render::detail {
namespace {

// Largest side every stage accepts: the renderbuffers, the viewport and
// (for later texture-based passes) textures.
GLint max_side_px() {
  GLint viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  return std::min({get_gl_int(GL_MAX_RENDERBUFFER_SIZE), get_gl_int(GL_MAX_TEXTURE_SIZE),
                   viewport[0], viewport[1]});
}

void validate(int width_px, int height_px, int msaa, bool float_color, int data_pass_samples) {
  const GLint max_px = max_side_px();
  if (width_px <= 0 || height_px <= 0 || width_px > max_px || height_px > max_px) {
    throw InputError("render size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                     " px is not allowed; width and height must each be 1.." +
                     std::to_string(max_px) +
                     " px (GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS, GL_MAX_TEXTURE_SIZE)");
  }
  // The layer is a multisampled colour texture beside a multisampled depth texture.
  const GLint max_samples =
      std::min({get_gl_int(GL_MAX_SAMPLES), get_gl_int(GL_MAX_COLOR_TEXTURE_SAMPLES),
                get_gl_int(GL_MAX_DEPTH_TEXTURE_SAMPLES)});
  if (msaa < 0 || msaa > max_samples) {
    throw InputError("msaa " + std::to_string(msaa) + " is not allowed; use 0 or 1 for none, or " +
                     "up to " + std::to_string(max_samples) +
                     " samples (GL_MAX_SAMPLES, GL_MAX_COLOR_TEXTURE_SAMPLES and "
                     "GL_MAX_DEPTH_TEXTURE_SAMPLES)");
  }
  // The mattes' samples are integer words: their own GL limit, and the resolve's.
  if (data_pass_samples > 1) {
    const int most = std::min(kMaxMatteSamples, get_gl_int(GL_MAX_INTEGER_SAMPLES));
    if (data_pass_samples > most)
      throw InputError("msaa " + std::to_string(msaa) +
                       " with the EXR cryptomatte pass is not allowed; its mattes take up to " +
                       std::to_string(most) +
                       " samples (GL_MAX_INTEGER_SAMPLES, and the matte resolve's 8)");
  }
  const bool data_passes = data_pass_samples > 0;
  const double bytes = gl_buffer_bytes({width_px, height_px, msaa, float_color, data_pass_samples});
  if (bytes > kMaxGlBufferBytes) {
    throw InputError("render size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                     " at msaa " + std::to_string(msaa) +
                     (data_passes   ? " with EXR data passes"
                      : float_color ? " as EXR"
                                    : "") +
                     " needs about " + std::to_string(static_cast<int>(bytes / (1 << 20))) +
                     " MB of GL buffers; at most 4096 MB: lower the size or the msaa");
  }
}

GlObject make_renderbuffer(GLsizei samples, GLenum format, GLsizei w, GLsizei h) {
  GlObject rb(GlKind::renderbuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
  if (samples > 0) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  }
  return rb;
}

}  // namespace

RenderTargets::RenderTargets(int width_px, int height_px, int msaa, bool float_color,
                             int data_pass_samples)
    : width_px_(width_px), height_px_(height_px) {
  const GLenum color_format = float_color ? GL_RGBA16F : GL_SRGB8_ALPHA8;
  validate(width_px, height_px, msaa, float_color, data_pass_samples);
  const int requested = msaa <= 1 ? 0 : msaa;
  const std::string size = std::to_string(width_px) + "x" + std::to_string(height_px);

  layer_fbo_ = GlObject(GlKind::framebuffer);
  layer_texture_ = GlObject(GlKind::texture);
  layer_depth_ = GlObject(GlKind::texture);
  if (requested > 0) {
    // A multisampled texture, not a renderbuffer: the composite pass reads
    // its samples directly, so no resolve blit and no resolved copy.
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, layer_texture_.id());
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, requested, color_format, width_px, height_px,
                            GL_TRUE);
    glGetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, &samples_);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    // Its depth too, which the composite reads with a set (environment_pass.h).
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, layer_depth_.id());
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, requested, GL_DEPTH_COMPONENT24, width_px,
                            height_px, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, layer_fbo_.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                           layer_texture_.id(), 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE,
                           layer_depth_.id(), 0);
  } else {
    glBindTexture(GL_TEXTURE_2D, layer_texture_.id());
    glTexImage2D(GL_TEXTURE_2D, 0, color_format, width_px, height_px, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindTexture(GL_TEXTURE_2D, layer_depth_.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, width_px, height_px, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, layer_fbo_.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, layer_texture_.id(),
                           0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, layer_depth_.id(),
                           0);
  }
  check_framebuffer(GL_FRAMEBUFFER, requested > 0
                                        ? "multisampled model layer (" + std::to_string(requested) +
                                              " samples, " + size + ")"
                                        : "single-sample model layer (" + size + ")");

  // The environment is ray cast per pixel and needs no depth of its own; the
  // output's depth holds the composite's mark of covered pixels, so what goes
  // under the layer skips them.
  output_fbo_ = GlObject(GlKind::framebuffer);
  output_color_ = make_renderbuffer(0, color_format, width_px, height_px);
  output_depth_ = make_renderbuffer(0, GL_DEPTH_COMPONENT24, width_px, height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, output_fbo_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            output_color_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            output_depth_.id());
  check_framebuffer(GL_FRAMEBUFFER, "output colour and depth (" + size + ")");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  check_gl("creating the render targets");
}

void RenderTargets::bind_layer_for_drawing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, layer_fbo_.id());
  glViewport(0, 0, width_px_, height_px_);
}

void RenderTargets::bind_output_for_drawing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, output_fbo_.id());
  glViewport(0, 0, width_px_, height_px_);
}

void RenderTargets::bind_output_for_reading() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, output_fbo_.id());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
}

}  // namespace papilio::render::detail
