#pragma once
// Internal to io/export: a glTF file as assimp wrote it, opened for the edits
// assimp 5.2 cannot make, then serialised once. A .gltf is its JSON; a .glb
// is a 12-byte header, a JSON chunk and the BIN chunk (glTF 2.0 §4.4), kept
// as bytes here since the edits touch only the JSON.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/export/gltf_writer.h"

struct aiScene;

namespace papilio::io::detail {

struct GltfDocument {
  GltfFormat format = GltfFormat::glb;
  nlohmann::ordered_json json;           // ordered: keeps assimp's key order, a stable file
  std::vector<std::uint8_t> after_json;  // .glb: every chunk after the JSON chunk
};

// std::runtime_error when the file is not a glTF of that format.
GltfDocument read_gltf_document(const std::filesystem::path& file, GltfFormat format);

std::vector<std::uint8_t> gltf_document_bytes(const GltfDocument& document);

// assimp's exporter writes a node transform only when aiMatrix4x4::IsIdentity()
// is false, and that test has an epsilon of 1e-2: in a model measured in metres
// every offset below 1 cm (a wing hinge 2 mm from the body axis) becomes
// identity. This writes each node's transform exactly, as glTF TRS (which
// animation channels also require). The JSON's nodes are in the exporter's
// order, a pre-order walk of scene.mRootNode.
void restore_node_transforms(nlohmann::ordered_json& json, const aiScene& scene);

}  // namespace papilio::io::detail
