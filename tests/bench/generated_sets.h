#pragma once
// Sets made in code for the benchmarks (set_plan_bench, render_bench): boxes
// as nodes, and one dense wall of a given number of triangles.

#include <cmath>
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "scene/model.h"

namespace papilio::bench {

// A box's 8 corners and 12 triangles, appended to `mesh`.
inline void add_box(scene::Mesh& mesh, glm::vec3 lo, glm::vec3 hi) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int k = 0; k < 8; ++k) {
    scene::Vertex v;
    v.position = {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z};
    mesh.vertices.push_back(v);
  }
  for (std::uint32_t i : {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                          2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5})
    mesh.indices.push_back(base + i);
}

inline void add_node(scene::Model& model, const std::string& name, scene::Mesh mesh) {
  mesh.name = name;
  model.meshes.push_back(std::move(mesh));
  scene::ModelNode node;
  node.name = name;
  node.meshes = {static_cast<int>(model.meshes.size()) - 1};
  model.nodes.push_back(node);
}

inline scene::Model empty_model() {
  scene::Model m;
  scene::Material material;
  material.name = "set";
  m.materials.push_back(material);
  return m;
}

// One wall of `triangles` across the path: a grid of quads, 3 m wide and 2 m
// tall, standing on the ground at z = 4.
inline scene::Model dense_wall(std::size_t triangles) {
  scene::Model m = empty_model();
  scene::Mesh mesh;
  const auto columns = static_cast<std::uint32_t>(std::sqrt(triangles / 2.0 * 1.5));
  const auto rows = static_cast<std::uint32_t>(triangles / 2 / columns);
  for (std::uint32_t r = 0; r <= rows; ++r)
    for (std::uint32_t c = 0; c <= columns; ++c) {
      scene::Vertex v;
      v.position = {-1.5f + 3.0f * static_cast<float>(c) / static_cast<float>(columns),
                    -1.0f + 2.0f * static_cast<float>(r) / static_cast<float>(rows), 4.0f};
      v.normal = {0, 0, -1};
      mesh.vertices.push_back(v);
    }
  for (std::uint32_t r = 0; r < rows; ++r)
    for (std::uint32_t c = 0; c < columns; ++c) {
      const std::uint32_t a = r * (columns + 1) + c, b = a + 1, d = a + columns + 1, e = d + 1;
      for (std::uint32_t i : {a, b, d, b, e, d}) mesh.indices.push_back(i);
    }
  add_node(m, "wall", std::move(mesh));
  return m;
}

}  // namespace papilio::bench
