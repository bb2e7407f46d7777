#pragma once
// The `papilio` command line (DESIGN.md "Command line").

namespace papilio::cli {

// Exit codes (DESIGN.md): 0 success, 2 bad input, 1 a failure of the
// environment or a bug, 128 + the signal when stopped by SIGINT or SIGTERM.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT
inline constexpr int kExitTerminated = 143;   // 128 + SIGTERM
inline constexpr int kExitHangUp = 129;       // 128 + SIGHUP

// 128 + the signal that asked to stop (kExitInterrupted, kExitTerminated or kExitHangUp).
int exit_code_for_stop();

// "SIGINT", "SIGTERM" or "SIGHUP": what stopped the run, for messages.
const char* signal_name(int signal_number);

int run_cli(int argc, char** argv);

}  // namespace papilio::cli
