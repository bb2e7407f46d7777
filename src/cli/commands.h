#pragma once
// Each command registers its options on the app and returns the action to run
// once parsing succeeded. Options every command shares (--quiet) are added by
// run_cli to every command, so none can miss them, and reach the action here.

#include <functional>

#include <CLI/CLI.hpp>

namespace papilio::cli {

struct CommonOptions {
  bool quiet = false;  // no progress or notes on stderr; results still go to stdout
};

using CommandAction = std::function<int(const CommonOptions&)>;

void register_simulate(CLI::App& app, CommandAction& action);
void register_analyze(CLI::App& app, CommandAction& action);
void register_trim(CLI::App& app, CommandAction& action);
void register_render(CLI::App& app, CommandAction& action);
void register_info(CLI::App& app, CommandAction& action);
void register_export(CLI::App& app, CommandAction& action);
void register_plan(CLI::App& app, CommandAction& action);
void register_keys(CLI::App& app, CommandAction& action);

}  // namespace papilio::cli
