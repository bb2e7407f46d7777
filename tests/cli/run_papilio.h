#pragma once
// Runs the built papilio binary as a user would and captures what it prints.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace papilio::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline CommandResult run_papilio(const std::string& args) {
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() /
      ("papilio_cli_stderr_" + std::to_string(::getpid()) + ".txt");
  const std::string command =
      std::string(PAPILIO_BINARY_DIR) + "/papilio " + args + " 2>" + err_file.string();
  CommandResult r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::ostringstream s;
  s << in.rdbuf();
  r.err = s.str();
  std::filesystem::remove(err_file);
  return r;
}

}  // namespace papilio::testing
