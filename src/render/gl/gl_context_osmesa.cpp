// OSMesa backend: a GL 3.3 core context made current on a small dummy colour
// buffer. All real drawing goes to the renderer's own FBOs, so the buffer's
// size never matters.

#include <GL/osmesa.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "render/gl/gl_backends.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_loader.h"

namespace papilio::render::detail {
namespace {

constexpr int kDummySizePx = 16;

GlProc osmesa_proc(const char* name) {
  return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error(
          "osmesa: OSMesaCreateContextAttribs(RGBA, core profile, GL 3.3) returned NULL; "
          "Mesa gives no error code (run with MESA_DEBUG=1 to see its reason)");
    }
    make_current();
    record_gl_strings();
  }

  ~OsmesaContext() override {
    forget_gl_functions(this);
    if (OSMesaGetCurrentContext() == context_) {
      OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    }
    OSMesaDestroyContext(context_);
  }

  void make_current() override {
    // Another context may have been made current since (same thread, other
    // backend), so trust our own record of who owns the GL table too.
    if ((!gl_functions_loaded_for(this) || OSMesaGetCurrentContext() != context_) &&
        !OSMesaMakeCurrent(context_, dummy_.data(), GL_UNSIGNED_BYTE, kDummySizePx, kDummySizePx)) {
      throw std::runtime_error("osmesa: OSMesaMakeCurrent on a " + std::to_string(kDummySizePx) +
                               "x" + std::to_string(kDummySizePx) +
                               " RGBA8 dummy buffer returned GL_FALSE");
    }
    load_gl_functions(this, osmesa_proc, "osmesa");
  }

  std::string_view backend_name() const override { return "osmesa"; }

 private:
  OSMesaContext context_ = nullptr;
  std::array<std::uint8_t, 4 * kDummySizePx * kDummySizePx> dummy_{};
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace papilio::render::detail
