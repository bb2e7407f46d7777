#pragma once
// The body centre of a flight state as a vector (x, y, z), the planner's unit.

#include <glm/glm.hpp>

#include "physics/flight.h"

namespace papilio::plan {

inline glm::dvec3 body_position_m(const physics::State& x) { return {x.x_m, x.y_m, x.z_m}; }

}  // namespace papilio::plan
