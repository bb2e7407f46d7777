#include "io/file/staging.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <string>

#include "base/input_error.h"
#include "io/file/file_names.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

TEST(Staging, TemporaryNamesAreHiddenNameTheirTargetAndNeverRepeat) {
  EXPECT_EQ(temporary_name_prefix("renders/x/frame_0001.png"), ".frame_0001.png.tmp-");
  std::set<fs::path> seen;
  for (int i = 0; i < 100; ++i) {
    const fs::path p = temporary_path_for("renders/x/frame_0001.png");
    EXPECT_EQ(p.parent_path(), fs::path("renders/x"));
    EXPECT_EQ(
        p.filename().string().rfind(".frame_0001.png.tmp-" + std::to_string(::getpid()) + "-", 0),
        0u)
        << p;
    EXPECT_TRUE(seen.insert(p).second) << p;
  }
  EXPECT_EQ(temporary_path_for("a.glb").parent_path(), fs::path("."));
}

TEST(Staging, FolderIsMadeBesideTheTargetAndRemovedWithItsContents) {
  const fs::path dir =
      fs::temp_directory_path() / ("papilio_staging_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::path staged;
  {
    const StagingFolder staging(dir / "flight.gltf");
    staged = staging.path();
    EXPECT_EQ(staged.parent_path(), dir);
    EXPECT_TRUE(fs::is_directory(staged));
    std::ofstream(staged / "half_written.bin") << "x";
  }
  EXPECT_FALSE(fs::exists(staged));
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THROW(StagingFolder(dir / "missing" / "flight.gltf"), InputError);
  fs::remove_all(dir);
}

TEST(FileNames, FolderOfABareNameIsTheWorkingFolder) {
  EXPECT_EQ(folder_of("flight.glb"), fs::path("."));
  EXPECT_EQ(folder_of("out/flight.glb"), fs::path("out"));
  EXPECT_EQ(lowercase_extension("A/Flight.GLB"), ".glb");
  EXPECT_EQ(lowercase_extension("noext"), "");
}

}  // namespace
}  // namespace papilio::io

namespace papilio::io {
namespace {

TEST(Staging, ALegalLongFileNameStillHasALegalTemporaryName) {
  const std::string name(250, 'n');  // NAME_MAX is 255
  const std::filesystem::path p = temporary_path_for("out/" + name);
  EXPECT_LE(p.filename().string().size(), 255u) << p;
  EXPECT_EQ(p.filename().string().rfind(temporary_name_prefix("out/" + name), 0), 0u);
}

}  // namespace
}  // namespace papilio::io
