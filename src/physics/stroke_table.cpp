#include "physics/stroke_table.h"

#include <cmath>

#include "physics/simulation.h"
#include "physics/stroke.h"

namespace papilio::physics {

namespace {

// As kinematics_at computes them (flight.h): the same calls, the same doubles.
StrokePoint point_at(const StrokeParams& s, double t_s) {
  const StrokeSample sample = stroke_at(s, t_s);
  return {sample.theta_rad, sample.omega_rad_s, std::cos(sample.theta_rad)};
}

}  // namespace

std::shared_ptr<const StrokeTable> make_stroke_table(const FlightParams& p) {
  if (step_count(p.simulation) > kMaxStrokeTableSteps) return nullptr;
  auto table = std::make_shared<StrokeTable>();
  table->stroke = p.stroke;
  table->time_step_s = p.simulation.time_step_s;
  const std::int64_t n = step_count(p.simulation);
  const double h = p.simulation.time_step_s;
  table->at_step.reserve(static_cast<std::size_t>(n + 1));
  table->at_mid.reserve(static_cast<std::size_t>(n));
  // The times as run_flight_as forms them: i h, and i h + 0.5 h.
  for (std::int64_t i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) * h;
    table->at_step.push_back(point_at(p.stroke, t));
    if (i < n) table->at_mid.push_back(point_at(p.stroke, t + 0.5 * h));
  }
  return table;
}

bool stroke_table_fits(const StrokeTable& table, const FlightParams& p, std::int64_t steps) {
  const StrokeParams& a = table.stroke;
  const StrokeParams& b = p.stroke;
  return table.time_step_s == p.simulation.time_step_s && a.frequency_hz == b.frequency_hz &&
         a.amplitude_rad == b.amplitude_rad && a.phase_rad == b.phase_rad &&
         static_cast<std::int64_t>(table.at_mid.size()) >= steps;
}

}  // namespace papilio::physics
