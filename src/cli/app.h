#pragma once
// The `papilio` command line (DESIGN.md "Command line").

namespace papilio::cli {

// Exit codes: 0 success, 2 bad input, 1 internal failure, 130 interrupted.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;

int run_cli(int argc, char** argv);

}  // namespace papilio::cli
