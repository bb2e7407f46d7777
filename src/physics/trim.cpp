#include "physics/trim.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "physics/simulation.h"

namespace papilio::physics {

namespace {

// `table`: p's stroke computed once for the search's runs (stroke_table.h).
FlightSummary summary_at(const FlightParams& p, double phi_up_deg,
                         const std::shared_ptr<const StrokeTable>& table = {}) {
  FlightParams q = p;
  q.stroke.phi_up_rad = deg_to_rad(phi_up_deg);
  FlightModel m = make_flight_model(q);
  m.stroke_table = table;
  return summarize_flight(m);
}

}  // namespace

std::optional<FlightParams> coarser_step(const FlightParams& p) {
  FlightParams coarse = p;
  const double h10 = 10 * coarse.simulation.time_step_s;
  const double steps = coarse.simulation.duration_s / h10;
  if (std::abs(steps - std::round(steps)) >= 1e-9 ||
      1.0 / (coarse.stroke.frequency_hz * h10) < 100.0)
    return std::nullopt;
  coarse.simulation.time_step_s = h10;
  return coarse;
}

double level_flight_residual_m_s(const FlightParams& p, double phi_up_deg) {
  return summary_at(p, phi_up_deg).mean_climb_rate_m_s;
}

namespace {

// The first scan step [a, b] from phi_min upward over which the climb rate
// changes sign (or is zero at b). With `coarse`, the scan's runs use it and
// the bracket's ends are then run at p's own step. Where the bracket they
// confirm holds the fine scan's first sign change, the result is the fine
// search's: so wherever the coarse step's error cannot flip the sign of an
// earlier scan point, i.e. none lies within that error of a root (the points
// are 1° apart, the climb rate moves about 1 m/s a degree, and the coarse
// step's error measured under 1 µm/s for the paper's butterfly at 5-20°).
// A bracket the fine runs do not confirm, and the scan is run again fine.
struct Bracket {
  bool found = false;
  double a = 0, fa = 0, b = 0, fb = 0;
  FlightSummary sa, sb;
  double best_phi = 0, best_abs = 0;  // the scan's nearest to level, for the message
  int points = 0;                     // the scan's points, as the all-fine scan counts runs
};

Bracket scan_for_sign_change(const FlightParams& p, const std::optional<FlightParams>& coarse,
                             const TrimOptions& o, int& simulations,
                             const std::shared_ptr<const StrokeTable>& fine_table) {
  const std::shared_ptr<const StrokeTable> coarse_table =
      coarse ? make_stroke_table(*coarse) : nullptr;
  auto run_fine = [&](double phi) {
    ++simulations;
    return summary_at(p, phi, fine_table);
  };
  int points = 0;
  auto run_scan = [&](double phi) {
    ++simulations;
    ++points;
    return coarse ? summary_at(*coarse, phi, coarse_table) : summary_at(p, phi, fine_table);
  };
  Bracket k;
  double a = o.phi_min_deg;
  FlightSummary sa = run_scan(a);
  k.best_phi = a, k.best_abs = std::abs(sa.mean_climb_rate_m_s);
  double b = a;
  FlightSummary sb = sa;
  bool changed = sa.mean_climb_rate_m_s == 0.0;
  while (!changed && a < o.phi_max_deg) {
    b = std::min(a + o.scan_step_deg, o.phi_max_deg);
    sb = run_scan(b);
    const double fa = sa.mean_climb_rate_m_s, fb = sb.mean_climb_rate_m_s;
    if (std::abs(fb) < k.best_abs) k.best_abs = std::abs(fb), k.best_phi = b;
    if ((fa < 0) != (fb < 0) || fb == 0.0) {
      changed = true;
      break;
    }
    a = b, sa = sb;
  }
  k.points = points;
  if (!changed) {
    k.a = a, k.fa = sa.mean_climb_rate_m_s, k.b = b, k.fb = sb.mean_climb_rate_m_s;
    return k;
  }
  if (coarse) {
    // The bracket's ends at the scene's own step.
    sb = run_fine(b);
    sa = b == a ? sb : run_fine(a);
  }
  k.a = a, k.b = b, k.sa = sa, k.sb = sb;
  k.fa = sa.mean_climb_rate_m_s, k.fb = sb.mean_climb_rate_m_s;
  k.found = (k.fa < 0) != (k.fb < 0) || k.fb == 0.0 || k.fa == 0.0;
  return k;
}

}  // namespace

TrimResult trim_phi_up(const FlightParams& p, const TrimOptions& o) {
  TrimResult r;
  const std::optional<FlightParams> coarse = o.coarse_scan ? coarser_step(p) : std::nullopt;
  // Every run of the search beats the same stroke at the same step.
  const std::shared_ptr<const StrokeTable> table = make_stroke_table(p);
  Bracket k = scan_for_sign_change(p, coarse, o, r.simulations, table);
  // Not confirmed fine, or no sign change coarse: the fine scan decides (and
  // words the message with its own numbers).
  if (coarse && !k.found) k = scan_for_sign_change(p, std::nullopt, o, r.simulations, table);
  if (!k.found) {
    std::ostringstream msg;
    msg << "no phi_up in [" << o.phi_min_deg << ", " << o.phi_max_deg
        << "] deg gives level flight: the mean climb rate never changes sign (closest "
        << k.best_abs * 100.0 << " cm/s at " << k.best_phi << " deg, always "
        << (k.fa > 0 ? "climbing" : "descending") << ")";
    r.message = msg.str();
    r.phi_up_deg = k.best_phi;
    return r;
  }
  double a = k.a, fa = k.fa, b = k.b, fb = k.fb;
  FlightSummary sa = k.sa, sb = k.sb;
  // The last run's summary, kept so the bracket's ends need no second run.
  FlightSummary last;
  // The all-fine search stopped after 200 runs, its scan's included: the
  // same bound, counted the same way, whatever the scan cost here.
  int search_runs = k.points;
  auto residual = [&](double phi) {
    ++r.simulations;
    ++search_runs;
    last = summary_at(p, phi, table);
    return last.mean_climb_rate_m_s;
  };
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
    if (search_runs > 200) break;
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
  const std::shared_ptr<const StrokeTable> table = make_stroke_table(p);
  auto climb = [&](double phi_deg) {
    FlightParams q = p;
    q.stroke.phi_up_rad = deg_to_rad(phi_deg);
    FlightModel m = make_flight_model(q);
    m.stroke_table = table;
    return summarize_flight(m, start).mean_climb_rate_m_s;
  };
  constexpr double kDeltaDeg = 0.25;
  const double r0 = climb(guess_deg);
  const double r1 = climb(guess_deg + kDeltaDeg);
  const double phi_deg = r1 != r0 ? guess_deg - r0 * kDeltaDeg / (r1 - r0) : guess_deg;
  return std::clamp(phi_deg, -90.0, 90.0);
}

}  // namespace papilio::physics
