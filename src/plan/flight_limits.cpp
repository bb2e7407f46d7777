#include "plan/flight_limits.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "physics/max_speed.h"

namespace papilio::plan {
namespace {

constexpr int kSamplesPerHalf = 32;

// One half-stroke's mean contribution to the beat-mean force (its share of the period).
MeanWingForce half_stroke_mean(const physics::FlightModel& m, double v, double phi, bool up) {
  const auto& s = m.params.stroke;
  const double w = 2.0 * std::numbers::pi * s.frequency_hz;
  MeanWingForce sum;
  for (int i = 0; i < kSamplesPerHalf; ++i) {
    // Phase of the cosine stroke: the upstroke is (-π/2, π/2), the downstroke (π/2, 3π/2).
    const double phase =
        (up ? -0.5 : 0.5) * std::numbers::pi + std::numbers::pi * (i + 0.5) / kSamplesPerHalf;
    const double omega = w * s.amplitude_rad * std::cos(phase);
    const double cos_theta = std::cos(s.amplitude_rad * std::sin(phase));
    const physics::WingForces f = physics::tilted_wing_forces(
        m.wing_coefficient_kg_m, m.params.butterfly.wing_length_m, omega, phi, v);
    sum.up_n += f.fy_n * cos_theta;
    sum.forward_n += f.fz_n * cos_theta;
  }
  return {sum.up_n / (2 * kSamplesPerHalf), sum.forward_n / (2 * kSamplesPerHalf)};
}

}  // namespace

MeanWingForce mean_wing_force(const physics::FlightModel& m, double v, double phi_up,
                              double phi_down) {
  const MeanWingForce a = half_stroke_mean(m, v, phi_up, true);
  const MeanWingForce b = half_stroke_mean(m, v, phi_down, false);
  return {a.up_n + b.up_n, a.forward_n + b.forward_n};
}

SpeedLimits limits_at_speed(const physics::FlightModel& m, double v) {
  std::vector<MeanWingForce> up, down;
  for (int deg = -60; deg <= 150; deg += 2) {
    const double phi = physics::deg_to_rad(deg);
    up.push_back(half_stroke_mean(m, v, phi, true));
    down.push_back(half_stroke_mean(m, v, phi, false));
  }
  const double weight = m.params.butterfly.mass_kg * m.params.air.gravity_m_s2;
  const double drag = m.body_coefficient_kg_m * v * v;
  double best_up = 0, best_forward = -1e9;
  for (const MeanWingForce& a : up) {
    for (const MeanWingForce& b : down) {
      const double lift = a.up_n + b.up_n, thrust = a.forward_n + b.forward_n;
      if (thrust >= drag) best_up = std::max(best_up, lift);
      if (lift >= weight) best_forward = std::max(best_forward, thrust - drag);
    }
  }
  SpeedLimits l;
  l.max_up_force_n = best_up;
  const double ratio = best_up > weight ? weight / best_up : 1.0;
  l.max_bank_rad = std::acos(ratio);
  const double mass = m.params.butterfly.mass_kg;
  l.max_lateral_accel_m_s2 =
      best_up > weight ? std::sqrt(best_up * best_up - weight * weight) / mass : 0.0;
  l.max_climb_m_s = best_up > weight ? std::sqrt((best_up - weight) / m.body_coefficient_kg_m) : 0;
  l.max_forward_accel_m_s2 = std::max(0.0, best_forward / mass);
  return l;
}

SpeedLimits FlightLimits::at(double v) const {
  const double x =
      std::clamp(std::abs(v) / table_step_m_s, 0.0, static_cast<double>(table.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(x), table.size() - 2);
  const double f = x - static_cast<double>(i);
  const SpeedLimits& a = table[i];
  const SpeedLimits& b = table[i + 1];
  auto mix = [f](double p, double q) { return p + (q - p) * f; };
  return {mix(a.max_up_force_n, b.max_up_force_n), mix(a.max_bank_rad, b.max_bank_rad),
          mix(a.max_lateral_accel_m_s2, b.max_lateral_accel_m_s2),
          mix(a.max_climb_m_s, b.max_climb_m_s),
          mix(a.max_forward_accel_m_s2, b.max_forward_accel_m_s2)};
}

FlightLimits flight_limits(const physics::FlightModel& m) {
  FlightLimits l;
  l.max_speed_m_s = physics::max_forward_speed(m).closed_form_m_s;
  l.gravity_m_s2 = m.params.air.gravity_m_s2;
  l.stroke_period_s = 1.0 / m.params.stroke.frequency_hz;
  constexpr int kTableRows = 9;
  l.table_step_m_s = l.max_speed_m_s / (kTableRows - 1);
  for (int i = 0; i < kTableRows; ++i) l.table.push_back(limits_at_speed(m, i * l.table_step_m_s));
  l.hover = l.table.front();
  return l;
}

FlightLimits common_limits(const std::vector<FlightLimits>& each) {
  FlightLimits c = each.at(0);
  auto least = [](SpeedLimits& a, const SpeedLimits& b) {
    a.max_up_force_n = std::min(a.max_up_force_n, b.max_up_force_n);
    a.max_bank_rad = std::min(a.max_bank_rad, b.max_bank_rad);
    a.max_lateral_accel_m_s2 = std::min(a.max_lateral_accel_m_s2, b.max_lateral_accel_m_s2);
    a.max_climb_m_s = std::min(a.max_climb_m_s, b.max_climb_m_s);
    a.max_forward_accel_m_s2 = std::min(a.max_forward_accel_m_s2, b.max_forward_accel_m_s2);
  };
  for (const FlightLimits& l : each) {
    c.max_speed_m_s = std::min(c.max_speed_m_s, l.max_speed_m_s);
    c.stroke_period_s = std::max(c.stroke_period_s, l.stroke_period_s);
  }
  // The table again over [0, the least max speed], each row the least of all.
  const std::size_t rows = c.table.size();
  c.table_step_m_s = c.max_speed_m_s / static_cast<double>(rows - 1);
  for (std::size_t i = 0; i < rows; ++i) {
    const double v = static_cast<double>(i) * c.table_step_m_s;
    c.table[i] = each.front().at(v);
    for (const FlightLimits& l : each) least(c.table[i], l.at(v));
  }
  c.hover = c.table.front();
  return c;
}

}  // namespace papilio::plan
