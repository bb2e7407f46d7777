#include "io/model/fbx_structure.h"

#include <unordered_map>

#include "base/input_error.h"
#include "io/model/fbx_records.h"
#include "io/model/model_limits.h"
#include "io/model/node_graph.h"

namespace papilio::io::detail {
namespace {

constexpr std::size_t kMaxLabelChars = 64;

bool is_model(const FbxRecord& r) {
  return r.depth == 1 && r.parent == "Objects" && r.name == "Model" && r.property_count >= 1 &&
         r.properties[0].integer.has_value();
}

// A link assimp follows when it builds nodes: not a property link ("OP") nor
// one it skips ("PP"), between two ids.
bool is_object_link(const FbxRecord& r) {
  return r.depth == 1 && r.parent == "Connections" && r.name == "C" && r.property_count >= 3 &&
         r.properties[0].text != "OP" && r.properties[0].text != "PP" &&
         r.properties[1].integer.has_value() && r.properties[2].integer.has_value();
}

}  // namespace

void check_fbx_structure(std::string_view file_bytes, const std::string& source) {
  // First the Models (the nesting is checked on the way), then the links
  // between them: connections may come before the objects they name.
  NodeGraph graph;
  std::unordered_map<std::uint64_t, std::uint32_t> models;
  models.emplace(0, graph.add("the root"));
  scan_fbx_records(file_bytes, source, [&](const FbxRecord& r) {
    if (!is_model(r)) return;
    if (models.size() > kMaxExpandedNodes)
      throw InputError(source + ": more than " + std::to_string(kMaxExpandedNodes) +
                       " Model nodes; at most " + std::to_string(kMaxExpandedNodes));
    const std::uint64_t id = *r.properties[0].integer;
    const std::string name(r.property_count >= 2 ? r.properties[1].text.substr(0, kMaxLabelChars)
                                                 : std::string_view());
    if (!models.contains(id))
      models.emplace(id, graph.add("Model " + std::to_string(id) + " '" + name + "'"));
  });
  std::size_t links = 0;
  scan_fbx_records(file_bytes, source, [&](const FbxRecord& r) {
    if (!is_object_link(r)) return;
    const auto child = models.find(*r.properties[1].integer);
    const auto parent = models.find(*r.properties[2].integer);
    if (child == models.end() || parent == models.end() || child->second == 0) return;
    // A Model with two parents is built twice; past this many links the copies outgrow the limit.
    if (++links > kMaxExpandedNodes)
      throw InputError(source + ": more than " + std::to_string(kMaxExpandedNodes) +
                       " links between Model nodes; at most " + std::to_string(kMaxExpandedNodes));
    graph.link(parent->second, child->second);
  });
  check_node_graph(graph, source);
}

}  // namespace papilio::io::detail
