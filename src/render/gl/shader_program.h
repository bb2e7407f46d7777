#pragma once
// Internal: compiles and links one GLSL program from embedded shader files.
// Each stage is "#version 330 core", its defines, then its files in order, so
// a shared chunk (lighting.glsl) can precede a stage's own file.

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "render/gl/gl_object.h"

namespace papilio::render::detail {

struct ShaderStage {
  GLenum type;                          // GL_VERTEX_SHADER, ...
  std::vector<std::string_view> files;  // names in shaders/
  std::string defines = {};             // "#define ..." lines, before the files
};

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // Throws std::runtime_error with the compile/link log and file names.
  ShaderProgram(std::string_view label, std::initializer_list<ShaderStage> stages);

  void use() const { glUseProgram(program_.id()); }
  GLuint id() const { return program_.id(); }
  // Location of a uniform, -1 if the linker dropped it (setting -1 is a no-op).
  GLint uniform(const char* name) const { return glGetUniformLocation(program_.id(), name); }

 private:
  GlObject program_;
};

inline void set_uniform(GLint loc, const glm::mat4& m) {
  glUniformMatrix4fv(loc, 1, GL_FALSE, &m[0][0]);
}
inline void set_uniform(GLint loc, const glm::mat3& m) {
  glUniformMatrix3fv(loc, 1, GL_FALSE, &m[0][0]);
}
inline void set_uniform(GLint loc, const glm::vec4& v) { glUniform4fv(loc, 1, &v[0]); }
inline void set_uniform(GLint loc, const glm::vec3& v) { glUniform3fv(loc, 1, &v[0]); }
inline void set_uniform(GLint loc, const glm::vec2& v) { glUniform2fv(loc, 1, &v[0]); }
inline void set_uniform(GLint loc, float v) { glUniform1f(loc, v); }
inline void set_uniform(GLint loc, int v) { glUniform1i(loc, v); }

}  // namespace papilio::render::detail
