#include "render/gl/gl_context.h"

#include <glad/gl.h>

#include <string>

#include "base/input_error.h"
#include "render/gl/gl_backends.h"

namespace papilio::render {
namespace {
std::string gl_string(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text ? std::string(reinterpret_cast<const char*>(text)) : std::string();
}
}  // namespace

std::string_view to_string(GlBackend backend) {
  return backend == GlBackend::osmesa ? "osmesa" : "egl";
}

GlBackend parse_gl_backend(std::string_view name) {
  if (name == "osmesa") return GlBackend::osmesa;
  if (name == "egl") return GlBackend::egl;
  throw InputError("GL backend '" + std::string(name) + "' is unknown; allowed: osmesa, egl");
}

void GlContext::record_gl_strings() {
  renderer_ = gl_string(GL_RENDERER);
  version_ = gl_string(GL_VERSION);
}

std::unique_ptr<GlContext> create_gl_context(GlBackend backend) {
  switch (backend) {
    case GlBackend::osmesa:
      return detail::create_osmesa_context();
    case GlBackend::egl:
      return detail::create_egl_context();
  }
  throw std::runtime_error("create_gl_context: invalid GlBackend value " +
                           std::to_string(static_cast<int>(backend)));
}

}  // namespace papilio::render
