#pragma once
// A current OpenGL 3.3+ core context, behind an interface so the renderer does
// not care whether OSMesa or surfaceless EGL made it (DESIGN.md: Mesa removed
// OSMesa in 25.1, the renderer must outlive that). Contexts draw only into the
// renderer's own FBOs; neither backend has a window-system framebuffer to use.
//
// No GL header appears here: GL entry points are loaded per context through
// its own GetProcAddress (see gl_loader.h), never linked from libGL/libOpenGL.

#include <memory>
#include <string>
#include <string_view>

namespace papilio::render {

enum class GlBackend { osmesa, egl };

// "osmesa" / "egl".
std::string_view to_string(GlBackend backend);
// Parses "osmesa" or "egl"; anything else throws papilio::InputError.
GlBackend parse_gl_backend(std::string_view name);

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread and points the GL
  // function table at it. Creation already does this; call it again only
  // when several contexts live in one process.
  virtual void make_current() = 0;

  virtual std::string_view backend_name() const = 0;
  // Read once at creation, so they stay right when another context is current.
  const std::string& renderer() const { return renderer_; }  // GL_RENDERER, e.g. "llvmpipe (...)"
  const std::string& version() const { return version_; }    // GL_VERSION

 protected:
  GlContext() = default;
  // Backends call this once the context is current and GL is loaded.
  void record_gl_strings();

 private:
  std::string renderer_;
  std::string version_;
};

// Creates a context and makes it current. Throws std::runtime_error naming the
// backend, what was asked (GL 3.3 core) and what Mesa answered.
std::unique_ptr<GlContext> create_gl_context(GlBackend backend);

}  // namespace papilio::render
