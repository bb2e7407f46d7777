#pragma once
// Internal: GL error and framebuffer checks that throw std::runtime_error
// with enough detail to act on (which step, which error names).

#include <glad/gl.h>

#include <string_view>

namespace papilio::render::detail {

// Drains glGetError(); throws if anything was pending, naming `step`.
void check_gl(std::string_view step);

// Throws unless the framebuffer bound to `target` is complete.
void check_framebuffer(GLenum target, std::string_view what);

GLint get_gl_int(GLenum name);

}  // namespace papilio::render::detail
