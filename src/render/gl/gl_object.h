#pragma once
// Internal: move-only owner of one GL object name, deleted on destruction
// (the context must still be current then; Renderer makes sure of it).

#include <glad/gl.h>

#include <cstddef>
#include <utility>

namespace papilio::render::detail {

enum class GlKind { buffer, vertex_array, texture, renderbuffer, framebuffer, program, shader };

class GlObject {
 public:
  GlObject() = default;
  // Creates a new object of `kind` (for shaders, `shader_type` is its stage).
  explicit GlObject(GlKind kind, GLenum shader_type = 0);
  ~GlObject() { reset(); }
  GlObject(GlObject&& other) noexcept : kind_(other.kind_), id_(std::exchange(other.id_, 0u)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      kind_ = other.kind_;
      id_ = std::exchange(other.id_, 0u);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  GLuint id() const { return id_; }
  void reset();

 private:
  GlKind kind_ = GlKind::buffer;
  GLuint id_ = 0;
};

// Per-frame vertex data (a trail, the meadow's plants) into `buffer`: its
// store grows only (capacity_bytes tracks it), so steady frames do not
// reallocate. Leaves GL_ARRAY_BUFFER unbound.
void upload_dynamic(const GlObject& buffer, const void* data, std::size_t bytes,
                    std::size_t& capacity_bytes);

}  // namespace papilio::render::detail
