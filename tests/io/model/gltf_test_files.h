#pragma once
// glTF files written by hand for the model tests: an animated camera (keys
// exactly as given, NaN and zero quaternions included, which no exporter
// writes) and node graphs of any shape. Buffers are embedded as data: URIs.

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace papilio::test {

inline std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = std::uint32_t(bytes[i]) << 16 |
                            (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0) |
                            (i + 2 < bytes.size() ? std::uint32_t(bytes[i + 2]) : 0);
    out += digits[n >> 18 & 63];
    out += digits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

struct CameraKeys {
  std::vector<float> times_s;
  std::vector<std::array<float, 3>> translations;
  std::vector<std::array<float, 4>> rotations_xyzw;
};

// A .gltf whose node "Camera" carries a perspective camera of `yfov_rad` and
// is animated by `keys` (translation and rotation on the same times).
inline void write_camera_gltf(const std::filesystem::path& file, const CameraKeys& keys,
                              double yfov_rad = 0.8) {
  std::vector<std::uint8_t> buffer;
  const auto append = [&buffer](const float* values, std::size_t count) {
    const std::size_t at = buffer.size();
    buffer.resize(at + count * sizeof(float));
    std::memcpy(buffer.data() + at, values, count * sizeof(float));
    return at;
  };
  const std::size_t n = keys.times_s.size();
  const std::size_t times_at = append(keys.times_s.data(), n);
  const std::size_t translations_at = append(keys.translations[0].data(), 3 * n);
  const std::size_t rotations_at = append(keys.rotations_xyzw[0].data(), 4 * n);
  using nlohmann::json;
  json gltf = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", json::array({{{"nodes", {0}}}})},
      {"nodes", json::array({{{"name", "Camera"}, {"camera", 0}}})},
      {"cameras", json::array({{{"type", "perspective"},
                                {"perspective", {{"yfov", yfov_rad}, {"znear", 0.01}}}}})},
      {"buffers",
       json::array({{{"byteLength", buffer.size()},
                     {"uri", "data:application/octet-stream;base64," + base64(buffer)}}})},
      {"bufferViews",
       json::array({{{"buffer", 0}, {"byteOffset", times_at}, {"byteLength", 4 * n}},
                    {{"buffer", 0}, {"byteOffset", translations_at}, {"byteLength", 12 * n}},
                    {{"buffer", 0}, {"byteOffset", rotations_at}, {"byteLength", 16 * n}}})},
      {"accessors",
       json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", n}, {"type", "SCALAR"}},
                    {{"bufferView", 1}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}},
                    {{"bufferView", 2}, {"componentType", 5126}, {"count", n}, {"type", "VEC4"}}})},
      {"animations",
       json::array(
           {{{"channels",
              json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                           {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}}})},
             {"samplers",
              json::array({{{"input", 0}, {"output", 1}}, {{"input", 0}, {"output", 2}}})}}})}};
  std::ofstream(file, std::ios::binary) << gltf.dump();
}

// A .gltf of `children[i]` per node (indices), the first node the scene's
// root, every node carrying one triangle.
inline void write_node_graph_gltf(const std::filesystem::path& file,
                                  const std::vector<std::vector<std::size_t>>& children) {
  const float triangle[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::vector<std::uint8_t> buffer(sizeof triangle);
  std::memcpy(buffer.data(), triangle, sizeof triangle);
  using nlohmann::json;
  json nodes = json::array();
  for (std::size_t i = 0; i < children.size(); ++i) {
    json node = {{"name", "n" + std::to_string(i)}, {"mesh", 0}};
    if (!children[i].empty()) node["children"] = children[i];
    nodes.push_back(node);
  }
  const json gltf = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", json::array({{{"nodes", {0}}}})},
      {"nodes", nodes},
      {"meshes",
       json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}}})}}})},
      {"buffers",
       json::array({{{"byteLength", buffer.size()},
                     {"uri", "data:application/octet-stream;base64," + base64(buffer)}}})},
      {"bufferViews", json::array({{{"buffer", 0}, {"byteLength", buffer.size()}}})},
      {"accessors", json::array({{{"bufferView", 0},
                                  {"componentType", 5126},
                                  {"count", 3},
                                  {"type", "VEC3"},
                                  {"min", {0, 0, 0}},
                                  {"max", {1, 1, 0}}}})}};
  std::ofstream(file, std::ios::binary) << gltf.dump();
}

// Node i's only child is node i + 1: a chain `length` nodes deep.
inline std::vector<std::vector<std::size_t>> node_chain(std::size_t length) {
  std::vector<std::vector<std::size_t>> children(length);
  for (std::size_t i = 0; i + 1 < length; ++i) children[i] = {i + 1};
  return children;
}

}  // namespace papilio::test
