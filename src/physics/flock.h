#pragma once
// Group flight (MODEL.md §8, docs/flocks.md): `count` butterflies made from
// the scene's one with seeded variation, the way DCC users randomize an
// instanced flock so it does not flap in sync. Each is still the paper's
// equations with its own parameters: a geometric size (wing length and width
// × s, body area × s², mass × s³), its own stroke frequency and phase, a
// start scattered about the scene's, and its own φ_up for level flight.

#include <cstdint>
#include <limits>
#include <vector>

#include "base/progress_callback.h"

#include "physics/params.h"
#include "physics/simulation.h"

namespace papilio::physics {

inline constexpr int kMaxFlockCount = 10000;

struct FlockParams {
  int count = 0;
  std::uint64_t seed = 1;
  double size_min = 0.9, size_max = 1.1;  // geometric scale of the scene's butterfly
  // Unset (NaN): the scene's frequency ± 5 %.
  double frequency_min_hz = std::numeric_limits<double>::quiet_NaN();
  double frequency_max_hz = std::numeric_limits<double>::quiet_NaN();
  double phase_min = 0.0, phase_max = 1.0;                         // of a stroke period
  double scatter_x_m = 1.0, scatter_y_m = 0.3, scatter_z_m = 1.0;  // start within ± these
  // > 0: starts at least this far apart, and the planner keeps every flight
  // that far apart on a [path] (plan/group_planner.h). Also the instances'.
  double separation_m = 0;
};

struct FlockMember {
  FlightParams params;  // scaled, its frequency and phase, φ_up once trimmed
  double size = 1;
  State start;  // at rest, scattered about the origin
};

// Member k draws from its own stream of the seed, so it is the same butterfly
// whatever the count. φ_up is the base's until trim_flock sets it. With a
// separation, a start closer than it to an earlier member's is drawn again
// from the member's stream (InputError naming flock.scatter_m when 1000 draws
// find no room).
std::vector<FlockMember> make_flock(const FlightParams& base, const FlockParams& flock);

// The butterflies at the nodes of a 3 x 3 grid over the flock's size and
// frequency ranges (one node along a range that is a point), phase 0: the
// trims' grid, and what a flock on one path is timed by (clip/cast.h).
std::vector<FlightParams> flock_grid_params(const FlightParams& base, const FlockParams& flock);

// The frequency range the flock draws from: its own, or the base's ± 5 %.
std::pair<double, double> flock_frequency_range_hz(const FlightParams& base,
                                                   const FlockParams& flock);

// Each member's φ_up for level flight (MODEL.md §7's "level": the mean climb
// over the run's second half is 0): trimmed exactly at the nodes of a grid
// over the flock's size and frequency ranges (phase 0); from the grid's
// bilinear value one secant step on the member's own run, at a 10x coarser
// time step, takes in its phase. `threads` 0: one per core.
struct FlockTrim {
  int grid_sizes = 0, grid_frequencies = 0;
  int simulations = 0;
};
// InputError (naming flock.size_range and flock.frequency_range_hz) when a
// corner of the ranges has no level flight.
// `progress` hears of each member trimmed.
FlockTrim trim_flock(std::vector<FlockMember>& members, const FlockParams& flock,
                     unsigned threads = 0, const ProgressCallback& progress = {});

// Every member's run, member k's summary at k. Each run depends only on its
// member, so the result is the same for any thread count. `also[k]` (when
// there is one and it is set) rides along member k's run.
std::vector<FlightSummary> summarize_flock(const std::vector<FlockMember>& members,
                                           unsigned threads = 0,
                                           const std::vector<StateObserver>& also = {});

}  // namespace papilio::physics
