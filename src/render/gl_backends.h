#pragma once
// Internal: the two backend factories behind create_gl_context().

#include <memory>

#include "render/gl_context.h"

namespace papilio::render::detail {

std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_egl_context();

}  // namespace papilio::render::detail
