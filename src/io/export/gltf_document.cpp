#include "io/export/gltf_document.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <assimp/scene.h>

#include "base/environment_error.h"

namespace papilio::io::detail {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kGlbHeaderBytes = 12;
constexpr std::size_t kChunkHeaderBytes = 8;

std::uint32_t read_u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
         std::uint32_t(b[at + 3]) << 24;
}

void put_u32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void collect_preorder(const aiNode& node, std::vector<const aiNode*>& out) {
  out.push_back(&node);
  for (unsigned i = 0; i < node.mNumChildren; ++i) collect_preorder(*node.mChildren[i], out);
}

bool exactly_identity(const aiMatrix4x4& m) {
  const aiMatrix4x4 identity;
  for (unsigned r = 0; r < 4; ++r) {
    for (unsigned c = 0; c < 4; ++c) {
      if (m[r][c] != identity[r][c]) return false;
    }
  }
  return true;
}

void write_trs(Json& node, const aiMatrix4x4& transform) {
  node.erase("matrix");
  node.erase("translation");
  node.erase("rotation");
  node.erase("scale");
  if (exactly_identity(transform)) return;
  aiVector3D scale, translation;
  aiQuaternion rotation;
  transform.Decompose(scale, rotation, translation);
  if (translation != aiVector3D(0, 0, 0))
    node["translation"] = {translation.x, translation.y, translation.z};
  if (rotation.x != 0 || rotation.y != 0 || rotation.z != 0 || rotation.w != 1) {
    node["rotation"] = {rotation.x, rotation.y, rotation.z, rotation.w};  // glTF order: x, y, z, w
  }
  if (scale != aiVector3D(1, 1, 1)) node["scale"] = {scale.x, scale.y, scale.z};
}

}  // namespace

namespace {

// assimp reports no write errors: a full disk shows up as a file cut short.
Json parse_or_explain(const std::filesystem::path& file, auto begin, auto end) {
  try {
    return Json::parse(begin, end);
  } catch (const Json::parse_error& e) {
    throw EnvironmentError("assimp's " + file.filename().string() + " cannot be read back (" +
                           e.what() + "); was the disk full?");
  }
}

}  // namespace

GltfDocument read_gltf_document(const std::filesystem::path& file, GltfFormat format) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot reopen exported file " + file.string());
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                        std::istreambuf_iterator<char>()};
  GltfDocument document;
  document.format = format;
  if (format == GltfFormat::gltf) {
    document.json = parse_or_explain(file, bytes.begin(), bytes.end());
    return document;
  }
  const std::size_t json_start = kGlbHeaderBytes + kChunkHeaderBytes;
  if (bytes.size() < json_start || std::memcmp(bytes.data(), "glTF", 4) != 0 ||
      std::memcmp(&bytes[16], "JSON", 4) != 0) {
    throw EnvironmentError("exported file " + file.string() +
                           " is not a GLB with a JSON chunk (cut short?)");
  }
  const std::size_t json_end = json_start + read_u32(bytes, kGlbHeaderBytes);
  if (json_end > bytes.size())
    throw EnvironmentError("exported GLB " + file.string() + " is cut short; was the disk full?");
  document.json = parse_or_explain(file, bytes.begin() + json_start,
                                   bytes.begin() + static_cast<long>(json_end));
  document.after_json.assign(bytes.begin() + static_cast<long>(json_end), bytes.end());
  return document;
}

std::vector<std::uint8_t> gltf_document_bytes(const GltfDocument& document) {
  if (document.format == GltfFormat::gltf) {
    const std::string text = document.json.dump(2);
    return {text.begin(), text.end()};
  }
  std::string json = document.json.dump();
  while (json.size() % 4 != 0)
    json.push_back(' ');  // chunks are 4-byte aligned, JSON padded with spaces
  std::vector<std::uint8_t> out;
  out.reserve(kGlbHeaderBytes + kChunkHeaderBytes + json.size() + document.after_json.size());
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(kGlbHeaderBytes + kChunkHeaderBytes + json.size() +
                                          document.after_json.size()));
  put_u32(out, static_cast<std::uint32_t>(json.size()));
  out.insert(out.end(), {'J', 'S', 'O', 'N'});
  out.insert(out.end(), json.begin(), json.end());
  out.insert(out.end(), document.after_json.begin(), document.after_json.end());
  return out;
}

void restore_node_transforms(Json& json, const aiScene& scene) {
  std::vector<const aiNode*> nodes;
  if (scene.mRootNode != nullptr) collect_preorder(*scene.mRootNode, nodes);
  Json& json_nodes = json["nodes"];
  if (!json_nodes.is_array() || json_nodes.size() != nodes.size()) {
    throw std::runtime_error("exported glTF has " + std::to_string(json_nodes.size()) +
                             " nodes, the scene " + std::to_string(nodes.size()) +
                             "; cannot restore node transforms");
  }
  for (std::size_t i = 0; i < nodes.size(); ++i)
    write_trs(json_nodes[i], nodes[i]->mTransformation);
}

}  // namespace papilio::io::detail
