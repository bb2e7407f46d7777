#pragma once
// The stroke's kinematics (θ, ω, cos θ: MODEL.md §6's cosine stroke) at the
// start and the middle of every RK4 step of a run. They depend on the stroke
// and the step, never on the controls, so a search that flies one butterfly
// again and again with other controls (a trim, PLANNING-NOTES.md's "cost of
// the model") computes their sines and cosines once: read back, they are the
// same doubles, and the flight is the same to the bit.

#include <cstdint>
#include <memory>
#include <vector>

#include "physics/params.h"

namespace papilio::physics {

struct StrokePoint {
  double theta_rad = 0, omega_rad_s = 0, cos_theta = 1;
};

struct StrokeTable {
  StrokeParams stroke;               // what it was made for: a model with another stroke
  double time_step_s = 0;            // or step does not use it
  std::vector<StrokePoint> at_step;  // t = i h, i in [0, steps]
  std::vector<StrokePoint> at_mid;   // t = i h + h / 2, i in [0, steps)
};

// Runs longer than this get no table (null): 48 bytes a step, 96 MB here,
// against 11.5 MB for the paper's 20 s; a search of a longer run computes
// its stroke as it goes, in constant memory.
inline constexpr std::int64_t kMaxStrokeTableSteps = 2'000'000;

// For p's stroke, step and duration; null past kMaxStrokeTableSteps.
std::shared_ptr<const StrokeTable> make_stroke_table(const FlightParams& p);

// Whether `table` holds p's stroke at p's step for `steps` steps.
bool stroke_table_fits(const StrokeTable& table, const FlightParams& p, std::int64_t steps);

}  // namespace papilio::physics
