#pragma once
// Whether the model can fly its reference path through the scene's air
// (MODEL.md §8 "Wind"): along the path the air-relative velocity it must
// hold is the path's own minus the wind where the reference is then. Its
// horizontal part must stay within the model's largest forward speed, its
// climb within the climb rate the model reaches at that airspeed.

#include "physics/wind.h"
#include "plan/flight_limits.h"
#include "plan/reference_path.h"

namespace papilio::plan {

// InputError naming the time, the place, the wind there and the limit it
// breaks, with what to change; nothing in still air.
void check_wind_against_reference(const physics::WindField& wind, const ReferencePath& reference,
                                  const FlightLimits& limits, const std::string& source);

}  // namespace papilio::plan
