#include "cli/flight_setup.h"

#include <chrono>
#include <filesystem>

#include "io/controls/control_file.h"
#include "io/guide/guide_file.h"

namespace papilio::cli {

PlannedFlight plan_scene_flight(const io::SceneConfig& scene) {
  PlannedFlight p;
  p.path = scene.path.value();
  if (!scene.path_guide_file.empty()) {
    std::filesystem::path file = scene.path_guide_file;
    if (file.is_relative() && !scene.source_dir.empty()) file = scene.source_dir / file;
    p.path.guide = io::read_guide(file, scene.path_guide_node);
    p.path.source = file.string();
    if (!scene.path_guide_node.empty()) p.path.source += " node '" + scene.path_guide_node + "'";
  }
  const auto start = std::chrono::steady_clock::now();
  p.plan = plan::plan_flight(scene.flight, p.path);
  p.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return p;
}

physics::FlightModel flight_for(const io::SceneConfig& scene, const std::string& controls_file) {
  if (controls_file.empty() && scene.path)
    return physics::make_flight_model(scene.flight, plan_scene_flight(scene).plan.schedule);
  if (controls_file.empty()) return physics::make_flight_model(scene.flight);
  const physics::ControlSchedule schedule =
      io::read_control_schedule(controls_file, scene.flight.stroke, scene.flight.simulation);
  return physics::make_flight_model(scene.flight, schedule);
}

}  // namespace papilio::cli
