#pragma once
// A set of one box, written as a glTF binary: the scene tests' obstacle.

#include <filesystem>
#include <string>

#include "io/export/gltf_writer.h"
#include "support/box_mesh.h"

namespace papilio::test {

inline void write_box_set(const std::filesystem::path& file, const std::string& name, glm::dvec3 lo,
                          glm::dvec3 hi) {
  scene::Model set;
  set.materials.push_back({});
  const world::SolidMesh solid = box_mesh(name, lo, hi);
  scene::Mesh mesh;
  for (const glm::vec3& p : solid.positions_m) mesh.vertices.push_back({p});
  mesh.indices = solid.indices;
  set.meshes.push_back(mesh);
  scene::ModelNode node;
  node.name = name;
  node.meshes = {0};
  set.nodes.push_back(node);
  io::write_gltf(set, file, io::GltfFormat::glb);
}

}  // namespace papilio::test
