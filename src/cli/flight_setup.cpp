#include "cli/flight_setup.h"

#include <chrono>

#include "io/controls/control_file.h"

namespace papilio::cli {

PlannedFlight plan_scene_flight(const io::SceneConfig& scene) {
  const auto start = std::chrono::steady_clock::now();
  PlannedFlight p{plan::plan_flight(scene.flight, scene.path.value()), 0.0};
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
