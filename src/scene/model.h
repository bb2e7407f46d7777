#pragma once
// A butterfly model as plain data: what io/ loads through assimp and what
// render/ uploads to GL. No GL or assimp types appear here.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "base/image.h"

namespace papilio::scene {

struct Vertex {
  glm::vec3 position{0.0f};  // metres, in the owning node's frame
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
};

struct Material {
  std::string name;
  glm::vec4 base_color{1.0f};  // linear RGB, alpha; multiplies the texture
  int texture = -1;            // index into Model::textures, -1 for none
  bool double_sided = false;
  float alpha_cutoff = 0.0f;  // fragments with alpha below this are discarded; 0 = opaque
};

struct Mesh {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles
  int material = 0;
};

struct ModelNode {
  std::string name;
  int parent = -1;                  // index into Model::nodes, -1 for a root
  glm::mat4 local_transform{1.0f};  // rest pose relative to the parent
  std::vector<int> meshes;          // indices into Model::meshes
};

struct Model {
  std::vector<ModelNode> nodes;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Image> textures;  // sRGB colour, as in PNG/glTF
};

// Whether `node` is `ancestor` or lies below it.
inline bool is_under(const Model& model, int node, int ancestor) {
  for (int n = node; n >= 0; n = model.nodes[static_cast<std::size_t>(n)].parent)
    if (n == ancestor) return true;
  return false;
}

// Which nodes the animation drives ([model] section of the scene), and which
// nodes are this butterfly's: all of them, or, in a model that holds several
// butterflies' models one after another (model_merge.h), its own range.
struct ModelBinding {
  int body = -1;
  int left_wing = -1;
  int right_wing = -1;
  int first_node = 0;
  int node_end = -1;  // one past its last node; -1: to the model's end
};

inline int node_end_of(const Model& model, const ModelBinding& binding) {
  return binding.node_end < 0 ? static_cast<int>(model.nodes.size()) : binding.node_end;
}

}  // namespace papilio::scene
