#include "plan/wind_check.h"

#include <cmath>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "plan/number_text.h"

namespace papilio::plan {

void check_wind_against_reference(const physics::WindField& wind, const ReferencePath& reference,
                                  const FlightLimits& limits, const std::string& source) {
  if (wind.still()) return;
  // Every 10 ms: a gust is 0.1 s or longer in any scene worth flying.
  constexpr double kStepS = 0.01;
  const auto samples = static_cast<std::int64_t>(std::ceil(reference.end_s / kStepS));
  for (std::int64_t i = 0; i <= samples; ++i) {
    const double t = std::min(reference.end_s, static_cast<double>(i) * kStepS);
    const glm::dvec3 p = reference.position_at(t);
    const physics::AirVelocity a = physics::wind_at(wind, p.x, p.y, p.z, t);
    const glm::dvec3 u(a.x_m_s, a.y_m_s, a.z_m_s);
    const glm::dvec3 air = reference.velocity_at(t) - u;
    const double airspeed = std::hypot(air.x, air.z);
    if ((i & 0xFFF) == 0) throw_if_stop_requested();
    const auto at = [&] {
      return source + ": at t = " + number(t) + " s, at " + vector_text(p) + " m, the wind " +
             vector_text(u) + " m/s ";
    };
    if (airspeed > limits.max_speed_m_s)
      throw InputError(at() + "asks for an airspeed of " + number(airspeed) +
                       " m/s to hold the path; the model flies at most " +
                       number(limits.max_speed_m_s) +
                       " m/s (MODEL.md §5): slow the path there (speed_m_s, time_s) or ease the "
                       "wind");
    const double climb = limits.at(std::min(airspeed, limits.max_speed_m_s)).max_climb_m_s;
    if (air.y > climb)
      throw InputError(at() + "asks for a climb of " + number(air.y) +
                       " m/s through the air; at an airspeed of " + number(airspeed) +
                       " m/s the model climbs at most " + number(climb) +
                       " m/s: climb more gently there or ease the downdraft");
  }
}

}  // namespace papilio::plan
