#include "physics/planar_flight.h"

namespace papilio::physics {

bool is_planar(const FlightModel& m, const State& start) {
  if (start.x_m != 0.0 || start.vx_m_s != 0.0 || start.heading_rad != 0.0) return false;
  for (const ControlTrig& c : m.controls)
    if (c.bank_rad != 0.0) return false;
  return true;
}

}  // namespace papilio::physics
