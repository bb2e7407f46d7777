#include "physics/flight.h"

#include <cmath>
#include <stdexcept>

namespace papilio::physics {

ControlTrig control_trig(double phi_rad, double bank_rad) {
  return {phi_rad,  std::sin(phi_rad),  std::cos(phi_rad),
          bank_rad, std::sin(bank_rad), std::cos(bank_rad)};
}

namespace {

FlightModel model_without_controls(const FlightParams& p) {
  FlightModel m;
  m.params = p;
  const auto& b = p.butterfly;
  m.moments = span_moments(chord_function(b), b.wing_length_m);
  m.wing_coefficient_kg_m = tilted_wing_coefficient_kg_m(p.air, m.moments, b.wing_length_m);
  m.inverse_mass_per_kg = 1.0 / b.mass_kg;
  m.body_coefficient_kg_m = 0.5 * p.air.density_kg_m3 * p.air.drag_coefficient * b.body_area_m2;
  m.moving_air = !p.air.wind.still();
  return m;
}

}  // namespace

FlightModel make_flight_model(const FlightParams& p) {
  FlightModel m = model_without_controls(p);
  m.controls = {control_trig(p.stroke.phi_up_rad, 0.0), control_trig(p.stroke.phi_down_rad, 0.0)};
  return m;
}

FlightModel make_flight_model(const FlightParams& p, const ControlSchedule& schedule) {
  FlightModel m = model_without_controls(p);
  m.params.simulation.duration_s = schedule.end_s;
  m.scheduled = true;
  m.controls.reserve(schedule.half_strokes.size());
  for (const HalfStrokeControl& c : schedule.half_strokes)
    m.controls.push_back(control_trig(deg_to_rad(c.phi_deg), deg_to_rad(c.bank_deg)));
  if (m.controls.empty()) m.controls.push_back(control_trig(0.0, 0.0));
  return m;
}

}  // namespace papilio::physics
