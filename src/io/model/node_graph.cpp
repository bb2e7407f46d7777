#include "io/model/node_graph.h"

#include <algorithm>
#include <utility>

#include "base/input_error.h"
#include "io/model/model_limits.h"

namespace papilio::io::detail {

std::uint32_t NodeGraph::add(std::string label, bool counts) {
  vertices.push_back({std::move(label), counts, {}});
  return static_cast<std::uint32_t>(vertices.size() - 1);
}

namespace {

// Names the cycle closed by an edge back to `child`, which is open on `stack`.
[[noreturn]] void throw_cycle(const NodeGraph& graph,
                              const std::vector<std::pair<std::uint32_t, std::size_t>>& stack,
                              std::uint32_t child, const std::string& source) {
  std::size_t from = stack.size();
  while (from > 0 && stack[from - 1].first != child) --from;
  std::string path, first;
  for (std::size_t i = from - 1; i < stack.size() && path.size() < 300; ++i) {
    const NodeGraph::Vertex& v = graph.vertices[stack[i].first];
    if (!v.counts) continue;  // a lookup step: the nodes name the cycle
    if (first.empty()) first = v.label;
    path += v.label + " -> ";
  }
  if (first.empty()) first = graph.vertices[child].label;
  throw InputError(source + ": " + first + " is its own ancestor (" + path + first +
                   "); a node hierarchy must be a tree");
}

}  // namespace

void check_node_graph(const NodeGraph& graph, const std::string& source) {
  enum class Mark : std::uint8_t { unseen, open, done };
  const std::size_t n = graph.vertices.size();
  std::vector<Mark> mark(n, Mark::unseen);
  std::vector<std::size_t> depth(n, 0), expanded(n, 0);
  std::vector<std::pair<std::uint32_t, std::size_t>> stack;  // vertex, next child
  for (std::uint32_t root = 0; root < n; ++root) {
    if (mark[root] != Mark::unseen) continue;
    mark[root] = Mark::open;
    stack.emplace_back(root, 0);
    while (!stack.empty()) {
      auto& [v, next] = stack.back();
      const NodeGraph::Vertex& vertex = graph.vertices[v];
      if (next < vertex.children.size()) {
        const std::uint32_t child = vertex.children[next++];
        if (mark[child] == Mark::open) throw_cycle(graph, stack, child, source);
        if (mark[child] == Mark::unseen) {
          mark[child] = Mark::open;
          stack.emplace_back(child, 0);
        }
        continue;
      }
      // Every child is done: this vertex's longest chain and its copied-out size.
      std::size_t deepest = 0, size = vertex.counts ? 1 : 0;
      for (const std::uint32_t child : vertex.children) {
        deepest = std::max(deepest, depth[child]);
        size = std::min(size + expanded[child], kMaxExpandedNodes + 1);  // saturate
      }
      depth[v] = deepest + (vertex.counts ? 1 : 0);
      expanded[v] = size;
      if (depth[v] > kMaxNodeDepth)
        throw InputError(source + ": nodes nested more than " + std::to_string(kMaxNodeDepth) +
                         " levels deep (below " + vertex.label + "); at most " +
                         std::to_string(kMaxNodeDepth) + " levels of node nesting");
      if (expanded[v] > kMaxExpandedNodes)
        throw InputError(source + ": more than " + std::to_string(kMaxExpandedNodes) +
                         " nodes once the nodes shared or instanced below " + vertex.label +
                         " are copied out; at most " + std::to_string(kMaxExpandedNodes));
      mark[v] = Mark::done;
      stack.pop_back();
    }
  }
}

}  // namespace papilio::io::detail
