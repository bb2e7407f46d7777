#include "physics/flight.h"

#include <cmath>

namespace papilio::physics {

FlightModel make_flight_model(const FlightParams& p) {
  FlightModel m;
  m.params = p;
  const auto& b = p.butterfly;
  m.moments = span_moments(chord_function(b.wing_shape, b.wing_length_m, b.wing_width_m),
                           b.wing_length_m);
  m.wing_coefficient_kg_m = tilted_wing_coefficient_kg_m(p.air, m.moments, b.wing_length_m);
  m.body_coefficient_kg_m = 0.5 * p.air.density_kg_m3 * p.air.drag_coefficient * b.body_area_m2;
  m.sin_phi_up = std::sin(p.stroke.phi_up_rad);
  m.cos_phi_up = std::cos(p.stroke.phi_up_rad);
  m.sin_phi_down = std::sin(p.stroke.phi_down_rad);
  m.cos_phi_down = std::cos(p.stroke.phi_down_rad);
  return m;
}

}  // namespace papilio::physics
