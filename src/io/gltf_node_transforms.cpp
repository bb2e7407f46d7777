#include "io/gltf_node_transforms.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <assimp/scene.h>
#include <nlohmann/json.hpp>

namespace papilio::io::detail {
namespace {

using Json = nlohmann::ordered_json;  // keep assimp's key order: a stable, readable file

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
  if (translation != aiVector3D(0, 0, 0)) node["translation"] = {translation.x, translation.y, translation.z};
  if (rotation.x != 0 || rotation.y != 0 || rotation.z != 0 || rotation.w != 1) {
    node["rotation"] = {rotation.x, rotation.y, rotation.z, rotation.w};  // glTF order: x, y, z, w
  }
  if (scale != aiVector3D(1, 1, 1)) node["scale"] = {scale.x, scale.y, scale.z};
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot reopen exported file " + file.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot rewrite exported file " + file.string());
}

std::uint32_t read_u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
         std::uint32_t(b[at + 3]) << 24;
}

void put_u32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void patch_nodes(Json& document, const aiScene& scene) {
  std::vector<const aiNode*> nodes;
  if (scene.mRootNode != nullptr) collect_preorder(*scene.mRootNode, nodes);
  Json& json_nodes = document["nodes"];
  if (!json_nodes.is_array() || json_nodes.size() != nodes.size()) {
    throw std::runtime_error("exported glTF has " + std::to_string(json_nodes.size()) + " nodes, the scene " +
                             std::to_string(nodes.size()) + "; cannot restore node transforms");
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) write_trs(json_nodes[i], nodes[i]->mTransformation);
}

}  // namespace

void restore_node_transforms(const std::filesystem::path& file, const aiScene& scene, GltfFormat format) {
  std::vector<std::uint8_t> bytes = read_bytes(file);
  if (format == GltfFormat::gltf) {
    Json document = Json::parse(bytes.begin(), bytes.end());
    patch_nodes(document, scene);
    const std::string text = document.dump(2);
    write_bytes(file, std::vector<std::uint8_t>(text.begin(), text.end()));
    return;
  }
  // GLB: 12-byte header, then a JSON chunk and the BIN chunk (glTF 2.0 §4.4).
  if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0 || std::memcmp(&bytes[16], "JSON", 4) != 0) {
    throw std::runtime_error("exported file " + file.string() + " is not a GLB with a JSON chunk");
  }
  const std::uint32_t json_length = read_u32(bytes, 12);
  if (20 + std::size_t(json_length) > bytes.size()) throw std::runtime_error("truncated GLB " + file.string());
  Json document = Json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
  patch_nodes(document, scene);
  std::string json = document.dump();
  while (json.size() % 4 != 0) json.push_back(' ');  // chunks are 4-byte aligned, JSON padded with spaces
  const std::vector<std::uint8_t> rest(bytes.begin() + 20 + json_length, bytes.end());
  std::vector<std::uint8_t> out;
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + rest.size()));
  put_u32(out, static_cast<std::uint32_t>(json.size()));
  out.insert(out.end(), {'J', 'S', 'O', 'N'});
  out.insert(out.end(), json.begin(), json.end());
  out.insert(out.end(), rest.begin(), rest.end());
  write_bytes(file, out);
}

}  // namespace papilio::io::detail
