#include "scene/model_merge.h"

namespace papilio::scene {

ModelBinding append_model(Model& into, const Model& other, const ModelBinding& binding) {
  const int node_offset = static_cast<int>(into.nodes.size());
  const int mesh_offset = static_cast<int>(into.meshes.size());
  const int material_offset = static_cast<int>(into.materials.size());
  const int texture_offset = static_cast<int>(into.textures.size());
  for (ModelNode n : other.nodes) {
    if (n.parent >= 0) n.parent += node_offset;
    for (int& m : n.meshes) m += mesh_offset;
    into.nodes.push_back(std::move(n));
  }
  for (Mesh m : other.meshes) {
    m.material += material_offset;
    into.meshes.push_back(std::move(m));
  }
  for (Material m : other.materials) {
    if (m.texture >= 0) m.texture += texture_offset;
    into.materials.push_back(std::move(m));
  }
  into.textures.insert(into.textures.end(), other.textures.begin(), other.textures.end());
  auto moved = [&](int node) { return node < 0 ? node : node + node_offset; };
  ModelBinding b;
  b.body = moved(binding.body);
  b.left_wing = moved(binding.left_wing);
  b.right_wing = moved(binding.right_wing);
  b.first_node = node_offset + binding.first_node;
  b.node_end = node_offset + node_end_of(other, binding);
  return b;
}

}  // namespace papilio::scene
