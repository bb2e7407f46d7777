#pragma once
// How deep and how large a model file's structure may be before assimp sees
// it. assimp's importers recurse once per level of nesting (XML elements,
// JSON values, FBX records, nodes) and follow node references without a cycle
// check: a deep or cyclic file overflows the stack (issue 22). The limits sit
// far above any real rig or set and far below where assimp's recursion fails
// (a 10,000-deep glTF node chain still imports; 20,000 does not).

#include <cstddef>

namespace papilio::io {

// Levels of node nesting (glTF children, Collada <node> and <instance_node>,
// FBX Model parent links), counted along the longest chain from a root.
inline constexpr std::size_t kMaxNodeDepth = 1000;

// Levels of syntactic nesting: JSON arrays and objects, XML elements, FBX
// records (ASCII braces or binary nested records).
inline constexpr std::size_t kMaxNestingDepth = 1000;

// Nodes once every shared child and instanced node is copied out, as assimp
// builds them: bounds a small file that instances a node 2^N times.
inline constexpr std::size_t kMaxExpandedNodes = 100'000;

// A PLY header ends with an end_header line within this many bytes (assimp
// 5.2 spins forever on a header without one).
inline constexpr std::size_t kMaxPlyHeaderBytes = 64 * 1024;

}  // namespace papilio::io
