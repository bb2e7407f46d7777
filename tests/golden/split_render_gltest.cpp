// Frames are a pure function of (scene, frame number) (DESIGN.md "Rendering"):
// rendering frames 0-99 in one `papilio render` equals rendering 0-49 and
// 50-99 in two other processes (run at the same time, as a render farm would),
// byte for byte: `papilio render --frames A-B --size 128x72 --msaa 4`.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "golden_image.h"

namespace papilio::golden {
namespace {

std::string papilio_render(const fs::path& out_dir, const std::string& frames,
                           const std::string& extra) {
  return std::string(PAPILIO_BINARY_DIR) + "/papilio render --frames " + frames +
         " --size 128x72 --msaa 4 --quiet " + extra + " --output " +
         (out_dir / "f_####.png").string();
}

int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

void check_split(const std::string& what, const std::string& extra) {
  const fs::path whole = work_dir(what + "_whole");
  const fs::path shards = work_dir(what + "_shards");
  const std::string cmd_whole = papilio_render(whole, "0-99", extra);
  const std::string cmd_a = papilio_render(shards, "0-49", extra);
  const std::string cmd_b = papilio_render(shards, "50-99", extra);
  // The two shards run concurrently in their own processes.
  FILE* a = ::popen(cmd_a.c_str(), "r");
  FILE* b = ::popen(cmd_b.c_str(), "r");
  ASSERT_TRUE(a && b);
  const int status_a = ::pclose(a);
  const int status_b = ::pclose(b);
  ASSERT_EQ(exit_code(status_a), 0) << cmd_a;
  ASSERT_EQ(exit_code(status_b), 0) << cmd_b;
  ASSERT_EQ(exit_code(std::system(cmd_whole.c_str())), 0) << cmd_whole;

  int compared = 0;
  for (int f = 0; f <= 99; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "f_%04d.png", f);
    ASSERT_TRUE(fs::exists(whole / name)) << whole / name;
    ASSERT_TRUE(fs::exists(shards / name)) << shards / name;
    EXPECT_TRUE(read_bytes(whole / name) == read_bytes(shards / name))
        << "frame " << f << " differs: " << whole / name << " vs " << shards / name;
    ++compared;
  }
  EXPECT_EQ(compared, 100);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(shards)) files += e.path().extension() == ".png";
  EXPECT_EQ(files, 100u) << "the shards should write exactly frames 0-99";
}

TEST(SplitRenderGLTest, Frames0To99InOneRunEqualTwoShardedProcesses) { check_split("follow", ""); }

// The side camera draws the flight-path trail, which must come from the whole
// run, not from the shard's own frames.
TEST(SplitRenderGLTest, SideCameraTrailFrames0To99EqualTwoShardedProcesses) {
  check_split("side", "--camera side");
}

}  // namespace
}  // namespace papilio::golden
