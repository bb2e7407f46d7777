#pragma once
// Internal to io/model: what a Collada (.dae) document must be before assimp
// reads it. assimp 5.2 reads nested <node>s recursively and builds each
// <instance_node> as a copy of the node it names, with no cycle check: a node
// that instances itself recurses until the stack is gone.

#include <string>
#include <string_view>

namespace papilio::io::detail {

// InputError "<source>: ..." when XML elements nest deeper than
// kMaxNestingDepth, or the graph of <node>s, <visual_scene>s and
// <instance_node url="#..."> references has a cycle or passes the node limits
// (model_limits.h). A reference is taken to reach every node whose id or name
// it matches, as assimp may resolve it by either: a superset of assimp's graph.
// Also when an <accessor> would read past the data array it indexes (assimp
// 5.2 reads the values unchecked: a crash on a float_array of count 0).
// Not a validator: XML that does not parse is left for assimp to refuse.
void check_collada_structure(std::string_view xml, const std::string& source);

}  // namespace papilio::io::detail
