#include "plan/guide_reference.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/input_error.h"
#include "physics/params.h"
#include "plan/number_text.h"
#include "plan/smooth_curve.h"

namespace papilio::plan {
namespace {

constexpr double kSettleS = 1.3;
constexpr double kMinKeySpacingS = 1e-6;  // past the last key: the planner's settling, and margin

void check_keys(const PathSpec& path, const glm::dvec3& start) {
  const std::vector<GuideKey>& g = path.guide;
  if (g.size() < 2)
    throw InputError(path.source + ": a guide needs at least two keys, it has " +
                     std::to_string(g.size()));
  if (g.size() > kMaxGuideKeys)
    throw InputError(path.source + ": " + std::to_string(g.size()) + " keys; at most " +
                     std::to_string(kMaxGuideKeys));
  if (g.front().t_s < 0 || g.back().t_s > kMaxPathDurationS)
    throw InputError(path.source + ": its keys run from t = " + number(g.front().t_s) + " to " +
                     number(g.back().t_s) + " s; a guide lies within [0, " +
                     number(kMaxPathDurationS) + "] s");
  // At least 1 µs apart: the spline divides by the spacing.
  for (std::size_t k = 1; k < g.size(); ++k)
    if (!(g[k].t_s >= g[k - 1].t_s + kMinKeySpacingS))
      throw InputError(path.source + ": key " + std::to_string(k + 1) +
                       " (t = " + number(g[k].t_s) + " s) is not after key " + std::to_string(k) +
                       " (t = " + number(g[k - 1].t_s) +
                       " s); times must increase, by at least 1 µs");
  if (glm::length(g.front().position_m - start) > 0.01)
    throw InputError(path.source + ": the guide starts at " + vector_text(g.front().position_m) +
                     " but the flight starts at " + vector_text(start) +
                     "; move the guide's first key there (within 1 cm)");
}

// Speed, climb and turn of the beat-averaged guide against the model's limits.
void check_limits(const PathSpec& path, const ReferencePath& r, const FlightLimits& limits,
                  double last_key_s) {
  for (std::size_t i = 1; i + 1 < r.velocity_m_s.size(); ++i) {
    const double t = static_cast<double>(i) * r.dt_s;
    if (t > last_key_s) break;
    const glm::dvec3 v = r.velocity_m_s[i];
    const std::string at =
        path.source + ": at t = " + number(t) + " s the guide (averaged over a wing beat) ";
    const double speed = glm::length(v);
    if (speed > limits.max_speed_m_s)
      throw InputError(at + "moves at " + number(speed) +
                       " m/s, above the model's largest forward speed, " +
                       number(limits.max_speed_m_s) + " m/s (MODEL.md §5)");
    if (v.y > limits.hover.max_climb_m_s)
      throw InputError(at + "climbs at " + number(v.y) +
                       " m/s, above the model's largest climb rate, " +
                       number(limits.hover.max_climb_m_s) + " m/s (best lift against body drag)");
    const glm::dvec3 a = (r.velocity_m_s[i + 1] - r.velocity_m_s[i - 1]) / (2 * r.dt_s);
    const glm::dvec3 horizontal(v.x, 0, v.z);
    const double h = glm::length(horizontal);
    if (h < 1e-6) continue;
    const glm::dvec3 along = horizontal / h;
    const glm::dvec3 side = glm::dvec3(a.x, 0, a.z) - glm::dot(a, along) * along;
    const SpeedLimits l = limits.at(h);
    if (glm::length(side) > l.max_lateral_accel_m_s2)
      throw InputError(at + "turns at " + number(glm::length(side)) + " m/s² at " + number(h) +
                       " m/s; the model's tightest level turn there gives " +
                       number(l.max_lateral_accel_m_s2) + " m/s² (largest bank " +
                       number(physics::rad_to_deg(l.max_bank_rad)) + "°, tan β = a / g)");
  }
}

}  // namespace

ReferencePath build_guide_reference(const PathSpec& path, const glm::dvec3& start,
                                    const FlightLimits& limits) {
  check_keys(path, start);
  const std::vector<GuideKey>& g = path.guide;
  std::vector<double> times;
  std::vector<glm::dvec3> points;
  for (const GuideKey& k : g) {
    times.push_back(k.t_s);
    points.push_back(k.position_m);
  }
  const CubicSpline spline(times, points);
  ReferencePath r;
  const double last = g.back().t_s;
  // Past the last key the guide goes on at its last beat's mean velocity.
  const double period = limits.stroke_period_s;
  const glm::dvec3 end_velocity =
      (spline.at(last) - spline.at(last - period)) / std::min(period, last - times.front());
  auto raw = [&](double t) {
    return t <= last ? spline.at(t) : spline.at(last) + end_velocity * (t - last);
  };
  const auto samples = static_cast<std::size_t>(std::ceil((last + kSettleS) / r.dt_s)) + 1;
  // The beat average, by the trapezoid rule over one period centred on t.
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * period / r.dt_s)));
  std::vector<glm::dvec3> sampled(samples + 2 * static_cast<std::size_t>(half));
  for (std::size_t i = 0; i < sampled.size(); ++i)
    sampled[i] = raw(std::max(0.0, (static_cast<double>(i) - half) * r.dt_s));
  for (std::size_t i = 0; i < samples; ++i) {
    glm::dvec3 sum = 0.5 * (sampled[i] + sampled[i + 2 * static_cast<std::size_t>(half)]);
    for (int j = 1; j < 2 * half; ++j) sum += sampled[i + static_cast<std::size_t>(j)];
    r.position_m.push_back(sum / static_cast<double>(2 * half));
  }
  r.velocity_m_s.assign(samples, glm::dvec3(0.0));
  for (std::size_t i = 1; i + 1 < samples; ++i)
    r.velocity_m_s[i] = (r.position_m[i + 1] - r.position_m[i - 1]) / (2 * r.dt_s);
  r.velocity_m_s.back() = r.velocity_m_s[samples - 2];
  const auto last_index = static_cast<std::size_t>(std::lround(last / r.dt_s));
  r.curve_m.assign(r.position_m.begin(),
                   r.position_m.begin() + static_cast<std::ptrdiff_t>(last_index + 1));
  r.end_s = last;
  check_limits(path, r, limits, last);
  return r;
}

}  // namespace papilio::plan
