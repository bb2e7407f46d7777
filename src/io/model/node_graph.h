#pragma once
// Internal to io/model: the node graph a model file describes (glTF children,
// Collada nodes and instance references, FBX Model links), checked for what
// makes assimp recurse without end before assimp builds it.

#include <cstdint>
#include <string>
#include <vector>

namespace papilio::io::detail {

struct NodeGraph {
  struct Vertex {
    std::string label;   // how messages name it ("node 'wing'")
    bool counts = true;  // false: a lookup step (a name), not a node of its own
    std::vector<std::uint32_t> children;
  };
  std::vector<Vertex> vertices;

  std::uint32_t add(std::string label, bool counts = true);
  void link(std::uint32_t parent, std::uint32_t child) {
    vertices[parent].children.push_back(child);
  }
};

// InputError "<source>: <label> is its own ancestor ..." on a cycle, "<source>:
// nodes nested N levels deep ..." past kMaxNodeDepth, and "<source>: N nodes
// once shared nodes are copied ..." past kMaxExpandedNodes. Every vertex may be
// a root. Iterative: a hostile graph cannot overflow this check's own stack.
void check_node_graph(const NodeGraph& graph, const std::string& source);

}  // namespace papilio::io::detail
