#include "plan/plan_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <utility>

#include "plan/body_position.h"

namespace papilio::plan {
namespace {

double distance_to_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double f = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + ab * f));
}

// The path's polyline in a uniform grid of cells, so the distance from a point
// to the curve looks at the segments near it: a long path has a million points.
class CurveIndex {
 public:
  explicit CurveIndex(const std::vector<glm::dvec3>& line) : line_(line) {
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const glm::ivec3 lo = cell_of(glm::min(line[i], line[i + 1]));
      const glm::ivec3 hi = cell_of(glm::max(line[i], line[i + 1]));
      for (int x = lo.x; x <= hi.x; ++x)
        for (int y = lo.y; y <= hi.y; ++y)
          for (int z = lo.z; z <= hi.z; ++z) cells_[key({x, y, z})].push_back(i);
    }
  }

  // Searches shells of cells outward until the best distance found cannot be
  // beaten by a farther shell; past kMaxShell, every segment.
  double distance(const glm::dvec3& p) const {
    if (line_.size() < 2) return line_.empty() ? 0.0 : glm::length(p - line_[0]);
    const glm::ivec3 c = cell_of(p);
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r <= kMaxShell; ++r) {
      for (int x = -r; x <= r; ++x)
        for (int y = -r; y <= r; ++y)
          for (int z = -r; z <= r; ++z) {
            if (std::max({std::abs(x), std::abs(y), std::abs(z)}) != r) continue;
            const auto it = cells_.find(key(c + glm::ivec3(x, y, z)));
            if (it == cells_.end()) continue;
            for (std::size_t i : it->second)
              best = std::min(best, distance_to_segment(p, line_[i], line_[i + 1]));
          }
      if (best <= r * kCellM) return best;
    }
    for (std::size_t i = 0; i + 1 < line_.size(); ++i)
      best = std::min(best, distance_to_segment(p, line_[i], line_[i + 1]));
    return best;
  }

 private:
  static constexpr double kCellM = 0.25;
  static constexpr int kMaxShell = 8;
  static glm::ivec3 cell_of(const glm::dvec3& p) { return glm::ivec3(glm::floor(p / kCellM)); }
  static std::uint64_t key(const glm::ivec3& c) {
    // Coordinates are bounded (|x| <= 1e4 m: 40000 cells), so 21 bits each suffice.
    auto part = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
    return part(c.x) << 42 | part(c.y) << 21 | part(c.z);
  }
  const std::vector<glm::dvec3>& line_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

// Samples (at a constant interval from t = 0) whose time lies in [from, to].
std::pair<std::size_t, std::size_t> samples_between(std::size_t count, double interval, double from,
                                                    double to) {
  const auto index = [&](double t) {
    return static_cast<std::size_t>(std::clamp(t / interval, 0.0, static_cast<double>(count)));
  };
  return {index(from), std::min(count, index(to) + 2)};
}

}  // namespace

std::vector<glm::dvec3> beat_averaged_positions(const std::vector<glm::dvec3>& body_m,
                                                double interval_s, double period_s) {
  std::vector<glm::dvec3> prefix(body_m.size() + 1, glm::dvec3(0.0));
  for (std::size_t i = 0; i < body_m.size(); ++i) prefix[i + 1] = prefix[i] + body_m[i];
  const auto half = static_cast<std::size_t>(std::lround(0.5 * period_s / interval_s));
  std::vector<glm::dvec3> mean(body_m.size());
  for (std::size_t i = 0; i < body_m.size(); ++i) {
    const std::size_t a = i >= half ? i - half : 0, b = std::min(body_m.size(), i + half);
    mean[i] = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
  }
  return mean;
}

std::vector<glm::dvec3> beat_averaged_positions(const std::vector<physics::TrajectorySample>& s,
                                                double period_s) {
  std::vector<glm::dvec3> body_m(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) body_m[i] = body_position_m(s[i].state);
  return beat_averaged_positions(body_m, s.size() > 1 ? s[1].t_s - s[0].t_s : 1.0, period_s);
}

PlanReport evaluate_plan(const physics::FlightModel& replay, const PathSpec& path,
                         const ReferencePath& reference, const physics::State& start,
                         ContactWatch* watch) {
  const double h = replay.params.simulation.time_step_s;
  const auto stride = std::max<std::int64_t>(1, std::llround(1e-3 / h));  // every ~1 ms
  const std::int64_t n = physics::step_count(replay.params.simulation);
  FlownPositions flown;
  physics::run_flight(
      replay,
      [&](std::int64_t i, double t, const physics::State& x) {
        if (watch) watch->observe(t, body_position_m(x));
        if (i % stride != 0 && i != n) return;
        flown.t_s.push_back(t);
        flown.body_m.push_back(body_position_m(x));
      },
      start);
  return evaluate_flown(replay, flown, path, reference);
}

PlanReport evaluate_flown(const physics::FlightModel& replay, const FlownPositions& flown,
                          const PathSpec& path, const ReferencePath& reference) {
  const std::vector<double>& t_s = flown.t_s;
  const std::vector<glm::dvec3>& body_m = flown.body_m;
  const double interval = t_s.size() > 1 ? t_s[1] - t_s[0] : 1.0;
  const double period = 1.0 / replay.params.stroke.frequency_hz;
  const std::vector<glm::dvec3> mean = beat_averaged_positions(body_m, interval, period);
  PlanReport report;
  for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
    const Waypoint& w = path.waypoints[k];
    WaypointResult r;
    if (w.time_s) {
      const auto i =
          std::min(t_s.size() - 1, static_cast<std::size_t>(std::lround(*w.time_s / interval)));
      r.reached_s = t_s[i];
      r.miss_m = glm::length(body_m[i] - w.position_m);
    } else {
      // Near the reference's own arrival: a figure of eight passes its centre twice.
      r.miss_m = std::numeric_limits<double>::infinity();
      const double from = reference.arrival_s[k] - 1.5, to = reference.departure_s[k] + 1.5;
      const auto [first, end] = samples_between(t_s.size(), interval, from, to);
      for (std::size_t i = first; i < end; ++i) {
        if (t_s[i] < from || t_s[i] > to) continue;
        const double d = glm::length(body_m[i] - w.position_m);
        if (d < r.miss_m) {
          r.miss_m = d;
          r.reached_s = t_s[i];
        }
      }
    }
    if (w.hover_s > 0) {
      r.hover_max_deviation_m = 0;
      const double from = reference.arrival_s[k] + 0.5 * period;
      const double to = reference.departure_s[k] - 0.5 * period;
      const auto [first, end] = samples_between(t_s.size(), interval, from, to);
      for (std::size_t i = first; i < end; ++i)
        if (t_s[i] >= from && t_s[i] <= to)
          r.hover_max_deviation_m =
              std::max(r.hover_max_deviation_m, glm::length(mean[i] - w.position_m));
    }
    report.waypoints.push_back(r);
  }
  double sum = 0, sum_squares = 0, time_sum = 0;
  int count = 0;
  const auto every = static_cast<std::size_t>(std::max(1.0, std::round(0.01 / interval)));
  const CurveIndex curve(reference.curve_m);
  for (std::size_t i = 0; i < t_s.size(); i += every) {
    if (t_s[i] > reference.end_s) break;
    const double d = curve.distance(mean[i]);
    sum += d;
    sum_squares += d * d;
    ++count;
    if (d > report.max_deviation_m) {
      report.max_deviation_m = d;
      report.max_deviation_s = t_s[i];
    }
    const double late = glm::length(mean[i] - reference.position_at(t_s[i]));
    time_sum += late;
    report.max_time_error_m = std::max(report.max_time_error_m, late);
  }
  report.mean_deviation_m = count ? sum / count : 0;
  report.mean_time_error_m = count ? time_sum / count : 0;
  report.rms_deviation_m = count ? std::sqrt(sum_squares / count) : 0;
  for (const physics::ControlTrig& c : replay.controls)
    report.max_bank_deg = std::max(report.max_bank_deg, std::abs(physics::rad_to_deg(c.bank_rad)));
  return report;
}

}  // namespace papilio::plan
