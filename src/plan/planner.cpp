#include "plan/planner.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "base/stop_request.h"
#include "plan/body_position.h"
#include "plan/wind_check.h"

namespace papilio::plan {
namespace {

using physics::FlightModel;
using physics::State;
using Controls = std::array<double, 6>;  // beat j: φ_up, φ_down, β; beat j+1: the same, degrees

constexpr double kPositionScaleM = 0.01;   // 1 cm of beat-mean position error ...
constexpr double kVelocityScaleM_S = 0.1;  // ... weighs as 10 cm/s of beat-mean velocity ...
// ... and as a change of φ between beats of 10° in forward flight, 30° at hover.
// In forward flight a looser pull (30°) let the search settle into a two-beat
// cycle of φ (47°/34°, then 31°/-47°) instead of the trim (13.5°/7° at 2 m/s);
// a hover is held by larger beat-to-beat corrections (10° there: 3.8 cm of
// drift instead of 4 mm).
constexpr double kPhiChangeScaleCruiseDeg = 10.0, kPhiChangeScaleHoverDeg = 30.0;
constexpr double kCorrectionS = 0.25;  // time scale for removing a tracking error
// The bank's pull onto the path (bank_for_beat): ω = 3 rad/s, ζ = 0.7. The bank is
// set once per beat from the last beat's mean, and above about 4 rad/s that delay
// makes the turn ring (measured on a 90° turn and a figure of eight).
constexpr double kLateralNaturalRad_S = 3.0;
constexpr double kLateralDamping = 0.7;
constexpr double kHeadingSpeedM_S = 0.3;  // below it, the track's axes follow the body
constexpr double kPhiMinDeg = -60, kPhiMaxDeg = 150, kBankMaxDeg = 60;

// Beat j covers half-strokes 2j (up, the partial one for j = 0) and 2j + 1 (down).
double beat_start_s(const physics::StrokeParams& s, std::int64_t j) {
  return physics::half_stroke_start_s(s, 2 * j);
}
double beat_end_s(const physics::StrokeParams& s, std::int64_t j) {
  return physics::half_stroke_end_s(s, 2 * j + 1);
}

struct BeatMeans {
  glm::dvec3 position{0.0}, velocity{0.0};
  double mid_s = 0;
  double end_s = 0, end_heading_rad = 0;
};

double hover_delta_deg(const FlightModel& m) {
  // The symmetric pair 90° ± δ cancels the mean forward force; δ carries the weight.
  const double weight = m.params.butterfly.mass_kg * m.params.air.gravity_m_s2;
  double lo = 0, hi = 45;
  for (int i = 0; i < 40; ++i) {
    const double d = 0.5 * (lo + hi);
    const double up =
        mean_wing_force(m, 0, physics::deg_to_rad(90 + d), physics::deg_to_rad(90 - d)).up_n;
    (up < weight ? lo : hi) = d;
  }
  return 0.5 * (lo + hi);
}

class Planner {
 public:
  Planner(const physics::FlightParams& params, const ReferencePath& reference,
          const PlanOptions& options, bool planar, const State& start)
      : reference_(reference), options_(options), planar_(planar), state_(start) {
    trial_ = physics::make_flight_model(params, physics::ControlSchedule{{}, 0.0});
    trial_.controls.clear();
    stroke_ = params.stroke;
    gravity_m_s2_ = params.air.gravity_m_s2;
    h_ = params.simulation.time_step_s;
  }

  physics::ControlSchedule run(double end_s, std::int64_t& simulated) {
    std::int64_t beats = 1;
    while (beat_end_s(stroke_, beats - 1) < end_s - 1e-9) ++beats;
    const double delta = hover_delta_deg(trial_);
    Controls u = {90 + delta, 90 - delta, 0, 90 + delta, 90 - delta, 0};
    std::array<double, 3> previous = {u[0], u[1], u[2]};
    physics::ControlSchedule schedule;
    for (std::int64_t j = 0; j < beats; ++j) {
      throw_if_stop_requested();
      u[2] = bank_for_beat(j);
      u[5] = u[2];
      u = search(j, u, previous);
      previous = {u[0], u[1], u[2]};
      schedule.half_strokes.push_back({u[0], committed_bank_deg_});
      schedule.half_strokes.push_back({u[1], u[2]});
      commit(j, u);
      committed_bank_deg_ = u[2];
      if (options_.progress) options_.progress(j + 1, beats);
      // Warm start: the next search begins from the second beat's solution.
      u = {u[3], u[4], u[5], u[3], u[4], u[5]};
    }
    simulated = simulated_half_strokes_;
    const double end = beat_end_s(stroke_, beats - 1);
    schedule.end_s = std::round(end / h_) * h_;
    return schedule;
  }

 private:
  // φ per half-stroke as the beats split them (up 2j, down 2j + 1); a bank is
  // held from a downstroke through the next upstroke (2j + 1, 2j + 2): held from
  // an upstroke, that upstroke's downward wing force would first push the body
  // and its heading the other way (docs/flight-model-3d.md, "Planning a turn").
  void set_rows(std::int64_t j, const Controls& u) {
    const auto need = static_cast<std::size_t>(2 * j + 4);
    if (trial_.controls.size() < need) trial_.controls.resize(need);
    const double bank_before = physics::deg_to_rad(committed_bank_deg_);
    const double bank_j = physics::deg_to_rad(u[2]), bank_next = physics::deg_to_rad(u[5]);
    auto row = [&](std::int64_t k, double phi_deg, double bank_rad) {
      trial_.controls[static_cast<std::size_t>(k)] =
          physics::control_trig(physics::deg_to_rad(phi_deg), bank_rad);
    };
    row(2 * j, u[0], bank_before);
    row(2 * j + 1, u[1], bank_j);
    row(2 * j + 2, u[3], bank_j);
    row(2 * j + 3, u[4], bank_next);
  }

  // Beats j and j+1 from the committed state, at the coarse step.
  std::array<BeatMeans, 2> predict(std::int64_t j, const Controls& u) {
    set_rows(j, u);
    State x = state_;
    double t = static_cast<double>(step_index_) * h_;
    if (t < beat_start_s(stroke_, j) - 1e-12) {  // the deferred step onto the boundary
      x = physics::step(trial_, t, h_, x);
      t = beat_start_s(stroke_, j);
    }
    std::array<BeatMeans, 2> means;
    for (int b = 0; b < 2; ++b) {
      const glm::dvec3 start = body_position_m(x);
      glm::dvec3 integral(0.0);
      const double t0 = t;
      for (int half = 0; half < 2; ++half) {
        const std::int64_t k = 2 * (j + b) + half;
        const double a = physics::half_stroke_start_s(stroke_, k);
        const double e = physics::half_stroke_end_s(stroke_, k);
        if (e <= a) continue;  // half-stroke 0 of a stroke that starts in its downstroke
        const int n =
            std::max(4, static_cast<int>(std::lround(options_.coarse_steps_per_half_stroke *
                                                     (e - a) / (0.5 / stroke_.frequency_hz))));
        const double hc = (e - a) / n;
        for (int i = 0; i < n; ++i) {
          const glm::dvec3 p0 = body_position_m(x);
          x = physics::step(trial_, a + i * hc, hc, x);
          integral += 0.5 * hc * (p0 + body_position_m(x));
        }
        ++simulated_half_strokes_;
        t = e;
      }
      const double span = t - t0;
      means[static_cast<std::size_t>(b)] = {integral / span, (body_position_m(x) - start) / span,
                                            0.5 * (t0 + t), t, x.heading_rad};
    }
    return means;
  }

  // The horizontal axes the residuals and the bank law use: along the
  // reference's direction where it moves, else along the body's heading.
  struct TrackAxes {
    glm::dvec3 along{0, 0, 1}, left{1, 0, 0};
  };
  TrackAxes axes_at(double t_s) const {
    const glm::dvec3 v = reference_.velocity_at(t_s);
    const double speed = std::hypot(v.x, v.z);
    const double psi = speed > kHeadingSpeedM_S ? std::atan2(v.x, v.z) : state_.heading_rad;
    return {{std::sin(psi), 0, std::cos(psi)}, {std::cos(psi), 0, -std::sin(psi)}};
  }

  // Where beat j (the committed beat's error carried forward and decaying over
  // kCorrectionS) should be at its middle, and how fast.
  struct BeatTarget {
    glm::dvec3 position_m, velocity_m_s;
  };
  BeatTarget target_at(double mid_s) const {
    const double decay = std::exp(-(mid_s - last_mid_s) / kCorrectionS);
    return {reference_.position_at(mid_s) + last_error_m * decay,
            reference_.velocity_at(mid_s) + last_velocity_error_m_s * decay -
                last_error_m * decay / kCorrectionS};
  }

  // The residuals of φ's search: each beat's mean position and velocity, vertical
  // and along the track, against its target. The lateral part is the bank's
  // (bank_for_beat), so φ does not fight it.
  std::vector<double> residuals(std::int64_t j, const Controls& u,
                                const std::array<double, 3>& previous) {
    const auto means = predict(j, u);
    std::vector<double> r;
    r.reserve(12);
    for (const BeatMeans& m : means) {
      // Aim to remove the present error over kCorrectionS, not in one beat: a
      // gentler schedule, and no chasing of the wing-beat's own sway.
      const BeatTarget target = target_at(m.mid_s);
      const glm::dvec3 dp = (m.position - target.position_m) / kPositionScaleM;
      const glm::dvec3 dv = (m.velocity - target.velocity_m_s) / kVelocityScaleM_S;
      const glm::dvec3 along = axes_at(m.mid_s).along;
      r.push_back(dp.y);
      r.push_back(glm::dot(dp, along));
      r.push_back(dv.y);
      r.push_back(glm::dot(dv, along));
    }
    const glm::dvec3 v = reference_.velocity_at(means[0].mid_s);
    const double hover = kHeadingSpeedM_S * kHeadingSpeedM_S /
                         (glm::dot(v, v) + kHeadingSpeedM_S * kHeadingSpeedM_S);
    const double scale =
        kPhiChangeScaleCruiseDeg + (kPhiChangeScaleHoverDeg - kPhiChangeScaleCruiseDeg) * hover;
    for (int c = 0; c < 2; ++c) {
      r.push_back((u[c] - previous[c]) / scale);
      r.push_back((u[c + 3] - u[c]) / scale);
    }
    return r;
  }

  // The bank of beat j: a coordinated turn, tan β = a_l / g (docs/flight-model-3d.md),
  // for the reference's own lateral acceleration plus a critically damped pull
  // onto the reference, from the last committed beat's lateral error.
  double bank_for_beat(std::int64_t j) const {
    if (planar_) return 0.0;
    const double mid = beat_end_s(stroke_, j);  // the middle of the bank's hold
    const double period = 1.0 / stroke_.frequency_hz;
    const glm::dvec3 accel =
        (reference_.velocity_at(mid + 0.5 * period) - reference_.velocity_at(mid - 0.5 * period)) /
        period;
    const glm::dvec3 left = axes_at(mid).left;
    // The committed error, carried to this beat's middle at its rate.
    const double ahead = mid - last_mid_s;
    const double error = glm::dot(last_error_m + last_velocity_error_m_s * ahead, left);
    const double rate = glm::dot(last_velocity_error_m_s, left);
    const double wn = kLateralNaturalRad_S;
    const double lateral =
        glm::dot(accel, left) - wn * wn * error - 2 * kLateralDamping * wn * rate;
    const double bank = physics::rad_to_deg(std::atan2(lateral, gravity_m_s2_));
    return std::clamp(bank, -kBankMaxDeg, kBankMaxDeg);
  }

  static double cost(const std::vector<double>& r) {
    double s = 0;
    for (double v : r) s += v * v;
    return s;
  }

  static Controls clamped(Controls u) {
    for (int b = 0; b < 2; ++b) {
      u[3 * b] = std::clamp(u[3 * b], kPhiMinDeg, kPhiMaxDeg);
      u[3 * b + 1] = std::clamp(u[3 * b + 1], kPhiMinDeg, kPhiMaxDeg);
      u[3 * b + 2] = std::clamp(u[3 * b + 2], -kBankMaxDeg, kBankMaxDeg);
    }
    return u;
  }

  // Levenberg-Marquardt from u.
  Controls refine(std::int64_t j, Controls u, const std::array<double, 3>& previous,
                  double& best_cost) {
    std::vector<double> r = residuals(j, u, previous);
    best_cost = cost(r);
    double mu = 1e-2;
    for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
      constexpr double kStepDeg = 0.25;
      std::array<std::vector<double>, 6> jac;
      for (int c = 0; c < 6; ++c) {
        jac[c].assign(r.size(), 0.0);
        if (c % 3 == 2) continue;  // the bank is bank_for_beat's
        Controls v = u;
        v[c] += kStepDeg;
        const std::vector<double> rv = residuals(j, v, previous);
        for (std::size_t i = 0; i < r.size(); ++i) jac[c][i] = (rv[i] - r[i]) / kStepDeg;
      }
      std::array<std::array<double, 6>, 6> a{};
      std::array<double, 6> g{};
      for (int p = 0; p < 6; ++p) {
        for (int q = 0; q < 6; ++q)
          for (std::size_t i = 0; i < r.size(); ++i) a[p][q] += jac[p][i] * jac[q][i];
        for (std::size_t i = 0; i < r.size(); ++i) g[p] += jac[p][i] * r[i];
      }
      bool improved = false;
      for (int attempt = 0; attempt < 6 && !improved; ++attempt) {
        auto m = a;
        std::array<double, 6> rhs;
        for (int p = 0; p < 6; ++p) {
          m[p][p] += mu * (a[p][p] + 1e-9) + 1e-12;
          rhs[p] = -g[p];
        }
        const std::array<double, 6> step = solve(m, rhs);
        const Controls v = clamped([&] {
          Controls w = u;
          for (int c = 0; c < 6; ++c) w[c] += step[c];
          return w;
        }());
        const std::vector<double> rv = residuals(j, v, previous);
        const double cv = cost(rv);
        if (cv < best_cost) {
          double largest = 0;
          for (int c = 0; c < 6; ++c) largest = std::max(largest, std::abs(v[c] - u[c]));
          u = v;
          r = rv;
          best_cost = cv;
          mu = std::max(mu / 3, 1e-6);
          improved = true;
          if (largest < 0.01) return u;
        } else {
          mu *= 4;
        }
      }
      if (!improved) break;
    }
    return u;
  }

  static std::array<double, 6> solve(std::array<std::array<double, 6>, 6> m,
                                     std::array<double, 6> b) {
    // Gaussian elimination with partial pivoting (the matrix is 6 x 6, damped).
    for (int c = 0; c < 6; ++c) {
      int pivot = c;
      for (int r = c + 1; r < 6; ++r)
        if (std::abs(m[r][c]) > std::abs(m[pivot][c])) pivot = r;
      std::swap(m[c], m[pivot]);
      std::swap(b[c], b[pivot]);
      if (std::abs(m[c][c]) < 1e-300) return {};
      for (int r = c + 1; r < 6; ++r) {
        const double f = m[r][c] / m[c][c];
        for (int k = c; k < 6; ++k) m[r][k] -= f * m[c][k];
        b[r] -= f * b[c];
      }
    }
    std::array<double, 6> x{};
    for (int r = 5; r >= 0; --r) {
      double s = b[r];
      for (int k = r + 1; k < 6; ++k) s -= m[r][k] * x[k];
      x[r] = s / m[r][r];
    }
    return x;
  }

  Controls search(std::int64_t j, const Controls& start, const std::array<double, 3>& previous) {
    double best_cost = 0;
    Controls best = refine(j, start, previous, best_cost);
    // A beat-mean miss of more than 3 cm: the warm start sat in a poor basin
    // (cruise and hover are far apart in control space); try others.
    if (best_cost > 9.0 * 4) {
      const double d = hover_delta_deg(trial_);
      for (const auto& guess : {std::array<double, 2>{90 + d, 90 - d}, {12.77, 0.0}, {50, 25}}) {
        Controls u = {guess[0], guess[1], start[2], guess[0], guess[1], start[2]};
        double c = 0;
        u = refine(j, u, previous, c);
        if (c < best_cost) {
          best_cost = c;
          best = u;
        }
      }
    }
    return best;
  }

  // Beat j at the scene's own step, up to the last step whose stages all use
  // committed half-strokes (the step onto the next reversal waits for its controls).
  void commit(std::int64_t j, const Controls& u) {
    set_rows(j, u);
    const std::int64_t last_row = 2 * j + 1;
    const glm::dvec3 start = body_position_m(state_);
    const double t_start = static_cast<double>(step_index_) * h_;
    glm::dvec3 integral(0.0);
    while (true) {
      const double t_end = static_cast<double>(step_index_ + 1) * h_;
      const bool up = physics::stroke_at(stroke_, t_end).omega_rad_s > 0.0;
      if (physics::half_stroke_index(stroke_, t_end, up) > last_row) break;
      const double t = static_cast<double>(step_index_) * h_;
      const glm::dvec3 p0 = body_position_m(state_);
      state_ = physics::step_with(trial_, physics::kinematics_at(trial_, t),
                                  physics::kinematics_at(trial_, t + 0.5 * h_),
                                  physics::kinematics_at(trial_, t_end), h_, state_);
      integral += 0.5 * h_ * (p0 + body_position_m(state_));
      ++step_index_;
    }
    const double t_stop = static_cast<double>(step_index_) * h_;
    const double span = t_stop - t_start;
    simulated_half_strokes_ += 2;
    // A stroke whose phase leaves beat 0 shorter than one step commits no step:
    // the errors stand as they were.
    if (span <= 0.0) return;
    last_mid_s = 0.5 * (t_start + t_stop);
    last_error_m = integral / span - reference_.position_at(last_mid_s);
    last_velocity_error_m_s =
        (body_position_m(state_) - start) / span - reference_.velocity_at(last_mid_s);
  }

  const ReferencePath& reference_;
  PlanOptions options_;
  bool planar_ = false;          // a path in the y-z plane is flown without bank, exactly planar
  glm::dvec3 last_error_m{0.0};  // last committed beat's mean position minus the reference
  glm::dvec3 last_velocity_error_m_s{0.0};
  double last_mid_s = 0;
  FlightModel trial_;
  physics::StrokeParams stroke_;
  double h_ = 0;
  double gravity_m_s2_ = 0;
  double committed_bank_deg_ = 0;  // held by the upstroke of the beat being searched
  State state_{};
  std::int64_t step_index_ = 0;
  std::int64_t simulated_half_strokes_ = 0;
};

}  // namespace

bool planar_path(const physics::FlightParams& params, const PathSpec& path, const State& start) {
  bool planar = start.heading_rad == 0.0;
  for (const Waypoint& w : path.waypoints) planar = planar && w.position_m.x == start.x_m;
  for (const GuideKey& k : path.guide) planar = planar && k.position_m.x == start.x_m;
  // Moving air can blow a flight out of the plane: then the bank must steer.
  return planar && params.air.wind.still();
}

void plan_along_reference(const physics::FlightParams& params, bool planar,
                          const PlanOptions& options, const State& start, Plan& plan) {
  // Past the last waypoint (and its hover), a few beats to settle.
  const double end_s = std::max(plan.reference.end_s + 0.3, options.end_s);
  // In a group, flown past its own path's end (the search looks two beats
  // ahead of the last one); alone, the path's own run-out is left as it is.
  if (options.end_s > plan.reference.end_s + 0.3)
    extend_reference(plan.reference, end_s + 3.0 / params.stroke.frequency_hz);
  Planner planner(params, plan.reference, options, planar, start);
  plan.half_strokes_simulated = 0;
  plan.schedule = planner.run(end_s, plan.half_strokes_simulated);
}

Plan plan_flight(const physics::FlightParams& params, const PathSpec& path,
                 const PlanOptions& options, const State& start) {
  Plan plan;
  const FlightModel model = physics::make_flight_model(params);
  plan.limits = flight_limits(model);
  plan.reference =
      build_reference(path, body_position_m(start), plan.limits, params.air.gravity_m_s2);
  check_wind_against_reference(params.air.wind, plan.reference, plan.limits, path.source);
  plan_along_reference(params, planar_path(params, path, start), options, start, plan);
  return plan;
}

}  // namespace papilio::plan
