#pragma once
// The flight a command shows: the paper's (from the scene's stroke), or a
// control schedule replayed open loop (--controls, MODEL.md §8).

#include <string>

#include <CLI/CLI.hpp>

#include "io/scene/scene_config.h"
#include "physics/flight.h"

namespace papilio::cli {

inline CLI::Option* add_controls_option(CLI::App& command, std::string& controls_file) {
  return command.add_option("--controls", controls_file,
                            "Replay a control schedule (CSV from `papilio plan`, README "
                            "\"Control schedules\")");
}

// controls_file empty: the scene's own flight. Otherwise the schedule, checked
// against the scene's stroke and time step (InputError naming the file).
physics::FlightModel flight_for(const io::SceneConfig& scene, const std::string& controls_file);

}  // namespace papilio::cli
