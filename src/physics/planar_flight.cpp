#include "physics/planar_flight.h"

namespace papilio::physics {

bool is_planar(const FlightModel& m, const State& start) {
  if (start.vx_m_s != 0.0 || start.heading_rad != 0.0) return false;
  if (m.moving_air) return false;  // wind may push it out of the plane; flight.h handles it
  for (const ControlTrig& c : m.controls)
    if (c.bank_rad != 0.0) return false;
  return true;
}

}  // namespace papilio::physics
