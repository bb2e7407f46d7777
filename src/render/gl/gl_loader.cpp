#include "render/gl/gl_loader.h"

#include <glad/gl.h>

#include <stdexcept>
#include <string>

namespace papilio::render::detail {
namespace {
const void* g_loaded_owner = nullptr;
GlProcLoader g_loader = nullptr;

GLADapiproc load_one(void* userptr, const char* name) {
  (void)userptr;
  return reinterpret_cast<GLADapiproc>(g_loader(name));
}
}  // namespace

void load_gl_functions(const void* owner, GlProcLoader loader, std::string_view backend) {
  if (owner == g_loaded_owner) return;
  g_loader = loader;
  const int version = gladLoadGLUserPtr(load_one, nullptr);
  if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
    g_loaded_owner = nullptr;
    throw std::runtime_error(std::string(backend) +
                             ": loading GL 3.3 core entry points through the context's "
                             "GetProcAddress failed (glad reported version " +
                             std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                             std::to_string(GLAD_VERSION_MINOR(version)) + ")");
  }
  g_loaded_owner = owner;
}

bool gl_functions_loaded_for(const void* owner) { return owner == g_loaded_owner; }

void forget_gl_functions(const void* owner) {
  if (owner == g_loaded_owner) g_loaded_owner = nullptr;
}

}  // namespace papilio::render::detail
