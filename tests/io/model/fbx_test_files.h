#pragma once
// FBX files written by hand for the model tests: binary records (FBX 7.4,
// 32-bit offsets, as FBXBinaryTokenizer reads them) and ASCII text.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace papilio::test {

struct FbxProperty {
  char type;  // 'I' int32, 'L' int64, 'S' string
  std::int64_t integer = 0;
  std::string text;
};

struct FbxNode {
  std::string name;
  std::vector<FbxProperty> properties;
  std::vector<FbxNode> children;
  bool nested = false;  // a nested list (closed by a NUL record) even when empty
};

inline void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>(v >> (8 * i) & 0xFF);
}

inline std::string fbx_properties(const std::vector<FbxProperty>& properties) {
  std::string out;
  for (const FbxProperty& p : properties) {
    out += p.type;
    if (p.type == 'I') put_u32(out, static_cast<std::uint32_t>(p.integer));
    if (p.type == 'L') {
      put_u32(out, static_cast<std::uint32_t>(p.integer));
      put_u32(out, static_cast<std::uint32_t>(static_cast<std::uint64_t>(p.integer) >> 32));
    }
    if (p.type == 'S') {
      put_u32(out, static_cast<std::uint32_t>(p.text.size()));
      out += p.text;
    }
  }
  return out;
}

// Appends `node` to `out` (whose size is the node's file offset). Iterative
// over depth would be kinder, but the tests nest only a few thousand levels.
inline void put_fbx_node(std::string& out, const FbxNode& node) {
  const std::size_t start = out.size();
  put_u32(out, 0);  // end offset, patched below
  put_u32(out, static_cast<std::uint32_t>(node.properties.size()));
  const std::string properties = fbx_properties(node.properties);
  put_u32(out, static_cast<std::uint32_t>(properties.size()));
  out += static_cast<char>(node.name.size());
  out += node.name;
  out += properties;
  if (node.nested || !node.children.empty()) {
    for (const FbxNode& child : node.children) put_fbx_node(out, child);
    out += std::string(13, '\0');
  }
  std::string end;
  put_u32(end, static_cast<std::uint32_t>(out.size()));
  out.replace(start, 4, end);
}

inline std::string binary_fbx(const std::vector<FbxNode>& top) {
  std::string out("Kaydara FBX Binary  \0\x1a\0", 23);
  put_u32(out, 7400);
  for (const FbxNode& node : top) put_fbx_node(out, node);
  out += std::string(13, '\0');
  return out;
}

// Records nested `depth` levels: {"a", {}, {{"a", {}, {...}}}}.
inline FbxNode nested_fbx_nodes(std::size_t depth) {
  FbxNode innermost{"leaf", {{'I', 1, {}}}, {}, false};
  for (std::size_t i = 0; i < depth; ++i) {
    FbxNode outer{"a", {}, {}, true};
    outer.children.push_back(std::move(innermost));
    innermost = std::move(outer);
  }
  return innermost;
}

// Models 1..n chained by connections (each the child of the one before, the
// first of the root: n + 1 nodes deep), the last linked back to the first
// when `cyclic`.
inline std::vector<FbxNode> model_chain_fbx(std::size_t n, bool cyclic) {
  FbxNode objects{"Objects", {}, {}, true}, connections{"Connections", {}, {}, true};
  for (std::size_t i = 1; i <= n; ++i) {
    const auto id = static_cast<std::int64_t>(i);
    std::string name("m");
    name.append(std::to_string(i));  // not "m" + ...: GCC 12 warns falsely (-Wrestrict) on that
    objects.children.push_back(
        {"Model", {{'L', id, {}}, {'S', 0, name}, {'S', 0, "Null"}}, {}, true});
    connections.children.push_back({"C", {{'S', 0, "OO"}, {'L', id, {}}, {'L', id - 1, {}}}, {}});
  }
  if (cyclic)
    connections.children.push_back(
        {"C", {{'S', 0, "OO"}, {'L', 1, {}}, {'L', static_cast<std::int64_t>(n), {}}}, {}});
  FbxNode header{"FBXHeaderExtension", {}, {{"FBXVersion", {{'I', 7400, {}}}, {}}}, true};
  return {header, objects, connections};
}

}  // namespace papilio::test
