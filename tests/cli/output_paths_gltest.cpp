// Every output path of render and export is checked before any work: a
// folder where a file goes is exit 2 with nothing written (the probe found
// each of these rendering first, then failing).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

std::size_t entries_in(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir)) ++n;
  return n;
}

struct Blocked {
  std::string name;     // a case's folder
  std::string folder;   // made where a file goes
  std::string args;     // {} is the case's folder
  std::string message;  // a piece of the error
};

class OutputPathsGLTest : public ::testing::TestWithParam<Blocked> {};

TEST_P(OutputPathsGLTest, AFolderWhereAFileGoesIsExitTwoBeforeAnyWork) {
  const Blocked& b = GetParam();
  const fs::path dir = fresh_folder("output_paths", b.name);
  fs::create_directories(dir / b.folder);
  std::string args = b.args;
  for (auto at = args.find("{}"); at != std::string::npos; at = args.find("{}"))
    args.replace(at, 2, dir.string());
  const CommandResult r = run_papilio(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
  EXPECT_EQ(entries_in(dir), 1u) << "only the blocking folder is there";
}

INSTANTIATE_TEST_SUITE_P(
    RenderAndExport, OutputPathsGLTest,
    ::testing::Values(
        Blocked{"video", "x.mp4", "render --size 64x36 --frames 0-3 --output {}/x.mp4",
                "x.mp4 is an existing folder"},
        Blocked{"first_frame", "f_0000.png",
                "render --size 64x36 --frames 0-1 --output {}/f_####.png",
                "f_0000.png is an existing folder"},
        // The probe's case: f_0001.png was written before f_0000.png failed.
        Blocked{"later_frame", "f_0002.png",
                "render --size 64x36 --frames 0-3 --output {}/f_####.png", "frame 2's file"},
        Blocked{"sidecar", "f_0000.json",
                "render --size 64x36 --frames 0 --sidecar --output {}/f_####.png",
                "frame 0's sidecar"},
        Blocked{"clip_sidecar", "f_clip.json",
                "render --size 64x36 --frames 0 --sidecar clip --output {}/f_####.png",
                "--sidecar clip"},
        Blocked{"gltf_bin", "e.bin", "export --format gltf --frames 0-10 --out {}/e.gltf",
                "--out's buffer"},
        Blocked{"chan_body", "e_body.chan", "export --format chan --frames 0-10 --out {}/e.chan",
                "--out's body"},
        Blocked{"chan_instance", "e_lead.chan",
                "export --scene " PAPILIO_SOURCE_DIR
                "/docs/scenes/instances.toml --format chan --frames 0-10 --out {}/e.chan",
                "--out's bodies"}),
    [](const ::testing::TestParamInfo<Blocked>& info) { return info.param.name; });

// A video is one file: a run of '#' in its name becomes the frames it holds,
// as Blender names a movie.
TEST(OutputPathsGLTest, AVideoPatternNamesTheFramesItHolds) {
  const fs::path dir = fresh_folder("output_paths", "video_range");
  const CommandResult r = run_papilio("render --quiet --size 64x36 --frames 3-20 --output " +
                                      (dir / "a_####.mp4").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "a_0003-0020.mp4"));
  EXPECT_EQ(entries_in(dir), 1u);
}

}  // namespace
}  // namespace papilio::testing
