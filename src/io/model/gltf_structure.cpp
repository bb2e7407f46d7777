#include "io/model/gltf_structure.h"

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "io/model/external_files.h"
#include "io/model/model_limits.h"
#include "io/model/node_graph.h"

namespace papilio::io::detail {
namespace {

// Collects the node children and asset.version while tracking where in the
// document each value sits: the document is never built.
class GltfScan : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::vector<std::vector<std::uint64_t>> children;  // per node, as written
  std::vector<std::string> names;                    // per node, "" when it has none
  std::size_t node_count = 0;
  std::optional<std::string> version;
  bool too_deep = false;
  bool too_many = false;               // more nodes than kMaxExpandedNodes
  std::vector<ExternalFile> external;  // buffers' and images' uris, but data: URIs
  std::string error;                   // the parser's, when the JSON does not parse

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t n) override { return number(n < 0 ? kNotAnIndex : n); }
  bool number_unsigned(number_unsigned_t n) override { return number(n); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t& text) override {
    if (at({"asset", "version"})) version = text;
    if (const auto node = member_of_node("name")) name(*node) = text.substr(0, 64);
    struct Table {
      const char* key;
      const char* role;
    };
    for (const Table table : {Table{"buffers", "buffer "}, Table{"images", "image "}})
      if (const auto index = uri_of(table.key); index && text.rfind("data:", 0) != 0) {
        external.push_back({table.role + std::to_string(*index), text});
        // One more than the bound is enough to refuse it.
        if (external.size() > kMaxExternalFiles) return false;
      }
    return value();
  }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& name) override {
    stack_.back().key = name;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    error = e.what();
    return false;
  }

 private:
  static constexpr std::uint64_t kNotAnIndex = ~std::uint64_t{0};
  struct Level {
    bool array = false;
    std::string key;         // in an object: the member being read
    std::uint64_t next = 0;  // in an array: the element being read
  };
  std::vector<Level> stack_;
  std::size_t child_count_ = 0;

  // The value being read sits at this path of object keys from the root.
  bool at(std::initializer_list<const char*> keys) const {
    if (stack_.size() != keys.size()) return false;
    std::size_t i = 0;
    for (const char* key : keys)
      if (stack_[i].array || stack_[i++].key != key) return false;
    return true;
  }
  bool in_nodes() const {
    return stack_.size() >= 2 && !stack_[0].array && stack_[0].key == "nodes" && stack_[1].array;
  }
  // Reading nodes[i].<key>: the node's index i, else nullopt.
  std::optional<std::uint64_t> member_of_node(const char* key) const {
    if (stack_.size() != 3 || !in_nodes() || stack_[2].array || stack_[2].key != key)
      return std::nullopt;
    return stack_[1].next;
  }
  // Reading <table>[i].uri: the index i, else nullopt.
  std::optional<std::uint64_t> uri_of(const char* table) const {
    if (stack_.size() != 3 || stack_[0].array || stack_[0].key != table || !stack_[1].array ||
        stack_[2].array || stack_[2].key != "uri")
      return std::nullopt;
    return stack_[1].next;
  }
  // Reading an element of nodes[i].children: the node's index i, else nullopt.
  std::optional<std::uint64_t> children_of() const {
    if (stack_.size() != 4 || !in_nodes() || stack_[2].array || stack_[2].key != "children" ||
        !stack_[3].array)
      return std::nullopt;
    return stack_[1].next;
  }
  std::string& name(std::uint64_t node) {
    if (node >= names.size()) names.resize(node + 1);
    return names[node];
  }
  bool number(std::uint64_t n) {
    if (const auto node = children_of()) {
      if (*node >= children.size()) children.resize(*node + 1);
      children[*node].push_back(n);
      // Each child is a node once copied out (or an index assimp refuses).
      if (++child_count_ > kMaxExpandedNodes) {
        too_many = true;
        return false;
      }
    }
    return value();
  }
  bool value() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().next;
    if (stack_.size() == 2 && in_nodes()) node_count = stack_[1].next;
    // Stop before the per-node tables outgrow what the limit allows.
    if (node_count > kMaxExpandedNodes) too_many = true;
    return !too_many;
  }
  bool open(bool array) {
    if (stack_.size() >= kMaxNestingDepth) {
      too_deep = true;
      return false;
    }
    stack_.push_back({array, {}, 0});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return value();  // the closed array or object was one value of its parent
  }
};

}  // namespace

std::vector<ExternalFile> check_gltf_structure(std::string_view json, const std::string& source) {
  // A GLB's JSON chunk may be padded with NULs, which end assimp's JSON too.
  while (!json.empty() && json.back() == '\0') json.remove_suffix(1);
  GltfScan scan;
  nlohmann::json::sax_parse(json.begin(), json.end(), &scan);
  if (scan.too_deep)
    throw InputError(source + ": its JSON nests arrays and objects more than " +
                     std::to_string(kMaxNestingDepth) + " levels deep; at most " +
                     std::to_string(kMaxNestingDepth));
  if (scan.too_many)
    throw InputError(source + ": more than " + std::to_string(kMaxExpandedNodes) +
                     " nodes; at most " + std::to_string(kMaxExpandedNodes));
  if (scan.external.size() > kMaxExternalFiles)
    throw InputError(source + " names more than " + std::to_string(kMaxExternalFiles) +
                     " buffer and image files; at most " + std::to_string(kMaxExternalFiles));
  if (!scan.error.empty())
    throw InputError(source + " is not a glTF: its JSON does not parse (" + scan.error + ")");
  if (!scan.version || scan.version->substr(0, 2) != "2.")
    throw InputError(source + ": glTF asset.version is " +
                     (scan.version ? "'" + *scan.version + "'" : std::string("missing")) +
                     "; papilio reads glTF 2.0 (asset.version \"2.0\")");
  NodeGraph graph;
  scan.names.resize(scan.node_count);
  for (std::size_t i = 0; i < scan.node_count; ++i)
    graph.add("node " + std::to_string(i) + " '" + scan.names[i] + "'");
  for (std::size_t i = 0; i < scan.children.size() && i < scan.node_count; ++i)
    for (const std::uint64_t child : scan.children[i])
      if (child < scan.node_count)  // assimp refuses an index past the nodes
        graph.link(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(child));
  check_node_graph(graph, source);
  return std::move(scan.external);
}

}  // namespace papilio::io::detail
