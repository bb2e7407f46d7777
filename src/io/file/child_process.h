#pragma once
// Other programs papilio drives (Blender for FBX, gnuplot for plots): found
// on $PATH, run with their output into a log, and stopped with papilio: a
// stop request (Ctrl-C, SIGTERM) kills the child and throws Interrupted.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace papilio::io {

// First executable `name` on $PATH.
std::optional<std::filesystem::path> find_program_on_path(const std::string& name);

// Runs argv (args[0] a path) with stdin from /dev/null and stdout and stderr
// into `log`, in a process group of its own, with TMPDIR (and TMP, TEMP) set
// to `temp_dir` when given (a staging folder the caller removes); returns its
// exit status (-1: killed by a signal). Polls for a stop request every 20 ms;
// then it sends the group SIGTERM, after 300 ms SIGKILL, reaps the child and
// throws Interrupted.
int run_program(const std::vector<std::string>& args, const std::filesystem::path& log,
                const std::optional<std::filesystem::path>& temp_dir = std::nullopt);

// The last `lines` lines of a file's text (a log), for error messages.
std::string log_tail(const std::filesystem::path& log, std::size_t lines);

}  // namespace papilio::io
