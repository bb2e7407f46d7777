#include "io/model/gltf_structure.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/input_error_of.h"

namespace papilio::io::detail {
namespace {

using papilio::testing::input_error_of;

// {"asset":{"version":"2.0"},"nodes":[...]} with node i's children as given.
std::string gltf_with_nodes(const std::string& nodes) {
  return R"({"asset":{"version":"2.0"},"nodes":[)" + nodes + "]}";
}

std::string chain_nodes(std::size_t length) {
  std::string nodes;
  for (std::size_t i = 0; i < length; ++i) {
    if (i > 0) nodes += ',';
    nodes += i + 1 < length ? R"({"children":[)" + std::to_string(i + 1) + "]}" : "{}";
  }
  return nodes;
}

std::string check(const std::string& json) {
  return input_error_of([&] { check_gltf_structure(json, "model file f.gltf"); });
}

TEST(GltfStructure, ARealisticHierarchyPasses) {
  EXPECT_EQ(check(gltf_with_nodes(
                R"({"name":"butterfly","children":[1]},{"name":"body","children":[2,3]},)"
                R"({"name":"wing_left"},{"name":"wing_right"})")),
            "no InputError");
}

TEST(GltfStructure, ANodeChainDeeperThanTheLimitIsRefused) {
  // Issue 22: assimp overflowed its stack on a 20,000-deep chain (10,000 still worked).
  EXPECT_EQ(check(gltf_with_nodes(chain_nodes(1000))), "no InputError");
  const std::string message = check(gltf_with_nodes(chain_nodes(20'000)));
  EXPECT_NE(message.find("model file f.gltf: nodes nested more than 1000 levels deep"),
            std::string::npos)
      << message;
}

TEST(GltfStructure, ACycleOfChildrenIsRefusedNamingTheNode) {
  const std::string message =
      check(gltf_with_nodes(R"({"name":"a","children":[1]},{"name":"b","children":[0]})"));
  EXPECT_NE(message.find("node 0 'a' is its own ancestor"), std::string::npos) << message;
}

TEST(GltfStructure, AChildSharedByParentsIsCountedOncePerCopy) {
  // 30 nodes, each listing the next twice: assimp would build 2^30 nodes.
  std::string nodes;
  for (int i = 0; i < 30; ++i)
    nodes += R"({"children":[)" + std::to_string(i + 1) + "," + std::to_string(i + 1) + "]},";
  nodes += "{}";
  const std::string message = check(gltf_with_nodes(nodes));
  EXPECT_NE(message.find("more than 100000 nodes once the nodes shared or instanced"),
            std::string::npos)
      << message;
}

TEST(GltfStructure, JsonNestedDeeperThanTheLimitIsRefusedBeforeAnyTreeIsBuilt) {
  // assimp's JSON reader recurses per level; this check streams.
  const std::string deep = R"({"asset":{"version":"2.0"},"extras":)" + std::string(100'000, '[') +
                           std::string(100'000, ']') + "}";
  const std::string message = check(deep);
  EXPECT_NE(message.find("its JSON nests arrays and objects more than 1000 levels deep"),
            std::string::npos)
      << message;
}

TEST(GltfStructure, TooManyNodesAreRefusedWhileReading) {
  std::string nodes = "{}";
  for (int i = 0; i < 100'000; ++i) nodes += ",{}";
  const std::string message = check(gltf_with_nodes(nodes));
  EXPECT_NE(message.find("more than 100000 nodes"), std::string::npos) << message;
}

TEST(GltfStructure, NotJsonOrNotVersion2IsRefused) {
  // Either would make assimp's glTF importers decline and every other importer try the file.
  EXPECT_NE(check(R"({"asset":)").find("is not a glTF: its JSON does not parse"),
            std::string::npos);
  EXPECT_NE(check(R"({"asset":{"version":"1.0"},"nodes":{}})")
                .find("glTF asset.version is '1.0'; papilio reads glTF 2.0"),
            std::string::npos);
  EXPECT_NE(check(R"({"nodes":[]})").find("glTF asset.version is missing"), std::string::npos);
}

TEST(GltfStructure, TheBufferAndImageFilesItNamesAreReturnedButNotDataUris) {
  const std::vector<ExternalFile> files = check_gltf_structure(
      R"({"asset":{"version":"2.0"},"buffers":[{"uri":"data:application/octet-stream;base64,AA=="},)"
      R"({"byteLength":4,"uri":"mesh.bin"}],"images":[{"uri":"wing%20left.png"}],)"
      R"("extras":{"uri":"not a file"}})",
      "model file f.gltf");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].role, "buffer 1");
  EXPECT_EQ(files[0].reference, "mesh.bin");
  EXPECT_EQ(files[1].role, "image 0");
  EXPECT_EQ(files[1].reference, "wing%20left.png");
}

TEST(GltfStructure, MoreFilesThanTheBoundAreRefusedWhileReading) {
  std::string buffers = R"({"uri":"b.bin"})";
  for (std::size_t i = 0; i < kMaxExternalFiles; ++i) buffers += R"(,{"uri":"b.bin"})";
  const std::string message = check(R"({"asset":{"version":"2.0"},"buffers":[)" + buffers + "]}");
  EXPECT_NE(message.find("model file f.gltf names more than 4096 buffer and image files"),
            std::string::npos)
      << message;
}

TEST(GltfStructure, AGlbChunkPaddedWithNulsPasses) {
  EXPECT_EQ(check(gltf_with_nodes("{}") + std::string(3, '\0')), "no InputError");
}

}  // namespace
}  // namespace papilio::io::detail
