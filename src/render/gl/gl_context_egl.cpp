// EGL backend: Mesa's surfaceless platform (no window system, no /dev/dri
// needed: it falls back to llvmpipe), desktop GL 3.3 core, made current with
// EGL_NO_SURFACE. All drawing goes to the renderer's own FBOs.

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/gl/gl_backends.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_loader.h"

namespace papilio::render::detail {
namespace {

std::string egl_error_name(EGLint code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default:
      return "EGL error 0x" + [code] {
        char hex[16];
        std::snprintf(hex, sizeof hex, "%x", static_cast<unsigned>(code));
        return std::string(hex);
      }();
  }
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("egl: " + what + " failed: " + egl_error_name(eglGetError()));
}

GlProc egl_proc(const char* name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); }

bool has_extension(const char* list, const std::string& name) {
  if (list == nullptr) return false;
  const std::string all = std::string(" ") + list + " ";
  return all.find(" " + name + " ") != std::string::npos;
}

class EglContext final : public GlContext {
 public:
  EglContext() {
    const char* client_exts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client_exts, "EGL_MESA_platform_surfaceless")) {
      throw std::runtime_error(std::string("egl: EGL_MESA_platform_surfaceless is not offered; "
                                           "client extensions: ") +
                               (client_exts ? client_exts : "(none)"));
    }
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
    EGLint major = 0;
    EGLint minor = 0;
    if (!eglInitialize(display_, &major, &minor)) fail("eglInitialize(surfaceless display)");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");

    // No surface is ever made, so any GL-renderable config will do; with
    // EGL_KHR_no_config_context we need none at all.
    EGLConfig config = EGL_NO_CONFIG_KHR;
    const char* display_exts = eglQueryString(display_, EGL_EXTENSIONS);
    if (!has_extension(display_exts, "EGL_KHR_no_config_context")) {
      const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint count = 0;
      if (!eglChooseConfig(display_, config_attribs, &config, 1, &count)) {
        fail("eglChooseConfig(EGL_RENDERABLE_TYPE=EGL_OPENGL_BIT)");
      }
      if (count == 0) {
        throw std::runtime_error(
            "egl: eglChooseConfig found no EGL_OPENGL_BIT config on the "
            "surfaceless display");
      }
    }
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) {
      fail("eglCreateContext(desktop GL 3.3 core) on EGL " + std::to_string(major) + "." +
           std::to_string(minor));
    }
    make_current();
    record_gl_strings();
  }

  ~EglContext() override {
    forget_gl_functions(this);
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    // The surfaceless display is a process-wide singleton that other live
    // contexts may share, so it is not terminated here.
  }

  void make_current() override {
    // Another context may have been made current since (same thread, other
    // backend), so trust our own record of who owns the GL table too.
    if ((!gl_functions_loaded_for(this) || eglGetCurrentContext() != context_) &&
        !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      fail("eglMakeCurrent(EGL_NO_SURFACE, surfaceless)");
    }
    load_gl_functions(this, egl_proc, "egl");
  }

  std::string_view backend_name() const override { return "egl"; }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context() { return std::make_unique<EglContext>(); }

}  // namespace papilio::render::detail
