#include "cli/app.h"

#include <signal.h>

#include <iostream>

#include <CLI/CLI.hpp>

#include "base/environment_error.h"
#include "base/input_error.h"
#include "base/stop_request.h"
#include "cli/commands.h"
#include "physics/simulation.h"

namespace papilio::cli {
namespace {

// Every command, at every depth (analyze shapes), takes the shared options.
void add_common_options(CLI::App& app, CommonOptions& common) {
  for (CLI::App* command : app.get_subcommands({})) {
    command->add_flag("--quiet", common.quiet,
                      "No progress or notes on stderr (results still go to stdout)");
    add_common_options(*command, common);
  }
}

extern "C" void on_stop_signal(int signal_number) { request_stop(signal_number); }

// SIGINT, SIGTERM and SIGHUP (an ssh session dropping) only ask to stop:
// the work polls and unwinds (base/stop_request.h), removing its temporaries.
void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking read or wait returns EINTR and is seen
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  ::sigaction(SIGHUP, &action, nullptr);
}

}  // namespace

const char* signal_name(int signal_number) {
  switch (signal_number) {
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "SIGINT";
  }
}

int exit_code_for_stop() {
  switch (stop_signal()) {
    case SIGTERM:
      return kExitTerminated;
    case SIGHUP:
      return kExitHangUp;
    default:
      return kExitInterrupted;
  }
}

int run_cli(int argc, char** argv) {
  CLI::App app{"papilio: physically simulated butterfly flight, rendered headlessly"};
  app.set_version_flag("--version", std::string("papilio ") + PAPILIO_VERSION);
  app.require_subcommand(0, 1);
  CommandAction action;
  register_simulate(app, action);
  register_analyze(app, action);
  register_trim(app, action);
  register_render(app, action);
  register_info(app, action);
  register_export(app, action);
  register_plan(app, action);
  register_keys(app, action);
  CommonOptions common;
  add_common_options(app, common);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the parse error
    return code == 0 ? kExitOk : kExitBadInput;
  }
  if (!action) {
    std::cout << app.help();
    return kExitOk;
  }
  install_stop_handlers();
  try {
    return action(common);
  } catch (const Interrupted&) {
    std::cerr << "papilio: interrupted by " << signal_name(stop_signal())
              << "; temporary files removed\n";
    return exit_code_for_stop();
  } catch (const InputError& e) {
    std::cerr << "papilio: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const physics::NonFiniteStateError& e) {
    // The parameters, not the program, drove the run out of range.
    std::cerr << "papilio: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const EnvironmentError& e) {
    std::cerr << "papilio: error: " << e.what() << "\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "papilio: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace papilio::cli
