// Ctrl-C and SIGTERM stop a render between frames: exit 128 + the signal,
// every PNG on disk whole, no temporary file left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "io/image/image_decode.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

struct Stopped {
  int exit_code = -1;
  double seconds_to_exit = 0;
};

// Starts a long render, waits for its first frame, sends `signal_number`.
Stopped render_and_signal(const fs::path& dir, int signal_number) {
  const std::string binary = std::string(PAPILIO_BINARY_DIR) + "/papilio";
  const std::string output = (dir / "f_####.png").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(binary.c_str(), binary.c_str(), "render", "--quiet", "--size", "160x90", "--output",
            output.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(dir / "f_0000.png") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const auto sent = std::chrono::steady_clock::now();
  ::kill(pid, signal_number);
  int status = 0;
  ::waitpid(pid, &status, 0);
  Stopped s;
  s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  s.seconds_to_exit = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  return s;
}

void expect_only_whole_frames(const fs::path& dir) {
  std::size_t frames = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.front(), 'f') << "left behind: " << name;
    EXPECT_NO_THROW(io::read_image_file(entry.path())) << name;
    ++frames;
  }
  EXPECT_GT(frames, 0u);
  EXPECT_LT(frames, 1201u) << "the render was not stopped";
}

TEST(SignalsGLTest, SigintStopsTheRenderWithExit130) {
  const fs::path dir = fresh_folder("signals", "sigint");
  const Stopped s = render_and_signal(dir, SIGINT);
  EXPECT_EQ(s.exit_code, 130);
  // Liveness, not a benchmark: the render checks between frames (a few ms each here).
  EXPECT_LT(s.seconds_to_exit, 10.0);
  expect_only_whole_frames(dir);
}

TEST(SignalsGLTest, SigtermStopsTheRenderWithExit143) {
  const fs::path dir = fresh_folder("signals", "sigterm");
  const Stopped s = render_and_signal(dir, SIGTERM);
  EXPECT_EQ(s.exit_code, 143);
  EXPECT_LT(s.seconds_to_exit, 10.0);
  expect_only_whole_frames(dir);
}

}  // namespace
}  // namespace papilio::testing
