#include "io/model/collada_structure.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/model/model_limits.h"
#include "io/model/node_graph.h"
#include "io/model/xml_tags.h"

namespace papilio::io::detail {
namespace {

constexpr std::size_t kMaxLabelChars = 64;

// An attribute's integer as pugixml's as_int/as_uint read it: leading blanks,
// a sign, 0x for hex, the digits up to the first other character; saturated.
std::int64_t xml_integer(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size() &&
         (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r'))
    ++i;
  const bool negative = i < text.size() && text[i] == '-';
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  int base = 10;
  if (text.substr(i, 2) == "0x" || text.substr(i, 2) == "0X") {
    base = 16;
    i += 2;
  }
  // Past any count a 1 GiB file holds, and small enough that count x stride fits.
  constexpr std::int64_t kMax = std::int64_t{1} << 31;
  std::int64_t value = 0;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    int digit = -1;
    if (c >= '0' && c <= '9') digit = c - '0';
    if (base == 16 && c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    if (base == 16 && c >= 'A' && c <= 'F') digit = c - 'A' + 10;
    if (digit < 0) break;
    value = std::min(value * base + digit, kMax);
  }
  return negative ? -value : value;
}

bool is_data_array(std::string_view name) {
  return name == "float_array" || name == "int_array" || name == "bool_array" ||
         name == "IDREF_array" || name == "Name_array" || name == "SIDREF_array" ||
         name == "token_array";
}

// An <accessor>: which values of its source array assimp reads.
struct Accessor {
  std::string source;  // the array's id
  std::int64_t count = 0, offset = 0, stride = 1;
  std::int64_t params = 0;  // its <param>s: the components read of each element
};

class ColladaGraph {
 public:
  explicit ColladaGraph(const std::string& source) : source_(source) {}

  void start(const XmlTag& tag) {
    if (open_.size() >= kMaxNestingDepth)
      throw InputError(source_ + ": XML elements nested more than " +
                       std::to_string(kMaxNestingDepth) + " levels deep; at most " +
                       std::to_string(kMaxNestingDepth));
    std::optional<std::uint32_t> vertex;
    if (tag.name == "node" || tag.name == "visual_scene") vertex = add_node(tag);
    read_data_layout(tag);
    if (tag.name == "instance_node" && !enclosing_.empty()) {
      const std::string url = tag.attribute("url");
      if (!url.empty() && url[0] == '#') graph_.link(enclosing_.back(), key(url.substr(1)));
    }
    if (tag.self_closing) return;
    open_.push_back(vertex.has_value());
    if (vertex) enclosing_.push_back(*vertex);
  }

  void end() {
    if (open_.empty()) return;  // a stray end tag: the XML parser's to refuse
    if (open_.back()) enclosing_.pop_back();
    open_.pop_back();
    if (accessor_depth_ > open_.size()) accessor_depth_ = 0;  // the accessor closed
  }

  void check() const {
    check_node_graph(graph_, source_);
    check_accessors();
  }

 private:
  std::uint32_t add_node(const XmlTag& tag) {
    if (++nodes_ > kMaxExpandedNodes)
      throw InputError(source_ + ": more than " + std::to_string(kMaxExpandedNodes) +
                       " nodes; at most " + std::to_string(kMaxExpandedNodes));
    const std::string id = tag.attribute("id"), name = tag.attribute("name");
    const std::uint32_t v = graph_.add(std::string(tag.name) + " '" +
                                       (id.empty() ? name : id).substr(0, kMaxLabelChars) + "'");
    if (!enclosing_.empty()) graph_.link(enclosing_.back(), v);
    // assimp looks an instanced node up by id, then by name or id: either may reach it.
    graph_.link(key(id), v);
    if (name != id && tag.name == "node") graph_.link(key(name), v);
    return v;
  }

  // Arrays and the accessors that index them: assimp 5.2 reads an accessor's
  // elements from its array without checking the array holds them.
  void read_data_layout(const XmlTag& tag) {
    if (is_data_array(tag.name)) {
      const std::int64_t count = std::max<std::int64_t>(0, xml_integer(tag.attribute("count")));
      const auto [at, added] = arrays_.try_emplace(tag.attribute("id"), count);
      if (!added) at->second = std::min(at->second, count);  // either may be the one read
    } else if (tag.name == "accessor") {
      Accessor a;
      const std::string source = tag.attribute("source");
      a.source = source.empty() ? source : source.substr(1);
      a.count = xml_integer(tag.attribute("count"));
      a.offset = std::max<std::int64_t>(0, xml_integer(tag.attribute("offset")));
      const std::string stride = tag.attribute("stride");
      if (!stride.empty()) a.stride = std::max<std::int64_t>(0, xml_integer(stride));
      accessors_.push_back(a);
      accessor_depth_ = tag.self_closing ? 0 : open_.size() + 1;
    } else if (tag.name == "param" && accessor_depth_ > 0 && !accessors_.empty()) {
      ++accessors_.back().params;
    }
  }

  void check_accessors() const {
    for (const Accessor& a : accessors_) {
      const auto array = arrays_.find(a.source);
      if (array == arrays_.end()) continue;  // assimp refuses a source it cannot find
      if (a.count < 0)
        throw InputError(source_ + ": an accessor of '#" + a.source.substr(0, kMaxLabelChars) +
                         "' has count " + std::to_string(a.count) + "; a count is at least 0");
      if (a.count == 0) continue;
      const std::int64_t last =
          a.offset + (a.count - 1) * a.stride + std::max<std::int64_t>(a.params, 1);
      if (last > array->second)
        throw InputError(source_ + ": an accessor reads " + std::to_string(last) +
                         " values of array '" + a.source.substr(0, kMaxLabelChars) +
                         "', which holds " + std::to_string(array->second) +
                         "; an accessor's offset + (count - 1) x stride + its params must fit "
                         "its array's count");
    }
  }

  // The vertex standing for "whatever a reference to this id or name reaches".
  std::uint32_t key(const std::string& name) {
    const auto [at, added] = keys_.try_emplace(name, 0);
    if (added) at->second = graph_.add("'#" + name.substr(0, kMaxLabelChars) + "'", false);
    return at->second;
  }

  const std::string& source_;
  NodeGraph graph_;
  std::map<std::string, std::uint32_t> keys_;
  std::vector<bool> open_;                // per open element: whether it is a graph vertex
  std::vector<std::uint32_t> enclosing_;  // the open nodes and scenes, innermost last
  std::size_t nodes_ = 0;
  std::map<std::string, std::int64_t> arrays_;  // id -> count
  std::vector<Accessor> accessors_;
  std::size_t accessor_depth_ = 0;  // the open accessor's depth, 0 outside one
};

}  // namespace

void check_collada_structure(std::string_view xml, const std::string& source) {
  ColladaGraph graph(source);
  scan_xml_tags(
      xml, [&](const XmlTag& tag) { graph.start(tag); }, [&] { graph.end(); });
  graph.check();
}

}  // namespace papilio::io::detail
