#pragma once
// Automatic control search (the paper's §6 future work, MODEL.md §8): find the
// upstroke tilt φ_up, φ_down held, that gives level flight, i.e. zero mean
// climb rate over the second half of the run.

#include <optional>
#include <string>

#include "physics/flight.h"
#include "physics/params.h"

namespace papilio::physics {

struct TrimOptions {
  double phi_min_deg = 0.0;
  double phi_max_deg = 45.0;
  double scan_step_deg = 1.0;   // coarse scan that brackets the root
  double tolerance_deg = 1e-4;  // width of the final bracket
  // Scan with runs at a 10x coarser step where one is allowed (coarser_step),
  // confirming the bracket with runs at the scene's own: the same bracket,
  // and so the same result, at a fraction of the runs. false: every run fine.
  bool coarse_scan = true;
};

struct TrimResult {
  bool found = false;
  double phi_up_deg = 0;
  double residual_climb_rate_m_s = 0;  // mean climb rate at phi_up_deg
  double mean_forward_speed_m_s = 0;
  int simulations = 0;
  std::string message;  // why no trim exists, when found is false
};

// Mean climb rate over the second half of the run for a given φ_up.
double level_flight_residual_m_s(const FlightParams& p, double phi_up_deg);

TrimResult trim_phi_up(const FlightParams& p, const TrimOptions& options = {});

// `p` with a 10x coarser time step, where that step still divides the run
// into whole steps and keeps 100 a beat; none otherwise. For searches whose
// runs only need a sign or a slope, not the flight itself.
std::optional<FlightParams> coarser_step(const FlightParams& p);

// One secant step (0.25° apart) on the mean climb rate of `p` flown from
// `start`, from guess_deg, clamped to the key's ±90°: a trim's φ_up where
// its own run from the origin along +z does not tell the whole story
// (moving air differs from place to place, a stroke phase shifts the first
// beats' impulse). Two runs.
double secant_phi_up_deg(const FlightParams& p, const State& start, double guess_deg);

}  // namespace papilio::physics
