#include "render/gl/gl_object.h"

namespace papilio::render::detail {

GlObject::GlObject(GlKind kind, GLenum shader_type) : kind_(kind) {
  switch (kind) {
    case GlKind::buffer:
      glGenBuffers(1, &id_);
      break;
    case GlKind::vertex_array:
      glGenVertexArrays(1, &id_);
      break;
    case GlKind::texture:
      glGenTextures(1, &id_);
      break;
    case GlKind::renderbuffer:
      glGenRenderbuffers(1, &id_);
      break;
    case GlKind::framebuffer:
      glGenFramebuffers(1, &id_);
      break;
    case GlKind::program:
      id_ = glCreateProgram();
      break;
    case GlKind::shader:
      id_ = glCreateShader(shader_type);
      break;
  }
}

void GlObject::reset() {
  if (id_ == 0) return;
  switch (kind_) {
    case GlKind::buffer:
      glDeleteBuffers(1, &id_);
      break;
    case GlKind::vertex_array:
      glDeleteVertexArrays(1, &id_);
      break;
    case GlKind::texture:
      glDeleteTextures(1, &id_);
      break;
    case GlKind::renderbuffer:
      glDeleteRenderbuffers(1, &id_);
      break;
    case GlKind::framebuffer:
      glDeleteFramebuffers(1, &id_);
      break;
    case GlKind::program:
      glDeleteProgram(id_);
      break;
    case GlKind::shader:
      glDeleteShader(id_);
      break;
  }
  id_ = 0;
}

void upload_dynamic(const GlObject& buffer, const void* data, std::size_t bytes,
                    std::size_t& capacity_bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
  if (bytes > capacity_bytes) {
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_DYNAMIC_DRAW);
    capacity_bytes = bytes;
  } else {
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace papilio::render::detail
