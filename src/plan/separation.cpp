#include "plan/separation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/simulation.h"
#include "plan/body_position.h"

namespace papilio::plan {
namespace {

double box_distance_m(const SampledFlight::Box& a, const SampledFlight::Box& b) {
  const glm::dvec3 gap = glm::max(glm::dvec3(0.0), glm::max(a.lo - b.hi, b.lo - a.hi));
  return glm::length(gap);
}

double point_box_distance_m(const glm::dvec3& p, const SampledFlight::Box& b) {
  return glm::length(p - glm::clamp(p, b.lo, b.hi));
}

constexpr double kHoldS = 0.3;     // a push is held this long either side of its need ...
constexpr double kSmoothS = 0.1;   // ... then smoothed with this σ (3σ = the hold)
constexpr double kFadeInS = 0.15;  // and fades in from the start, where the flight is at rest
constexpr double kVelocityWindowS = 0.1;  // a neighbour's velocity: over one beat, not its sway
constexpr double kSlowM_S = 0.05;         // relative motion below this: push straight away

}  // namespace

glm::dvec3 SampledFlight::at(double t_s) const {
  const double x = std::clamp(t_s / dt_s, 0.0, static_cast<double>(position_m.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(x), position_m.size() - 1);
  if (i + 1 >= position_m.size()) return position_m.back();
  const double f = x - static_cast<double>(i);
  return position_m[i] + (position_m[i + 1] - position_m[i]) * f;
}

SampledFlight sample_flight(const physics::FlightModel& m, const physics::State& start, double dt_s,
                            ContactWatch* watch) {
  const double h = m.params.simulation.time_step_s;
  const std::int64_t stride = std::max<std::int64_t>(1, std::llround(dt_s / h));
  SampledFlight f;
  f.dt_s = static_cast<double>(stride) * h;
  f.position_m.reserve(
      static_cast<std::size_t>(physics::step_count(m.params.simulation) / stride + 1));
  physics::run_flight(
      m,
      [&](std::int64_t i, double t, const physics::State& x) {
        if (watch) watch->observe(t, body_position_m(x));
        if (i % stride == 0) f.position_m.push_back(body_position_m(x));
      },
      start);
  const std::size_t w = SampledFlight::kWindowSamples;
  for (std::size_t a = 0; a < f.position_m.size(); a += w) {
    SampledFlight::Box box{f.position_m[a], f.position_m[a]};
    for (std::size_t k = a; k < std::min(a + w + 1, f.position_m.size()); ++k) {
      box.lo = glm::min(box.lo, f.position_m[k]);
      box.hi = glm::max(box.hi, f.position_m[k]);
    }
    f.windows.push_back(box);
  }
  return f;
}

CloseApproach closest_approach(const SampledFlight& a, const SampledFlight& b, double distance_m) {
  CloseApproach c{0.0, std::numeric_limits<double>::infinity()};
  const std::size_t windows = std::min(a.windows.size(), b.windows.size());
  const std::size_t samples = std::min(a.position_m.size(), b.position_m.size());
  for (std::size_t w = 0; w < windows; ++w) {
    if (box_distance_m(a.windows[w], b.windows[w]) >= distance_m) continue;
    const std::size_t first = w * SampledFlight::kWindowSamples;
    const std::size_t end = std::min(first + SampledFlight::kWindowSamples + 1, samples);
    for (std::size_t k = first; k < end; ++k) {
      const double d = glm::length(a.position_m[k] - b.position_m[k]);
      if (d < distance_m && d < c.distance_m) c = {static_cast<double>(k) * a.dt_s, d};
    }
  }
  return c;
}

double bend_away(ReferencePath& reference, const SampledFlight& flown,
                 const std::vector<const SampledFlight*>& neighbours, double keep_m) {
  const std::size_t n = reference.position_m.size();
  const double dt = reference.dt_s;
  std::vector<glm::dvec3> push(n, glm::dvec3(0.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const glm::dvec3 r = flown.at(t);
    for (const SampledFlight* other : neighbours) {
      const auto w =
          std::min(static_cast<std::size_t>(t / other->dt_s) / SampledFlight::kWindowSamples,
                   other->windows.size() - 1);
      if (point_box_distance_m(r, other->windows[w]) > keep_m) continue;
      const glm::dvec3 q = other->at(t);
      const glm::dvec3 qv =
          (other->at(t + 0.5 * kVelocityWindowS) - other->at(t - 0.5 * kVelocityWindowS)) /
          kVelocityWindowS;
      const glm::dvec3 d = r - q + push[i];
      const glm::dvec3 rel = reference.velocity_m_s[i] - qv;
      // Split d along the relative motion (a) and across it (e): moving across
      // keeps the side the reference passes on.
      glm::dvec3 along(0.0);
      double a = 0;
      if (glm::length(rel) > kSlowM_S) {
        along = glm::normalize(rel);
        a = glm::dot(d, along);
      }
      if (std::abs(a) >= keep_m) continue;
      const glm::dvec3 e = d - a * along;
      const double need = std::sqrt(keep_m * keep_m - a * a);
      const double across = glm::length(e);
      if (across >= need) continue;
      glm::dvec3 dir;
      if (across > 1e-3) {
        dir = e / across;
      } else {  // head on: over it
        dir = glm::dvec3(0, 1, 0) - glm::dot(glm::dvec3(0, 1, 0), along) * along;
        dir = glm::length(dir) > 1e-6 ? glm::normalize(dir) : glm::dvec3(1, 0, 0);
      }
      push[i] += dir * (need - across);
    }
  }
  // Hold each push kHoldS either side (the largest within reach), then smooth.
  const auto hold = static_cast<std::ptrdiff_t>(std::lround(kHoldS / dt));
  std::vector<glm::dvec3> held(n, glm::dvec3(0.0));
  double largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (glm::length(push[i]) == 0.0) continue;
    largest = std::max(largest, glm::length(push[i]));
    const auto lo = static_cast<std::size_t>(
        std::max<std::ptrdiff_t>(0, static_cast<std::ptrdiff_t>(i) - hold));
    const std::size_t hi = std::min(n - 1, i + static_cast<std::size_t>(hold));
    for (std::size_t k = lo; k <= hi; ++k)
      if (glm::length(push[i]) > glm::length(held[k])) held[k] = push[i];
  }
  if (largest == 0.0) return 0.0;
  const double sigma = kSmoothS / dt;
  const auto reach = static_cast<std::ptrdiff_t>(std::ceil(3 * sigma));
  std::vector<double> kernel(static_cast<std::size_t>(2 * reach + 1));
  double sum = 0;
  for (std::ptrdiff_t k = -reach; k <= reach; ++k)
    sum += kernel[static_cast<std::size_t>(k + reach)] =
        std::exp(-0.5 * static_cast<double>(k * k) / (sigma * sigma));
  std::vector<glm::dvec3> offset(n, glm::dvec3(0.0));
  for (std::size_t i = 0; i < n; ++i) {
    glm::dvec3 s(0.0);
    for (std::ptrdiff_t k = -reach; k <= reach; ++k) {
      const auto j = std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(i) + k, 0,
                                                static_cast<std::ptrdiff_t>(n) - 1);
      s += kernel[static_cast<std::size_t>(k + reach)] * held[static_cast<std::size_t>(j)];
    }
    const double t = static_cast<double>(i) * dt;
    const double fade = std::min(1.0, t / kFadeInS);
    offset[i] = s / sum * (fade * fade * (3 - 2 * fade));  // smoothstep: no jolt at rest
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(n - 1, i + 1);
    reference.velocity_m_s[i] += (offset[b] - offset[a]) / (static_cast<double>(b - a) * dt);
  }
  for (std::size_t i = 0; i < n; ++i) reference.position_m[i] += offset[i];
  return largest;
}

}  // namespace papilio::plan
