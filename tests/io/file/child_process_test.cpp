// Programs papilio drives (io/file/child_process.h): their output in a log,
// their scratch folder, and a stop that ends them and all they started.
#include "io/file/child_process.h"

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include "base/stop_request.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("papilio_child_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ChildProcess, ExitStatusLogAndScratchFolder) {
  const fs::path dir = fresh("status");
  EXPECT_EQ(run_program({"/bin/sh", "-c", "echo to-log; echo to-err >&2; echo $TMPDIR; exit 3"},
                        dir / "log", dir),
            3);
  const std::string log = read(dir / "log");
  EXPECT_NE(log.find("to-log"), std::string::npos);
  EXPECT_NE(log.find("to-err"), std::string::npos);
  EXPECT_NE(log.find(dir.string()), std::string::npos);  // TMPDIR is the scratch folder
  EXPECT_EQ(log_tail(dir / "log", 1), dir.string() + "\n");
  EXPECT_TRUE(find_program_on_path("sh").has_value());
  EXPECT_FALSE(find_program_on_path("no-such-program-papilio").has_value());
  fs::remove_all(dir);
}

TEST(ChildProcess, AStopEndsTheChildAndWhatItStartedWithinASecond) {
  const fs::path dir = fresh("stop");
  // The shell starts a grandchild that would outlive a kill of the shell alone.
  std::thread stopper([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    request_stop(SIGTERM);
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(
      run_program({"/bin/sh", "-c", "sleep 30 & echo $! > " + (dir / "pid").string() + "; wait"},
                  dir / "log"),
      Interrupted);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stopper.join();
  request_stop(0);
  EXPECT_LT(seconds, 1.5);
  // The grandchild is gone too (its group was signalled).
  const pid_t grandchild = std::stoi(read(dir / "pid"));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // Gone, or a zombie waiting for whoever adopted it to reap it.
  const std::string stat = read("/proc/" + std::to_string(grandchild) + "/stat");
  const std::size_t paren = stat.rfind(')');
  const char state = paren != std::string::npos && paren + 2 < stat.size() ? stat[paren + 2] : 'X';
  EXPECT_TRUE(state == 'X' || state == 'Z') << "sleep " << grandchild << " is in state " << state;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace papilio::io
