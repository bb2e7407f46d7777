#include "io/model/external_files.h"

#include <sys/stat.h>

#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "support/input_error_of.h"
#include "support/model_test_util.h"

namespace papilio::io::detail {
namespace {

using papilio::testing::input_error_of;

TEST(ExternalFiles, PercentEscapesAreDecodedAndMalformedOnesKept) {
  EXPECT_EQ(percent_decoded("wing%20left.png"), "wing left.png");
  EXPECT_EQ(percent_decoded("a%2fb%2Fc"), "a/b/c");
  EXPECT_EQ(percent_decoded("100%"), "100%");
  EXPECT_EQ(percent_decoded("%zz%4"), "%zz%4");
}

TEST(ExternalFiles, FilesAndMissingNamesPassAFolderOrAFifoIsRefusedNamingIt) {
  // A FIFO made assimp block for ever on a glTF's buffer or an OBJ's mtllib (issue 22).
  const auto dir = test::scratch_dir("external_files");
  std::ofstream(dir / "mesh.bin") << "data";
  std::ofstream(dir / "wing left.png") << "png";
  std::filesystem::create_directory(dir / "textures");
  ASSERT_EQ(::mkfifo((dir / "pipe.bin").c_str(), 0600), 0);
  const std::string source = "model file m.gltf";
  const std::vector<ExternalFile> fine = {
      {"buffer 0", "mesh.bin"}, {"image 0", "wing%20left.png"}, {"image 1", "missing.png"}};
  EXPECT_EQ(input_error_of([&] { check_external_files(dir, fine, source); }), "no InputError");

  const std::vector<ExternalFile> fifo = {{"buffer 0", "mesh.bin"}, {"buffer 1", "pipe.bin"}};
  EXPECT_EQ(input_error_of([&] { check_external_files(dir, fifo, source); }),
            "model file m.gltf: its buffer 1 names 'pipe.bin' (" + (dir / "pipe.bin").string() +
                "), which is not a regular file; a model's buffers, images and material "
                "libraries are files");
  const std::vector<ExternalFile> folder = {{"image 2", "textures"}};
  EXPECT_NE(input_error_of([&] { check_external_files(dir, folder, source); })
                .find("its image 2 names 'textures' (" + (dir / "textures").string() +
                      "), which is a folder"),
            std::string::npos);
}

TEST(ExternalFiles, MoreThanTheBoundIsRefused) {
  const std::vector<ExternalFile> many(kMaxExternalFiles + 1, {"buffer 0", "b.bin"});
  EXPECT_NE(input_error_of([&] {
              check_external_files("/nonexistent", many, "model file m");
            }).find("a model names at most 4096"),
            std::string::npos);
}

}  // namespace
}  // namespace papilio::io::detail
