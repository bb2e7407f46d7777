#pragma once
// Internal: a scene::Model uploaded to GL once (vertex/index buffers per mesh,
// sRGB mipmapped textures). Validates the model first: bad indices or texture
// sizes come from the user's asset, so they are InputErrors.

#include <vector>

#include <glm/glm.hpp>

#include "render/gl/gl_object.h"
#include "scene/model.h"

namespace papilio::render::detail {

// Under this radius on screen a flat wing's ~200 slivers and its quad
// (flat_stand_in.h) cover the same few pixels; above it the mesh's edges
// keep their multisampled antialiasing, which an alpha cut lacks. A clustered
// stand-in of 8 cells switches here too (a cell under 3 px); one of fewer
// cells at as much less (GpuMesh::far_radius_px).
inline constexpr float kFarRadiusPx = 12.0f;

struct GpuMesh {
  GlObject vertex_array;
  GlObject vertices;
  GlObject indices;
  GLsizei index_count = 0;
  int material = 0;
  // Bounds of the vertices the indices use, model space (for scissor boxes).
  glm::vec3 bounds_min_m{0.0f};
  glm::vec3 bounds_max_m{0.0f};
  int far = -1;  // GpuModel::far_mesh index of its far stand-in (flat_stand_in.h), -1: none
  float far_radius_px = 0;  // drawn as the stand-in under this radius on screen (instances.h)
};

class GpuModel {
 public:
  // `far_stand_ins`: also make each mesh's far stand-in where it has one,
  // of the first `far_stand_in_meshes` (-1: of all).
  GpuModel(const scene::Model& model, GLint max_texture_size_px, bool far_stand_ins = false,
           int far_stand_in_meshes = -1);

  int mesh_count() const { return static_cast<int>(meshes_.size()); }
  const GpuMesh& mesh(int index) const { return meshes_[static_cast<std::size_t>(index)]; }
  // The stand-in drawn where the mesh is small on screen (GpuMesh::far).
  const GpuMesh& far_mesh(int index) const { return far_[static_cast<std::size_t>(index)]; }
  // Its vertices and indices, for a batch placed on the CPU (instances.h).
  const scene::Mesh& far_source(int index) const {
    return far_sources_[static_cast<std::size_t>(index)];
  }
  const scene::Material& material(int index) const {
    return materials_[static_cast<std::size_t>(index)];
  }
  // GL texture name of material.texture, 0 for none.
  GLuint texture(int index) const {
    return index < 0 ? 0u : textures_[static_cast<std::size_t>(index)].id();
  }

 private:
  std::vector<GpuMesh> meshes_;
  std::vector<GpuMesh> far_;
  std::vector<scene::Mesh> far_sources_;
  std::vector<scene::Material> materials_;
  std::vector<GlObject> textures_;
};

}  // namespace papilio::render::detail
