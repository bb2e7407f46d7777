// The GLB/glTF editor: edits round-trip, and a file cut short (assimp writes
// on without a word when the disk is full) is an EnvironmentError, said as such.
#include "io/export/gltf_document.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "base/environment_error.h"
#include "support/model_test_util.h"

namespace papilio::io::detail {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  static const fs::path dir = test::scratch_dir("gltf_document");
  return dir / name;
}

void write(const fs::path& p, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

TEST(GltfDocument, AGlbRoundTripsWithItsBinaryChunkAndAligned) {
  GltfDocument doc;
  doc.format = GltfFormat::glb;
  doc.json = {{"asset", {{"version", "2.0"}}}};
  doc.after_json = {8, 0, 0, 0, 'B', 'I', 'N', 0, 1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<std::uint8_t> bytes = gltf_document_bytes(doc);
  EXPECT_EQ(bytes.size() % 4, 0u);
  write(scratch("a.glb"), bytes);
  const GltfDocument back = read_gltf_document(scratch("a.glb"), GltfFormat::glb);
  EXPECT_EQ(back.json, doc.json);
  EXPECT_EQ(back.after_json, doc.after_json);
}

TEST(GltfDocument, AFileCutShortIsAnEnvironmentErrorNamingTheDisk) {
  GltfDocument doc;
  doc.format = GltfFormat::glb;
  doc.json = {{"asset", {{"version", "2.0"}}}, {"nodes", std::vector<int>(50, 0)}};
  std::vector<std::uint8_t> bytes = gltf_document_bytes(doc);
  bytes.resize(bytes.size() / 2);
  write(scratch("cut.glb"), bytes);
  EXPECT_THROW(read_gltf_document(scratch("cut.glb"), GltfFormat::glb), EnvironmentError);
  const std::string json = R"({"asset": {"version": "2.0"}, "nodes": [)";
  write(scratch("cut.gltf"), {json.begin(), json.end()});
  try {
    read_gltf_document(scratch("cut.gltf"), GltfFormat::gltf);
    FAIL() << "no EnvironmentError";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find("disk full"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace papilio::io::detail
