#include "physics/trim.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "physics/simulation.h"

namespace papilio::physics {

namespace {

FlightSummary summary_at(const FlightParams& p, double phi_up_deg) {
  FlightParams q = p;
  q.stroke.phi_up_rad = deg_to_rad(phi_up_deg);
  return summarize_flight(make_flight_model(q));
}

}  // namespace

double level_flight_residual_m_s(const FlightParams& p, double phi_up_deg) {
  return summary_at(p, phi_up_deg).mean_climb_rate_m_s;
}

TrimResult trim_phi_up(const FlightParams& p, const TrimOptions& o) {
  TrimResult r;
  // The last run's summary, kept so the bracket's ends need no second run.
  FlightSummary last;
  auto residual = [&](double phi) {
    ++r.simulations;
    last = summary_at(p, phi);
    return last.mean_climb_rate_m_s;
  };
  // Scan upward for the first sign change: the lowest tilt that levels the flight.
  double a = o.phi_min_deg, fa = residual(a);
  FlightSummary sa = last;
  double best_phi = a, best_abs = std::abs(fa);
  double b = a, fb = fa;
  FlightSummary sb = last;
  bool bracketed = fa == 0.0;
  while (!bracketed && a < o.phi_max_deg) {
    b = std::min(a + o.scan_step_deg, o.phi_max_deg);
    fb = residual(b);
    sb = last;
    if (std::abs(fb) < best_abs) best_abs = std::abs(fb), best_phi = b;
    if ((fa < 0) != (fb < 0) || fb == 0.0) {
      bracketed = true;
      break;
    }
    a = b, fa = fb, sa = sb;
  }
  if (!bracketed) {
    std::ostringstream msg;
    msg << "no phi_up in [" << o.phi_min_deg << ", " << o.phi_max_deg
        << "] deg gives level flight: the mean climb rate never changes sign (closest "
        << best_abs * 100.0 << " cm/s at " << best_phi << " deg, always "
        << (fa > 0 ? "climbing" : "descending") << ")";
    r.message = msg.str();
    r.phi_up_deg = best_phi;
    return r;
  }
  // Illinois (modified regula falsi): bracketing like bisection, superlinear in practice.
  int side = 0;
  while (std::abs(b - a) > o.tolerance_deg && fb != 0.0 && fa != 0.0) {
    const double c = (a * fb - b * fa) / (fb - fa);
    const double fc = residual(c);
    if ((fc < 0) == (fb < 0)) {
      b = c, fb = fc, sb = last;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = c, fa = fc, sa = last;
      if (side == +1) fb *= 0.5;
      side = +1;
    }
    if (r.simulations > 200) break;
  }
  const bool pick_a = std::abs(fa) < std::abs(fb);
  const double phi = pick_a ? a : b;
  const FlightSummary& s = pick_a ? sa : sb;
  r.found = true;
  r.phi_up_deg = phi;
  r.residual_climb_rate_m_s = s.mean_climb_rate_m_s;
  r.mean_forward_speed_m_s = s.mean_forward_speed_m_s;
  return r;
}

double secant_phi_up_deg(const FlightParams& p, const State& start, double guess_deg) {
  auto climb = [&](double phi_deg) {
    FlightParams q = p;
    q.stroke.phi_up_rad = deg_to_rad(phi_deg);
    return summarize_flight(make_flight_model(q), start).mean_climb_rate_m_s;
  };
  constexpr double kDeltaDeg = 0.25;
  const double r0 = climb(guess_deg);
  const double r1 = climb(guess_deg + kDeltaDeg);
  const double phi_deg = r1 != r0 ? guess_deg - r0 * kDeltaDeg / (r1 - r0) : guess_deg;
  return std::clamp(phi_deg, -90.0, 90.0);
}

}  // namespace papilio::physics
