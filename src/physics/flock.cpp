#include "physics/flock.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "base/input_error.h"
#include "base/number_text.h"
#include "physics/parallel_for.h"
#include "physics/seeded_random.h"
#include "physics/trim.h"

namespace papilio::physics {
namespace {

// Member k's own stream: the seed and k mixed through splitmix once, so
// neighbouring seeds and members do not share draws.
SeededRandom member_stream(std::uint64_t seed, std::size_t k) {
  SeededRandom mix(seed ^ (0xD1B54A32D192ED03ull * (static_cast<std::uint64_t>(k) + 1)));
  return SeededRandom(mix.next());
}

FlightParams scaled(const FlightParams& base, double size, double frequency_hz) {
  FlightParams p = base;
  ButterflyParams& b = p.butterfly;
  b.wing_length_m *= size;
  b.wing_width_m *= size;
  b.body_area_m2 *= size * size;
  b.mass_kg *= size * size * size;
  b.planform.span_m *= size;
  for (double& c : b.planform.chord_m) c *= size;
  p.stroke.frequency_hz = frequency_hz;
  return p;
}

// The grid's nodes over [lo, hi]: one when the range is a point, else three.
std::vector<double> nodes(double lo, double hi) {
  if (!(hi > lo)) return {lo};
  return {lo, 0.5 * (lo + hi), hi};
}

// Linear weights of x between the nodes: the cell's index and fraction.
std::pair<std::size_t, double> cell_of(const std::vector<double>& n, double x) {
  if (n.size() == 1) return {0, 0.0};
  std::size_t i = x < n[1] ? 0 : 1;
  const double f = std::clamp((x - n[i]) / (n[i + 1] - n[i]), 0.0, 1.0);
  return {i, f};
}

}  // namespace

std::vector<FlightParams> flock_grid_params(const FlightParams& base, const FlockParams& f) {
  const auto [f_lo, f_hi] = flock_frequency_range_hz(base, f);
  std::vector<FlightParams> grid;
  for (double size : nodes(f.size_min, f.size_max))
    for (double frequency : nodes(f_lo, f_hi)) {
      grid.push_back(scaled(base, size, frequency));
      grid.back().stroke.phase_rad = 0.0;
    }
  return grid;
}

std::pair<double, double> flock_frequency_range_hz(const FlightParams& base, const FlockParams& f) {
  if (std::isnan(f.frequency_min_hz) || std::isnan(f.frequency_max_hz))
    return {0.95 * base.stroke.frequency_hz, 1.05 * base.stroke.frequency_hz};
  return {f.frequency_min_hz, f.frequency_max_hz};
}

namespace {
constexpr int kStartDraws = 1000;
// Starts keep this much more than the separation: from rest, two members
// beating out of phase sway up to a few centimetres towards each other in
// their first beats, before a planner could steer either.
constexpr double kStartSwayM = 0.1;

bool clear_of(const std::vector<FlockMember>& placed, const State& start, double separation_m) {
  for (const FlockMember& o : placed) {
    const double dx = o.start.x_m - start.x_m, dy = o.start.y_m - start.y_m,
                 dz = o.start.z_m - start.z_m;
    if (dx * dx + dy * dy + dz * dz < separation_m * separation_m) return false;
  }
  return true;
}
}  // namespace

std::vector<FlockMember> make_flock(const FlightParams& base, const FlockParams& f) {
  const auto [f_lo, f_hi] = flock_frequency_range_hz(base, f);
  std::vector<FlockMember> members;
  members.reserve(static_cast<std::size_t>(std::max(0, f.count)));
  for (int k = 0; k < f.count; ++k) {
    SeededRandom r = member_stream(f.seed, static_cast<std::size_t>(k));
    FlockMember m;
    m.size = r.uniform(f.size_min, f.size_max);
    m.params = scaled(base, m.size, r.uniform(f_lo, f_hi));
    m.params.stroke.phase_rad = 2.0 * std::numbers::pi * r.uniform(f.phase_min, f.phase_max);
    bool placed = false;
    for (int draw = 0; draw < kStartDraws && !placed; ++draw) {
      m.start.x_m = r.uniform(-f.scatter_x_m, f.scatter_x_m);
      m.start.y_m = r.uniform(-f.scatter_y_m, f.scatter_y_m);
      m.start.z_m = r.uniform(-f.scatter_z_m, f.scatter_z_m);
      placed = f.separation_m <= 0 || clear_of(members, m.start, f.separation_m + kStartSwayM);
    }
    if (!placed)
      throw InputError("flock.count = " + std::to_string(f.count) + ": no room for member " +
                       std::to_string(k) +
                       " at flock.separation_m = " + message_number(f.separation_m) +
                       " m (+ 10 cm for the first beats' sway) from the others inside "
                       "flock.scatter_m; widen the scatter or lower "
                       "the count or the separation");
    members.push_back(m);
  }
  return members;
}

FlockTrim trim_flock(std::vector<FlockMember>& members, const FlockParams& f, unsigned threads,
                     const ProgressCallback& progress) {
  FlockTrim result;
  if (members.empty()) return result;
  const std::vector<double> sizes = nodes(f.size_min, f.size_max);
  // The members' own frequencies came from this range (make_flock).
  const auto [f_lo, f_hi] = [&] {
    double lo = 1e300, hi = -1e300;
    for (const FlockMember& m : members) {
      lo = std::min(lo, m.params.stroke.frequency_hz);
      hi = std::max(hi, m.params.stroke.frequency_hz);
    }
    return std::pair{lo, hi};
  }();
  const std::vector<double> freqs = nodes(f_lo, f_hi);
  result.grid_sizes = static_cast<int>(sizes.size());
  result.grid_frequencies = static_cast<int>(freqs.size());
  // The grid's trims, in parallel: each node is its own butterfly, phase 0.
  std::vector<TrimResult> trims(sizes.size() * freqs.size());
  FlightParams base = members.front().params;
  const double base_size = members.front().size;
  parallel_for(trims.size(), threads, [&](std::size_t i) {
    FlightParams p = scaled(base, sizes[i / freqs.size()] / base_size, freqs[i % freqs.size()]);
    p.stroke.phase_rad = 0.0;
    trims[i] = trim_phi_up(p);
    if (!trims[i].found)
      throw InputError("flock.size_range and flock.frequency_range_hz: a butterfly of size " +
                       message_number(sizes[i / freqs.size()]) + " at " +
                       message_number(freqs[i % freqs.size()]) + " Hz has no level flight (" +
                       trims[i].message + "); narrow the ranges");
  });
  for (const TrimResult& t : trims) result.simulations += t.simulations;
  auto phi_at = [&](std::size_t s, std::size_t q) {
    return trims[s * freqs.size() + q].phi_up_deg;
  };
  std::atomic<std::int64_t> trimmed{0};
  // Then each member's own: its stroke phase matters (eq. 7 leaves out the
  // vertical speed, so only the body's small drag damps a climb, and the
  // first beats' impulse carries on), so from the grid's bilinear guess one
  // secant step on the member's own climb rate, at a 10x coarser step.
  parallel_for(members.size(), threads, [&](std::size_t k) {
    FlockMember& m = members[k];
    const auto [s, fs] = cell_of(sizes, m.size);
    const auto [q, fq] = cell_of(freqs, m.params.stroke.frequency_hz);
    const std::size_t s1 = std::min(s + 1, sizes.size() - 1),
                      q1 = std::min(q + 1, freqs.size() - 1);
    const double guess = (1 - fs) * ((1 - fq) * phi_at(s, q) + fq * phi_at(s, q1)) +
                         fs * ((1 - fq) * phi_at(s1, q) + fq * phi_at(s1, q1));
    const FlightParams coarse = coarser_step(m.params).value_or(m.params);
    // From the member's own start: turbulence differs from place to place.
    m.params.stroke.phi_up_rad = deg_to_rad(secant_phi_up_deg(coarse, m.start, guess));
    if (progress) progress(++trimmed, static_cast<std::int64_t>(members.size()));
  });
  result.simulations += 2 * static_cast<int>(members.size());
  return result;
}

std::vector<FlightSummary> summarize_flock(const std::vector<FlockMember>& members,
                                           unsigned threads,
                                           const std::vector<StateObserver>& also) {
  std::vector<FlightSummary> out(members.size());
  parallel_for(members.size(), threads, [&](std::size_t k) {
    const FlockMember& m = members[k];
    out[k] = summarize_flight(make_flight_model(m.params), m.start,
                              k < also.size() ? also[k] : StateObserver{});
  });
  return out;
}

}  // namespace papilio::physics
