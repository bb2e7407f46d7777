#pragma once
// Keeping a group apart (docs/flocks.md): no two body centres closer than a
// set distance at any time. A flight is sampled every ~1 ms (a body at 2 m/s
// moves 2 mm between samples); each 0.1 s window keeps the box its samples
// span, so two flights are compared sample by sample only where their boxes
// come near.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "physics/flight.h"
#include "plan/clearance.h"
#include "plan/reference_path.h"

namespace papilio::plan {

struct SampledFlight {
  struct Box {
    glm::dvec3 lo{0.0}, hi{0.0};
  };
  double dt_s = 0;                     // sample k is at t = k dt_s
  std::vector<glm::dvec3> position_m;  // the body centre
  std::vector<Box> windows;            // window w spans samples [w W, (w + 1) W]
  static constexpr std::size_t kWindowSamples = 100;

  // Linear between samples; held before the first and after the last.
  glm::dvec3 at(double t_s) const;
};

// The flight from `start`, sampled every round(dt_s / h) steps (at least one);
// `watch` (when given) sees every step on the way.
SampledFlight sample_flight(const physics::FlightModel& m, const physics::State& start, double dt_s,
                            ContactWatch* watch = nullptr);

struct CloseApproach {
  double t_s = 0;
  double distance_m = 0;  // the closest the two came (at t_s)
};

// The closest approach of a and b if it is under distance_m at some common
// sample (they are sampled alike); distance_m = +inf otherwise.
CloseApproach closest_approach(const SampledFlight& a, const SampledFlight& b, double distance_m);

// Bends `reference` so that `flown` (the flight that followed it) would keep
// at least keep_m from every neighbour: at each time the reference moves by
// what the flight lacks, sideways to the motion relative to a neighbour that
// comes too close (round it, not through it, so the bend keeps one side
// through a crossing; straight over it when they meet head on). The push is
// held 0.3 s either side and smoothed over 0.1 s, so the reference bends
// smoothly and early, and it fades in over the first 0.15 s (every flight
// starts at rest where it is). Measured on the flight, not the reference, a
// second bend of the bent reference closes what the first left. Returns the
// largest push.
double bend_away(ReferencePath& reference, const SampledFlight& flown,
                 const std::vector<const SampledFlight*>& neighbours, double keep_m);

}  // namespace papilio::plan
