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
// into `log`; returns its exit status (-1: killed by a signal). Polls for a
// stop request every 20 ms and then kills the child (SIGKILL: it holds no
// file of ours that the caller's staging folder does not remove).
int run_program(const std::vector<std::string>& args, const std::filesystem::path& log);

// The last `lines` lines of a file's text (a log), for error messages.
std::string log_tail(const std::filesystem::path& log, std::size_t lines);

}  // namespace papilio::io
