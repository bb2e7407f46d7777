#pragma once
// Each command registers its options on the app and returns the action to run
// once parsing succeeded.

#include <functional>

#include <CLI/CLI.hpp>

namespace papilio::cli {

using CommandAction = std::function<int()>;

void register_simulate(CLI::App& app, CommandAction& action);
void register_analyze(CLI::App& app, CommandAction& action);
void register_trim(CLI::App& app, CommandAction& action);
void register_render(CLI::App& app, CommandAction& action);
void register_info(CLI::App& app, CommandAction& action);
void register_export(CLI::App& app, CommandAction& action);

}  // namespace papilio::cli
