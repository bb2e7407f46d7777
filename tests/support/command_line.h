#pragma once
// Running programs from tests as a user would, and scratch folders for their
// output in the build tree. Shared by every test that drives a binary.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace papilio::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout, or stdout and stderr together when merged
  std::string err;
};

// Runs a shell command; stderr is captured apart unless merge_stderr.
inline CommandResult run_command(const std::string& command, bool merge_stderr = false) {
  static int calls = 0;
  const std::filesystem::path err_file = std::filesystem::temp_directory_path() /
                                         ("papilio_test_stderr_" + std::to_string(::getpid()) +
                                          "_" + std::to_string(++calls) + ".txt");
  const std::string shell = command + (merge_stderr ? " 2>&1" : " 2>" + err_file.string());
  CommandResult r;
  FILE* pipe = ::popen(shell.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    r.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (!merge_stderr) {
    std::ifstream in(err_file);
    std::ostringstream s;
    s << in.rdbuf();
    r.err = s.str();
    std::filesystem::remove(err_file);
  }
  return r;
}

// The built papilio binary with these arguments.
inline CommandResult run_papilio(const std::string& args) {
  // Appended, not `std::string(...) + "..."`: GCC 12 misreads that temporary's
  // bounds (-Warray-bounds) once inlined.
  std::string command = PAPILIO_BINARY_DIR;
  command += "/papilio ";
  command += args;
  return run_command(command);
}

// A file's bytes as text (empty when it cannot be read).
inline std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// An empty folder under the build tree's test_scratch/GROUP/NAME.
inline std::filesystem::path fresh_folder(const std::string& group, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(PAPILIO_BINARY_DIR) / "test_scratch" / group / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace papilio::testing
