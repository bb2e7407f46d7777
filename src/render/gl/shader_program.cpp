#include "render/gl/shader_program.h"

#include <stdexcept>
#include <string>

#include "render/gl/shader_sources.h"

namespace papilio::render::detail {
namespace {
constexpr std::string_view kPrelude = "#version 330 core\n";

std::string stage_name(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER:
      return "vertex";
    case GL_GEOMETRY_SHADER:
      return "geometry";
    case GL_FRAGMENT_SHADER:
      return "fragment";
    default:
      return "unknown-stage";
  }
}

std::string join(const std::vector<std::string_view>& files) {
  std::string out;
  for (std::string_view f : files) {
    if (!out.empty()) out += " + ";
    out += f;
  }
  return out;
}

GlObject compile(std::string_view label, const ShaderStage& stage) {
  std::vector<const GLchar*> texts{kPrelude.data()};
  std::vector<GLint> lengths{static_cast<GLint>(kPrelude.size())};
  if (!stage.defines.empty()) {
    texts.push_back(stage.defines.data());
    lengths.push_back(static_cast<GLint>(stage.defines.size()));
  }
  for (std::string_view file : stage.files) {
    const std::string_view source = shader_source(file);
    texts.push_back(source.data());
    lengths.push_back(static_cast<GLint>(source.size()));
  }
  GlObject shader(GlKind::shader, stage.type);
  glShaderSource(shader.id(), static_cast<GLsizei>(texts.size()), texts.data(), lengths.data());
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader.id(), length, nullptr, log.data());
    throw std::runtime_error("compiling the " + stage_name(stage.type) + " shader of '" +
                             std::string(label) + "' (" + join(stage.files) + ") failed:\n" +
                             log.c_str());
  }
  return shader;
}
}  // namespace

ShaderProgram::ShaderProgram(std::string_view label, std::initializer_list<ShaderStage> stages)
    : program_(GlKind::program) {
  std::vector<GlObject> shaders;
  for (const ShaderStage& stage : stages) {
    shaders.push_back(compile(label, stage));
    glAttachShader(program_.id(), shaders.back().id());
  }
  glLinkProgram(program_.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program_.id(), GL_LINK_STATUS, &ok);
  for (const GlObject& shader : shaders) glDetachShader(program_.id(), shader.id());
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program_.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program_.id(), length, nullptr, log.data());
    throw std::runtime_error("linking shader program '" + std::string(label) + "' failed:\n" +
                             log.c_str());
  }
}

}  // namespace papilio::render::detail
