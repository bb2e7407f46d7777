#include "plan/reference_path.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "physics/params.h"
#include "plan/guide_reference.h"
#include "plan/number_text.h"
#include "plan/smooth_curve.h"

namespace papilio::plan {
namespace {

// The reference uses this share of each limit, so the tracker has force to spare
// for correcting its errors.
constexpr double kLimitMargin = 0.6;
constexpr int kSamplesPerLeg = 100;
// The planner sets controls once per beat (0.1 s at 10 Hz); a reference whose speed
// changes by more than about 0.2 m/s per beat outruns it. The model itself could
// brake far harder (tens of m/s² at hover tilt).
constexpr double kMaxTrackedAccelM_S2 = 2.0;
// Likewise for turns: the planner banks by the coordinated-turn relation, and
// past about 30° of bank the lift it loses asks for a very different tilt from one
// beat to the next. The model could bank to 70° and more at cruise speed.
constexpr double kMaxTrackedBankRad = physics::deg_to_rad(30.0);

std::string waypoint_name(const PathSpec& path, std::size_t k) {
  const glm::dvec3& p = path.waypoints[k].position_m;
  std::ostringstream s;
  const int number = user_waypoint_number(path.waypoints, k);
  if (path.waypoints[k].routed)
    s << path.source << " the route round the set after "
      << (number == 0 ? std::string("the start") : "waypoint " + std::to_string(number)) << " (at ["
      << p.x << ", " << p.y << ", " << p.z << "])";
  else
    s << path.source << " waypoint " << number << " (position_m = [" << p.x << ", " << p.y << ", "
      << p.z << "])";
  return s.str();
}

struct Curve {
  std::vector<glm::dvec3> point;
  std::vector<double> s;              // arc length
  std::vector<double> curvature;      // 1/m
  std::vector<double> slope;          // dy/ds
  std::vector<std::size_t> waypoint;  // index into point of each waypoint
};

Curve sample_curve(const std::vector<glm::dvec3>& pts) {
  Curve c;
  c.point = sample_smooth_curve(pts, kSamplesPerLeg);
  for (std::size_t i = 1; i < pts.size(); ++i)
    c.waypoint.push_back(i * static_cast<std::size_t>(kSamplesPerLeg));
  c.s.assign(c.point.size(), 0.0);
  for (std::size_t j = 1; j < c.point.size(); ++j)
    c.s[j] = c.s[j - 1] + glm::length(c.point[j] - c.point[j - 1]);
  c.curvature.assign(c.point.size(), 0.0);
  c.slope.assign(c.point.size(), 0.0);
  for (std::size_t j = 1; j + 1 < c.point.size(); ++j) {
    const glm::dvec3 a = c.point[j] - c.point[j - 1], b = c.point[j + 1] - c.point[j];
    const double la = glm::length(a), lb = glm::length(b);
    const double cosine = std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0);
    c.curvature[j] = std::acos(cosine) / (0.5 * (la + lb));
    c.slope[j] = (c.point[j + 1].y - c.point[j - 1].y) / (la + lb);
  }
  if (c.point.size() > 1) {
    c.slope.front() = c.slope[1];
    c.slope.back() = c.slope[c.point.size() - 2];
  }
  return c;
}

// The speed cap of curve point j on its leg (cruise speed, turn and climb
// limits), before the acceleration passes.
double speed_cap(const Curve& c, std::size_t j, double leg_speed, const FlightLimits& limits) {
  double cap = leg_speed;
  const double lateral = std::min(kLimitMargin * limits.at(cap).max_lateral_accel_m_s2,
                                  limits.gravity_m_s2 * std::tan(kMaxTrackedBankRad));
  if (c.curvature[j] > 1e-9) cap = std::min(cap, std::sqrt(lateral / c.curvature[j]));
  const double climb = kLimitMargin * limits.hover.max_climb_m_s;
  if (std::abs(c.slope[j]) > 1e-9) cap = std::min(cap, climb / std::abs(c.slope[j]));
  return cap;
}

// A waypoint's own cap: zero for a hover, its speed_m_s.
double waypoint_cap(const Waypoint& w, double cap) {
  if (w.hover_s > 0) cap = 0;
  if (w.speed_m_s) cap = std::min(cap, *w.speed_m_s);
  return cap;
}

double tracked_accel(const FlightLimits& limits) {
  return std::min(kLimitMargin * limits.hover.max_forward_accel_m_s2, kMaxTrackedAccelM_S2);
}

// v² grows by at most 2 a Δs, forward over [from, to] and backward over [from, to].
void accelerate(std::vector<double>& v, const Curve& c, std::size_t from, std::size_t to,
                double accel) {
  for (std::size_t j = from + 1; j <= to; ++j)
    v[j] = std::min(v[j], std::sqrt(v[j - 1] * v[j - 1] + 2 * accel * (c.s[j] - c.s[j - 1])));
}
void brake(std::vector<double>& v, const Curve& c, std::size_t from, std::size_t to, double accel) {
  for (std::size_t j = to; j-- > from;)
    v[j] = std::min(v[j], std::sqrt(v[j + 1] * v[j + 1] + 2 * accel * (c.s[j + 1] - c.s[j])));
}

// Every point's cap for given leg cruise speeds (the flight starts at rest).
std::vector<double> speed_caps(const PathSpec& path, const Curve& c,
                               const std::vector<double>& leg_speed, const FlightLimits& limits) {
  const std::size_t n = c.point.size();
  std::vector<double> v(n, 0.0);
  std::size_t leg = 0;
  for (std::size_t j = 1; j < n; ++j) {
    while (leg + 1 < c.waypoint.size() && j > c.waypoint[leg]) ++leg;
    v[j] = speed_cap(c, j, leg_speed[leg], limits);
  }
  for (std::size_t k = 0; k < path.waypoints.size(); ++k)
    v[c.waypoint[k]] = waypoint_cap(path.waypoints[k], v[c.waypoint[k]]);
  v[0] = 0;
  return v;
}

// Time at each curve point for given leg cruise speeds: caps, then the
// acceleration passes, then hovers held.
struct Timing {
  std::vector<double> t;  // when the reference is at point j (before its hover)
  std::vector<double> v;
};

Timing time_curve(const PathSpec& path, const Curve& c, const std::vector<double>& leg_speed,
                  const FlightLimits& limits) {
  const std::size_t n = c.point.size();
  std::vector<double> v = speed_caps(path, c, leg_speed, limits);
  accelerate(v, c, 0, n - 1, tracked_accel(limits));
  brake(v, c, 0, n - 1, tracked_accel(limits));
  Timing timing{std::vector<double>(n, 0.0), v};
  std::size_t next_waypoint = 0;
  for (std::size_t j = 1; j < n; ++j) {
    const double ds = c.s[j] - c.s[j - 1];
    timing.t[j] = timing.t[j - 1] + 2 * ds / std::max(v[j - 1] + v[j], 1e-6);
    // A hover waypoint's hold comes before the next point's time.
    while (next_waypoint < c.waypoint.size() && c.waypoint[next_waypoint] < j) {
      timing.t[j] += path.waypoints[next_waypoint].hover_s;
      ++next_waypoint;
    }
  }
  return timing;
}

void check_speeds(const PathSpec& path, const Curve& c, const FlightLimits& limits,
                  double gravity) {
  for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
    const Waypoint& w = path.waypoints[k];
    if (!w.speed_m_s) continue;
    const double v = *w.speed_m_s;
    if (v > limits.max_speed_m_s)
      throw InputError(waypoint_name(path, k) + ": speed_m_s = " + number(v) +
                       " is above the model's largest forward speed, " +
                       number(limits.max_speed_m_s) +
                       " m/s (MODEL.md §5: wing thrust at the best tilt equals body drag)");
    const double kappa = c.curvature[c.waypoint[k]];
    const double lateral = limits.at(v).max_lateral_accel_m_s2;
    if (kappa > 1e-9 && v * v * kappa > lateral) {
      const double radius = 1 / kappa, min_radius = v * v / lateral;
      throw InputError(waypoint_name(path, k) + ": the path turns with radius " + number(radius) +
                       " m there; at speed_m_s = " + number(v) +
                       " the tightest level turn the model flies is " + number(min_radius) +
                       " m (largest bank " +
                       number(physics::rad_to_deg(limits.at(v).max_bank_rad)) +
                       "°, tan β = v² / (g R), g = " + number(gravity) + ")");
    }
  }
}

// Where and how fast the reference leaves the last timed waypoint.
struct Entry {
  double t_s = 0, v_m_s = 0;  // t_s before that waypoint's hover
};

// Scales the cruise speed of the legs since the last timed waypoint so that waypoint k is
// reached at its time_s, and returns how it arrives there. Only those legs' points are
// timed for each trial: the flight up to them is `before`, and what comes after brakes
// them by `envelope` (the backward pass of the initial caps, which legs past k still
// have), so planning n timed waypoints is linear in n.
Entry meet_time(const PathSpec& path, const Curve& c, std::size_t first_leg, std::size_t k,
                std::vector<double>& leg_speed, const FlightLimits& limits, const Entry& before,
                const std::vector<double>& envelope) {
  const double target = *path.waypoints[k].time_s;
  const std::size_t from = first_leg == 0 ? 0 : c.waypoint[first_leg - 1], to = c.waypoint[k];
  const glm::dvec3 start = c.point[from];
  const double start_t =
      before.t_s + (first_leg == 0 ? 0.0 : path.waypoints[first_leg - 1].hover_s);
  const double rise = path.waypoints[k].position_m.y - start.y;
  const double available = target - start_t;
  if (available <= 0)
    throw InputError(waypoint_name(path, k) + ": time_s = " + number(target) +
                     " is not after the time the waypoint before is left (" + number(start_t) +
                     " s)");
  if (rise / available > limits.hover.max_climb_m_s)
    throw InputError(waypoint_name(path, k) + ": climbing " + number(rise) + " m in " +
                     number(available) + " s needs " + number(rise / available) +
                     " m/s, above the model's largest climb rate, " +
                     number(limits.hover.max_climb_m_s) + " m/s (best lift against body drag)");
  const double accel = tracked_accel(limits);
  std::vector<double> v(c.point.size(), 0.0);
  auto arrival = [&](double scale) {
    throw_if_stop_requested();
    std::size_t leg = first_leg;
    v[from] = before.v_m_s;
    for (std::size_t j = from + 1; j <= to; ++j) {
      while (j > c.waypoint[leg]) ++leg;
      v[j] = speed_cap(c, j, scale, limits);
      if (j == c.waypoint[leg]) v[j] = waypoint_cap(path.waypoints[leg], v[j]);
    }
    accelerate(v, c, from, to, accel);
    if (to + 1 < c.point.size())
      v[to] = std::min(v[to], std::sqrt(envelope[to + 1] * envelope[to + 1] +
                                        2 * accel * (c.s[to + 1] - c.s[to])));
    brake(v, c, from, to, accel);
    double t = start_t;
    for (std::size_t j = from + 1; j <= to; ++j)
      t += 2 * (c.s[j] - c.s[j - 1]) / std::max(v[j - 1] + v[j], 1e-6);
    for (std::size_t w = first_leg; w < k; ++w) t += path.waypoints[w].hover_s;
    return t;
  };
  const double fastest = 0.95 * limits.max_speed_m_s;
  if (arrival(fastest) > target + 1e-3)
    throw InputError(waypoint_name(path, k) + ": time_s = " + number(target) +
                     " is too soon: flying at the model's largest forward speed (" +
                     number(limits.max_speed_m_s) + " m/s, MODEL.md §5) within its turn and " +
                     "climb limits reaches it at " + number(arrival(fastest)) + " s");
  double lo = 0.05, hi = fastest;
  if (arrival(lo) < target)
    throw InputError(waypoint_name(path, k) + ": time_s = " + number(target) +
                     " is too late for the distance; add a hover_s to wait on the way");
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (arrival(mid) > target ? lo : hi) = mid;
  }
  for (std::size_t leg = first_leg; leg <= k; ++leg) leg_speed[leg] = hi;
  const double arrived = arrival(hi);
  return {arrived, v[to]};
}

}  // namespace

glm::dvec3 ReferencePath::position_at(double t) const {
  const double x = std::clamp(t / dt_s, 0.0, static_cast<double>(position_m.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(x), position_m.size() - 2);
  const double f = x - static_cast<double>(i);
  return position_m[i] + (position_m[i + 1] - position_m[i]) * f;
}

glm::dvec3 ReferencePath::velocity_at(double t) const {
  const double x = std::clamp(t / dt_s, 0.0, static_cast<double>(velocity_m_s.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(x), velocity_m_s.size() - 2);
  const double f = x - static_cast<double>(i);
  return velocity_m_s[i] + (velocity_m_s[i + 1] - velocity_m_s[i]) * f;
}

void extend_reference(ReferencePath& r, double until_s) {
  if (r.position_m.empty()) return;
  // Level: a climb's last direction held for seconds would carry it away.
  const glm::dvec3 v(r.velocity_m_s.back().x, 0.0, r.velocity_m_s.back().z);
  const auto wanted = static_cast<std::size_t>(std::ceil(until_s / r.dt_s)) + 2;
  while (r.position_m.size() < wanted) {
    r.position_m.push_back(r.position_m.back() + v * r.dt_s);
    r.velocity_m_s.push_back(v);
  }
}

namespace {

// The body turns into its air velocity (MODEL.md §8): it flies forward only.
// Where the spline through the waypoints turns back on itself (a cusp: the
// probe's 0,0,3 then 0,0,0), the flight would stop and go on tail-first
// (backwards at 1.7 m/s, pitched to 150°). A smooth curve turns a few
// degrees from one sample to the next, a figure of eight included; a cusp
// turns by nearly 180° at once. Refused unless the waypoint there hovers,
// where the butterfly can turn round.
constexpr double kMaxTurnPerSampleDeg = 90;

void check_no_doubling_back(const PathSpec& path, const Curve& c) {
  for (std::size_t j = 1; j + 1 < c.point.size(); ++j) {
    const glm::dvec3 a = c.point[j] - c.point[j - 1], b = c.point[j + 1] - c.point[j];
    const double la = glm::length(a), lb = glm::length(b);
    if (la <= 0 || lb <= 0) continue;
    const double turn_deg =
        physics::rad_to_deg(std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)));
    if (turn_deg <= kMaxTurnPerSampleDeg) continue;
    // The waypoint it happens at, or the nearest one.
    std::size_t k = 0;
    for (std::size_t w = 0; w < c.waypoint.size(); ++w)
      if (std::abs(static_cast<double>(c.waypoint[w]) - static_cast<double>(j)) <
          std::abs(static_cast<double>(c.waypoint[k]) - static_cast<double>(j)))
        k = w;
    if (path.waypoints[k].hover_s > 0) continue;
    throw InputError(waypoint_name(path, k) + ": the path turns back on itself by " +
                     number(turn_deg) +
                     "° here; the butterfly flies forward only: hover here (hover_s) to turn "
                     "round, or add waypoints that loop round");
  }
}

}  // namespace

ReferencePath build_reference(const PathSpec& path, const glm::dvec3& start,
                              const FlightLimits& limits, double gravity) {
  if (!path.guide.empty()) {
    if (!path.waypoints.empty())
      throw InputError(path.source + ": a path has waypoints or a guide, not both");
    return build_guide_reference(path, start, limits);
  }
  if (path.waypoints.empty()) throw InputError(path.source + ": a path needs a waypoint");
  std::vector<glm::dvec3> pts{start};
  for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
    if (glm::length(path.waypoints[k].position_m - pts.back()) < 0.01)
      throw InputError(waypoint_name(path, k) +
                       ": it is within 1 cm of the point before it (use hover_s to stay)");
    pts.push_back(path.waypoints[k].position_m);
  }
  const Curve c = sample_curve(pts);
  check_no_doubling_back(path, c);
  check_speeds(path, c, limits, gravity);
  std::vector<double> leg_speed(path.waypoints.size(),
                                std::min(path.cruise_speed_m_s, 0.9 * limits.max_speed_m_s));
  std::size_t first_untimed_leg = 0;
  std::vector<double> envelope = speed_caps(path, c, leg_speed, limits);
  brake(envelope, c, 0, envelope.size() - 1, tracked_accel(limits));
  Entry so_far;
  for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
    if (!path.waypoints[k].time_s) continue;
    so_far = meet_time(path, c, first_untimed_leg, k, leg_speed, limits, so_far, envelope);
    first_untimed_leg = k + 1;
  }
  const Timing timing = time_curve(path, c, leg_speed, limits);

  ReferencePath r;
  r.curve_m = c.point;
  for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
    r.arrival_s.push_back(timing.t[c.waypoint[k]]);
    r.departure_s.push_back(r.arrival_s.back() + path.waypoints[k].hover_s);
  }
  r.end_s = r.departure_s.back();
  if (r.end_s > kMaxPathDurationS)
    throw InputError(path.source + ": the path takes " + number(r.end_s) + " s; at most " +
                     number(kMaxPathDurationS) + " s are planned");
  // Sample by time: the point whose time brackets t (a hover holds its point).
  const auto samples = static_cast<std::size_t>(std::ceil(r.end_s / r.dt_s)) + 2;
  std::vector<double> hold_at(c.point.size(), 0.0);  // a hover's hold, by curve point
  for (std::size_t k = 0; k < c.waypoint.size(); ++k)
    hold_at[c.waypoint[k]] = path.waypoints[k].hover_s;
  std::size_t j = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) * r.dt_s;
    while (j + 1 < c.point.size() && timing.t[j + 1] <= t) ++j;
    if (j + 1 >= c.point.size()) {
      r.position_m.push_back(c.point.back());
      continue;
    }
    // Within [t_j, t_j+1) the point moves only after t_j's hover (if any) ends.
    const double moving = timing.t[j + 1] - timing.t[j];
    const double hold = hold_at[j];
    const double f = std::clamp((t - timing.t[j] - hold) / std::max(moving - hold, 1e-9), 0.0, 1.0);
    r.position_m.push_back(c.point[j] + (c.point[j + 1] - c.point[j]) * f);
  }
  // A last waypoint that is not a hover is flown through: past it the reference
  // goes on along the curve's last direction at its last speed.
  if (path.waypoints.back().hover_s == 0 && c.point.size() > 1) {
    const glm::dvec3 last = c.point.back();
    const glm::dvec3 direction = glm::normalize(last - c.point[c.point.size() - 2]);
    const double speed = timing.v.back();
    const double last_t = static_cast<double>(r.position_m.size() - 1) * r.dt_s;
    for (std::size_t i = 0; i < static_cast<std::size_t>(1.0 / r.dt_s); ++i) {
      const double t = static_cast<double>(r.position_m.size()) * r.dt_s;
      r.position_m.push_back(last + direction * speed * (t - r.end_s));
    }
    r.position_m[r.position_m.size() - static_cast<std::size_t>(1.0 / r.dt_s) - 1] =
        last + direction * speed * (last_t - r.end_s);
  }
  r.velocity_m_s.assign(r.position_m.size(), glm::dvec3(0.0));
  for (std::size_t i = 1; i + 1 < r.position_m.size(); ++i)
    r.velocity_m_s[i] = (r.position_m[i + 1] - r.position_m[i - 1]) / (2 * r.dt_s);
  if (r.velocity_m_s.size() > 1) r.velocity_m_s.back() = r.velocity_m_s[r.velocity_m_s.size() - 2];
  return r;
}

}  // namespace papilio::plan
