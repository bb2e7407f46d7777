#pragma once
// Running papilio and stopping it with a signal as a user (Ctrl-C) or a
// scheduler (SIGTERM) would, for the tests of stops and of what a stopped run
// reports.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace papilio::testing {

struct Stopped {
  int exit_code = -1;
  double seconds_to_exit = 0;
};

// Whether process `pid` has a handler for `signal_number` (/proc's SigCgt mask).
inline bool catches(pid_t pid, int signal_number) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("SigCgt:", 0) == 0) {
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      return (mask >> (signal_number - 1)) & 1u;
    }
  return false;
}

// Starts papilio with `args` in `dir` (its stdout into `stdout_file` when
// given), waits until `ready` (polled; 60 s at most), sends `signal_number`
// and times the exit.
inline Stopped run_and_signal(const std::filesystem::path& dir,
                              const std::vector<std::string>& args, int signal_number,
                              const std::function<bool()>& ready,
                              const std::filesystem::path& stdout_file = {}) {
  const std::string binary = std::string(PAPILIO_BINARY_DIR) + "/papilio";
  std::vector<char*> argv{const_cast<char*>(binary.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    if (!stdout_file.empty()) {
      const int fd = ::open(stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0 || ::dup2(fd, 1) < 0) ::_exit(125);
    }
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  // Ready, and past its start-up: the stop handler is installed (a signal
  // before that ends a process that has written nothing, but not with 130/143;
  // on a loaded machine loading the libraries alone can take 100 ms).
  while ((!ready() || !catches(pid, signal_number)) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto sent = std::chrono::steady_clock::now();
  ::kill(pid, signal_number);
  int status = 0;
  ::waitpid(pid, &status, 0);
  Stopped s;
  s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  s.seconds_to_exit =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  return s;
}

}  // namespace papilio::testing
