// Render farms on this machine: GNU parallel running chunks at once into one
// folder, and processes sharing a folder through placeholders. Frames must
// equal a one-process render byte for byte, and each be rendered once.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

// Two seconds of flight, tiny frames: 121 frames.
const std::string kClip = " --quiet --size 96x54 --set simulation.duration_s=2 ";
constexpr std::size_t kClipFrames = 121;

std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    files[e.path().filename().string()] = {std::istreambuf_iterator<char>(in),
                                           std::istreambuf_iterator<char>()};
  }
  return files;
}

// Each test its own reference folder: ctest runs the tests as parallel processes.
std::map<std::string, std::string> one_process_render() {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path dir = fresh_folder("farm", "reference_" + test);
  const CommandResult r =
      run_papilio("render" + kClip + "--output " + (dir / "f_####.png").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return files_of(dir);
}

TEST(FarmGLTest, GnuParallelChunksEqualOneProcessByteForByte) {
  if (run_command("command -v parallel").exit_code != 0)
    GTEST_SKIP() << "GNU parallel is not installed (bash cmake/setup.sh test installs it)";
  const fs::path dir = fresh_folder("farm", "parallel");
  const std::string command = "parallel --will-cite --halt now,fail=1 -j4 " +
                              std::string(PAPILIO_BINARY_DIR) + "/papilio render" + kClip +
                              "--frames {} --output " + (dir / "f_####.png").string() +
                              " ::: 0-29 30-59 60-89 90-120";
  const CommandResult r = run_command(command);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto files = files_of(dir);
  EXPECT_EQ(files.size(), kClipFrames);
  EXPECT_TRUE(files == one_process_render())
      << "a chunked frame differs from the one-process render";
}

TEST(FarmGLTest, FourProcessesSharingAFolderRenderEachFrameOnce) {
  const fs::path dir = fresh_folder("farm", "placeholders");
  // Four at once, each asked for the whole clip; without --quiet each reports what it rendered.
  std::string command;
  for (int i = 0; i < 4; ++i) {
    command += std::string(PAPILIO_BINARY_DIR) +
               "/papilio render --size 96x54 --set simulation.duration_s=2 " +
               "--placeholders --no-overwrite --output " + (dir / "f_####.png").string() + " 2>" +
               (dir.parent_path() / ("placeholders_" + std::to_string(i) + ".log")).string() +
               " & ";
  }
  const CommandResult r = run_command("bash -c '" + command + " wait'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t rendered = 0;
  const std::regex summary(R"(render: (\d+) frames in)");
  for (int i = 0; i < 4; ++i) {
    std::ifstream in(dir.parent_path() / ("placeholders_" + std::to_string(i) + ".log"));
    const std::string log{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, summary)) << log;
    rendered += std::stoul(m[1]);
  }
  EXPECT_EQ(rendered, kClipFrames) << "some frame was rendered twice or not at all";
  const auto files = files_of(dir);
  EXPECT_EQ(files.size(), kClipFrames);
  EXPECT_TRUE(files == one_process_render());
}

TEST(FarmGLTest, NoOverwriteResumesAnInterruptedClip) {
  const fs::path dir = fresh_folder("farm", "resume");
  const std::string out = " --output " + (dir / "f_####.png").string();
  ASSERT_EQ(run_papilio("render" + kClip + "--frames 0-59" + out).exit_code, 0);
  const fs::file_time_type first_written = fs::last_write_time(dir / "f_0000.png");
  const CommandResult r =
      run_papilio("render --size 96x54 --set simulation.duration_s=2 --no-overwrite" + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("render: 61 frames"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("60 skipped"), std::string::npos) << r.err;
  EXPECT_EQ(fs::last_write_time(dir / "f_0000.png"), first_written)
      << "a finished frame was rendered again";
  EXPECT_TRUE(files_of(dir) == one_process_render());
}

}  // namespace
}  // namespace papilio::testing
