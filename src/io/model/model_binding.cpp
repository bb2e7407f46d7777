#include "io/model/model_binding.h"

#include "base/input_error.h"

namespace papilio::io {
namespace {

int find_node(const scene::Model& model, const std::string& name, const std::string& key,
              const std::string& file_for_messages) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (model.nodes[i].name == name) return static_cast<int>(i);
  }
  std::string names;
  for (const scene::ModelNode& node : model.nodes) {
    if (!names.empty()) names += ", ";
    names += node.name;
  }
  if (names.empty()) names = "(none)";
  throw InputError("model " + file_for_messages + " has no node '" + name + "' (for [model] key " +
                   key + "); its nodes are: " + names);
}

}  // namespace

scene::ModelBinding bind_model_nodes(const scene::Model& model, const std::string& body,
                                     const std::string& left_wing, const std::string& right_wing,
                                     const std::string& file_for_messages) {
  scene::ModelBinding binding;
  binding.body = find_node(model, body, "body_node", file_for_messages);
  binding.left_wing = find_node(model, left_wing, "left_wing_node", file_for_messages);
  binding.right_wing = find_node(model, right_wing, "right_wing_node", file_for_messages);
  return binding;
}

}  // namespace papilio::io
