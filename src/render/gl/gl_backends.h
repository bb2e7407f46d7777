#pragma once
// Internal: the two backend factories behind create_gl_context().

#include <memory>

// Only declared: gl_context.cpp, which calls these, includes this file; each
// backend's .cpp includes gl_context.h for the class it derives from.
namespace papilio::render {
class GlContext;
}  // namespace papilio::render

namespace papilio::render::detail {

std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_egl_context();

}  // namespace papilio::render::detail
