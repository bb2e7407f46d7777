#pragma once
// What the model can fly, from its own equations (MODEL.md §3-5, §8): the
// beat-mean wing force at a forward speed, and from it the largest speed,
// climb rate and bank. The planner shapes its reference with these, and a path
// that asks for more is refused naming the limit.

#include <vector>

#include "physics/flight.h"

namespace papilio::plan {

// Mean over one stroke period of eqs. 8-9 times cos θ (eq. 11), at a constant
// forward speed, with φ_up on the upstroke and φ_down on the downstroke, no bank.
struct MeanWingForce {
  double up_n = 0;
  double forward_n = 0;
};
MeanWingForce mean_wing_force(const physics::FlightModel& m, double forward_speed_m_s,
                              double phi_up_rad, double phi_down_rad);

struct SpeedLimits {
  double max_up_force_n = 0;          // best beat-mean lift that still holds the speed
  double max_bank_rad = 0;            // the bank at which that lift just carries the weight
  double max_lateral_accel_m_s2 = 0;  // g tan(max bank): the tightest level turn
  double max_climb_m_s = 0;           // the climb rate that lift reaches against body drag
  double max_forward_accel_m_s2 = 0;  // best forward force, while carrying the weight
};

// By a 2° grid over φ_up, φ_down in [-60°, 150°] of the beat-mean force.
SpeedLimits limits_at_speed(const physics::FlightModel& m, double forward_speed_m_s);

struct FlightLimits {
  double max_speed_m_s = 0;  // MODEL.md §5's closed form
  double gravity_m_s2 = 0;
  double stroke_period_s = 0;  // 1 / f: what "beat-mean" averages over
  SpeedLimits hover;           // at forward speed 0
  // Limits at forward speed v, interpolated from a table over [0, max speed].
  SpeedLimits at(double forward_speed_m_s) const;
  std::vector<SpeedLimits> table;
  double table_step_m_s = 0;
};
FlightLimits flight_limits(const physics::FlightModel& m);

// What every one of `each` can fly (the least of each limit, the longest
// period): a group flying one path on one clock (plan/group_planner.h).
FlightLimits common_limits(const std::vector<FlightLimits>& each);

}  // namespace papilio::plan
