#include "render/model/gpu_model.h"

#include <cstddef>
#include <optional>
#include <string>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "render/gl/gl_check.h"
#include "render/model/clustered_stand_in.h"
#include "render/model/flat_stand_in.h"

namespace papilio::render::detail {
namespace {

// Far stand-ins of meshes that are not flat wings: 8 cells along the longest
// side, under 3 px at kFarRadiusPx (gpu_model.h).
constexpr int kFarClusterCells = 8;

// The vertex buffer is scene::Vertex verbatim.
static_assert(sizeof(scene::Vertex) == 8 * sizeof(float), "scene::Vertex must be tightly packed");

std::string mesh_label(const scene::Mesh& mesh, std::size_t index) {
  return "mesh " + std::to_string(index) + (mesh.name.empty() ? "" : " '" + mesh.name + "'");
}

void validate(const scene::Model& model, GLint max_texture_size_px) {
  for (std::size_t t = 0; t < model.textures.size(); ++t) {
    const Image& tex = model.textures[t];
    if (tex.width <= 0 || tex.height <= 0 || tex.width > max_texture_size_px ||
        tex.height > max_texture_size_px) {
      throw InputError("texture " + std::to_string(t) + " is " + std::to_string(tex.width) + "x" +
                       std::to_string(tex.height) + " px; allowed: 1.." +
                       std::to_string(max_texture_size_px) + " px per side (GL_MAX_TEXTURE_SIZE)");
    }
    const std::size_t expected =
        static_cast<std::size_t>(tex.width) * static_cast<std::size_t>(tex.height) * 4u;
    if (tex.rgba.size() != expected) {
      throw InputError("texture " + std::to_string(t) + " holds " +
                       std::to_string(tex.rgba.size()) + " bytes; a " + std::to_string(tex.width) +
                       "x" + std::to_string(tex.height) + " RGBA8 texture needs " +
                       std::to_string(expected));
    }
  }
  for (std::size_t m = 0; m < model.materials.size(); ++m) {
    const int tex = model.materials[m].texture;
    if (tex < -1 || tex >= static_cast<int>(model.textures.size())) {
      throw InputError("material " + std::to_string(m) + " uses texture " + std::to_string(tex) +
                       "; allowed: -1 (none) or 0.." +
                       std::to_string(static_cast<int>(model.textures.size()) - 1));
    }
  }
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const scene::Mesh& mesh = model.meshes[m];
    if (mesh.material < 0 || mesh.material >= static_cast<int>(model.materials.size())) {
      throw InputError(mesh_label(mesh, m) + " uses material " + std::to_string(mesh.material) +
                       "; allowed: 0.." +
                       std::to_string(static_cast<int>(model.materials.size()) - 1));
    }
    if (mesh.indices.size() % 3 != 0) {
      throw InputError(mesh_label(mesh, m) + " has " + std::to_string(mesh.indices.size()) +
                       " indices; triangles need a multiple of 3");
    }
    for (std::uint32_t index : mesh.indices) {
      if (index >= mesh.vertices.size()) {
        throw InputError(mesh_label(mesh, m) + " has vertex index " + std::to_string(index) +
                         "; allowed: 0.." + std::to_string(mesh.vertices.size()) + " (exclusive)");
      }
    }
  }
}

GlObject upload_texture(const Image& tex) {
  GlObject texture(GlKind::texture);
  glBindTexture(GL_TEXTURE_2D, texture.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Rows go in top-first, so v = 0 is the image's top row: glTF's UV convention.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, tex.width, tex.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, tex.rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

GpuMesh upload_mesh(const scene::Mesh& mesh) {
  GpuMesh gpu{GlObject(GlKind::vertex_array), GlObject(GlKind::buffer), GlObject(GlKind::buffer),
              static_cast<GLsizei>(mesh.indices.size()), mesh.material};
  glBindVertexArray(gpu.vertex_array.id());
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vertices.id());
  glBufferData(GL_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(scene::Vertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  constexpr GLsizei stride = sizeof(scene::Vertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(scene::Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(scene::Vertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(scene::Vertex, uv)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices.id());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  if (!mesh.indices.empty()) {
    gpu.bounds_min_m = gpu.bounds_max_m = mesh.vertices[mesh.indices.front()].position;
    for (std::uint32_t index : mesh.indices) {
      gpu.bounds_min_m = glm::min(gpu.bounds_min_m, mesh.vertices[index].position);
      gpu.bounds_max_m = glm::max(gpu.bounds_max_m, mesh.vertices[index].position);
    }
  }
  return gpu;
}

}  // namespace

GpuModel::GpuModel(const scene::Model& model, GLint max_texture_size_px, bool far_stand_ins,
                   int far_stand_in_meshes)
    : materials_(model.materials) {
  validate(model, max_texture_size_px);
  for (const Image& tex : model.textures) textures_.push_back(upload_texture(tex));
  for (const scene::Mesh& mesh : model.meshes) {
    meshes_.push_back(upload_mesh(mesh));
    if (!far_stand_ins || (far_stand_in_meshes >= 0 &&
                           meshes_.size() > static_cast<std::size_t>(far_stand_in_meshes)))
      continue;
    throw_if_stop_requested();  // a stand-in checks the texture: up to ~0.1 s a mesh
    const scene::Material& material = materials_[static_cast<std::size_t>(mesh.material)];
    const Image* texture = material.texture >= 0
                               ? &model.textures[static_cast<std::size_t>(material.texture)]
                               : nullptr;
    std::optional<scene::Mesh> far = flat_stand_in(mesh, material, texture);
    float far_radius_px = kFarRadiusPx;
    // A small part that 8 cells do not halve (a head, a thorax): fewer cells,
    // switched to where each cell is as small on screen (under 3 px).
    for (int cells = kFarClusterCells; !far && cells >= 2; cells /= 2) {
      throw_if_stop_requested();
      far = clustered_stand_in(mesh, cells);
      far_radius_px = kFarRadiusPx * static_cast<float>(cells) / kFarClusterCells;
    }
    if (far) {
      meshes_.back().far = static_cast<int>(far_.size());
      meshes_.back().far_radius_px = far_radius_px;
      far_.push_back(upload_mesh(*far));
      far_sources_.push_back(std::move(*far));
    }
  }
  check_gl("uploading the model (meshes and textures)");
}

}  // namespace papilio::render::detail
