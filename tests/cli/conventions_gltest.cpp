// What a user of render tools expects of every command: missing output
// folders are made (as Blender does) but a parent that is a file is exit 2
// with nothing written, --quiet is accepted everywhere, and --frames takes a list.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

// Short runs: one second of flight, tiny frames.
const std::string kShort = " --set simulation.duration_s=1 ";
const std::string kTiny = " --size 64x36 --msaa 0 ";

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    names.push_back(fs::relative(e.path(), dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputFoldersGLTest, MissingFoldersAreCreatedForEveryOutput) {
  const fs::path dir = fresh_folder("conventions", "create");
  const std::vector<std::pair<std::string, fs::path>> cases = {
      {"render --quiet --frames 0" + kTiny + kShort + "--output " +
           (dir / "r/a/b/f_####.png").string(),
       dir / "r/a/b/f_0000.png"},
      {"export --quiet --format glb" + kShort + "--out " + (dir / "e/shot/flight.glb").string(),
       dir / "e/shot/flight.glb"},
      {"export --quiet --format chan" + kShort + "--out " + (dir / "c/nuke/flight.chan").string(),
       dir / "c/nuke/flight_camera.chan"},
      {"simulate --quiet" + kShort + "--out " + (dir / "s/x/traj.csv").string(),
       dir / "s/x/traj.csv"},
      {"analyze forces --quiet --out " + (dir / "f/fig3.csv").string(), dir / "f/fig3.csv"},
  };
  for (const auto& [args, expected] : cases) {
    const CommandResult r = run_papilio(args);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    EXPECT_TRUE(fs::is_regular_file(expected)) << args;
  }
}

TEST(OutputFoldersGLTest, AParentThatIsAFileIsExitTwoAndNothingIsWritten) {
  const fs::path dir = fresh_folder("conventions", "file_parent");
  std::ofstream(dir / "plate.png") << "not a folder";
  const std::string below = (dir / "plate.png" / "deeper").string();
  const std::vector<std::string> commands = {
      "render --frames 0" + kTiny + kShort + "--output " + below + "/f_####.png",
      "render --frames 0" + kTiny + kShort + "--sidecar clip --output " + below + "/f_####.png",
      "export --format glb" + kShort + "--out " + below + "/flight.glb",
      "export --format gltf" + kShort + "--out " + below + "/flight.gltf",
      "export --format chan" + kShort + "--out " + below + "/flight.chan",
      "simulate" + kShort + "--out " + below + "/traj.json",
      "analyze forces --out " + below + "/fig3.csv",
  };
  for (const std::string& args : commands) {
    const CommandResult r = run_papilio(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find((dir / "plate.png").string() + "\" is a file"), std::string::npos)
        << args << "\n"
        << r.err;
    EXPECT_EQ(listing(dir), std::vector<std::string>{"plate.png"}) << args;
  }
}

TEST(OutputFoldersGLTest, BadInputFoundAfterTheOutputIsNamedCreatesNoFolder) {
  const fs::path dir = fresh_folder("conventions", "late_error");
  const CommandResult r =
      run_papilio("render --frames 0" + kTiny + "--set model.body_node=Torso --output " +
                  (dir / "new/f_####.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(fs::is_empty(dir)) << "the folder appeared although the run was refused";
}

TEST(QuietGLTest, EveryCommandAcceptsQuietAndThenWritesNothingToStderr) {
  const fs::path dir = fresh_folder("conventions", "quiet");
  const std::vector<std::string> commands = {
      "simulate --quiet" + kShort,
      "simulate --quiet" + kShort + "--out " + (dir / "t.csv").string(),
      "simulate --quiet --summary" + kShort,
      "analyze shapes --quiet",
      "analyze --quiet shapes",
      "analyze forces --quiet --vz 0",
      "analyze max-speed --quiet",
      "trim --quiet" + kShort,
      "info --quiet",
      "render --quiet --frames 0" + kTiny + kShort + "--output " + (dir / "f_####.png").string(),
      "export --quiet --format glb" + kShort + "--out " + (dir / "x.glb").string(),
  };
  for (const std::string& args : commands) {
    const CommandResult r = run_papilio(args);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    EXPECT_EQ(r.err, "") << args;
  }
  // Without --quiet the same commands do say something on stderr.
  EXPECT_NE(
      run_papilio("simulate" + kShort + "--out " + (dir / "u.csv").string()).err.find("wrote"),
      std::string::npos);
  EXPECT_NE(run_papilio("export --format glb" + kShort + "--out " + (dir / "y.glb").string())
                .err.find("wrote"),
            std::string::npos);
}

TEST(FrameListGLTest, RendersExactlyTheListedFrames) {
  const fs::path dir = fresh_folder("conventions", "frame_list");
  const CommandResult r = run_papilio("render --quiet --frames 0,30,50-56:3,2" + kTiny + kShort +
                                      "--output " + (dir / "f_####.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"f_0000.png", "f_0002.png", "f_0030.png",
                                                    "f_0050.png", "f_0053.png", "f_0056.png"}));
}

TEST(FrameListGLTest, AListedFrameOutsideTheClipIsExitTwoBeforeAnyFrame) {
  const fs::path dir = fresh_folder("conventions", "frame_list_bad");
  const CommandResult r = run_papilio("render --frames 0,30,9000" + kTiny + kShort + "--output " +
                                      (dir / "f_####.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("9000"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace papilio::testing
