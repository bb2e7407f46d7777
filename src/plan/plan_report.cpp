#include "plan/plan_report.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plan/body_position.h"

namespace papilio::plan {
namespace {

double distance_to_polyline(const glm::dvec3& p, const std::vector<glm::dvec3>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const glm::dvec3 a = line[i], ab = line[i + 1] - line[i];
    const double len2 = glm::dot(ab, ab);
    const double f = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(p - (a + ab * f)));
  }
  return best;
}

}  // namespace

std::vector<glm::dvec3> beat_averaged_positions(const std::vector<physics::TrajectorySample>& s,
                                                double period_s) {
  std::vector<glm::dvec3> prefix(s.size() + 1, glm::dvec3(0.0));
  for (std::size_t i = 0; i < s.size(); ++i)
    prefix[i + 1] = prefix[i] + body_position_m(s[i].state);
  const double interval = s.size() > 1 ? s[1].t_s - s[0].t_s : 1.0;
  const auto half = static_cast<std::size_t>(std::lround(0.5 * period_s / interval));
  std::vector<glm::dvec3> mean(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::size_t a = i >= half ? i - half : 0, b = std::min(s.size(), i + half);
    mean[i] = (prefix[b] - prefix[a]) / static_cast<double>(b - a);
  }
  return mean;
}

PlanReport evaluate_plan(const physics::FlightModel& replay, const PathSpec& path,
                         const ReferencePath& reference) {
  const double h = replay.params.simulation.time_step_s;
  const auto stride = std::max<std::int64_t>(1, std::llround(1e-3 / h));  // every ~1 ms
  const std::vector<physics::TrajectorySample> s = physics::record_flight(replay, stride);
  const double interval = static_cast<double>(stride) * h;
  const double period = 1.0 / replay.params.stroke.frequency_hz;
  const std::vector<glm::dvec3> mean = beat_averaged_positions(s, period);
  PlanReport report;
  for (std::size_t k = 0; k < path.waypoints.size(); ++k) {
    const Waypoint& w = path.waypoints[k];
    WaypointResult r;
    if (w.time_s) {
      const auto i =
          std::min(s.size() - 1, static_cast<std::size_t>(std::lround(*w.time_s / interval)));
      r.reached_s = s[i].t_s;
      r.miss_m = glm::length(body_position_m(s[i].state) - w.position_m);
    } else {
      // Near the reference's own arrival: a figure of eight passes its centre twice.
      r.miss_m = std::numeric_limits<double>::infinity();
      const double from = reference.arrival_s[k] - 1.5, to = reference.departure_s[k] + 1.5;
      for (const auto& sample : s) {
        if (sample.t_s < from || sample.t_s > to) continue;
        const double d = glm::length(body_position_m(sample.state) - w.position_m);
        if (d < r.miss_m) {
          r.miss_m = d;
          r.reached_s = sample.t_s;
        }
      }
    }
    if (w.hover_s > 0) {
      r.hover_max_deviation_m = 0;
      const double from = reference.arrival_s[k] + 0.5 * period;
      const double to = reference.departure_s[k] - 0.5 * period;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (s[i].t_s >= from && s[i].t_s <= to)
          r.hover_max_deviation_m =
              std::max(r.hover_max_deviation_m, glm::length(mean[i] - w.position_m));
    }
    report.waypoints.push_back(r);
  }
  double sum = 0, sum_squares = 0, time_sum = 0;
  int count = 0;
  const auto every = static_cast<std::size_t>(std::max(1.0, std::round(0.01 / interval)));
  for (std::size_t i = 0; i < s.size(); i += every) {
    if (s[i].t_s > reference.end_s) break;
    const double d = distance_to_polyline(mean[i], reference.curve_m);
    sum += d;
    sum_squares += d * d;
    ++count;
    report.max_deviation_m = std::max(report.max_deviation_m, d);
    const double late = glm::length(mean[i] - reference.position_at(s[i].t_s));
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
