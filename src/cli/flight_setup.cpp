#include "cli/flight_setup.h"

#include "io/controls/control_file.h"

namespace papilio::cli {

physics::FlightModel flight_for(const io::SceneConfig& scene, const std::string& controls_file) {
  if (controls_file.empty()) return physics::make_flight_model(scene.flight);
  const physics::ControlSchedule schedule = io::read_control_schedule(
      controls_file, scene.flight.stroke, scene.flight.simulation);
  return physics::make_flight_model(scene.flight, schedule);
}

}  // namespace papilio::cli
