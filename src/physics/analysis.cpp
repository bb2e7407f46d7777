#include "physics/analysis.h"

#include <cmath>
#include <numbers>

namespace papilio::physics {

namespace {

ShapeReport report_for(const AirParams& air, WingShape shape, const ChordFunction& chord, double L,
                       double W) {
  ShapeReport r;
  r.shape = shape;
  r.wing_length_m = L;
  r.moments = span_moments(chord, L);
  const double omega = 1.0;  // the coefficients do not depend on ω
  const double alpha = air.density_kg_m3 * air.drag_coefficient * L * W;
  const double v_w = L * omega;
  r.force_coefficient = flap_force_n(air, r.moments, omega) / (alpha * v_w * v_w);
  r.torque_coefficient = flap_torque_n_m(air, r.moments, omega) / (alpha * L * v_w * v_w);
  r.speed_efficiency_kg_m = speed_efficiency_kg_m(air, r.moments, L);
  r.torque_efficiency_per_m = torque_efficiency_per_m(r.moments);
  return r;
}

}  // namespace

std::vector<ShapeReport> analyze_shapes(const AirParams& air, double L, double W) {
  struct Paper {
    WingShape shape;
    double force, torque;
  };
  const Paper paper[] = {{WingShape::narrowing, 1.0 / 24, 1.0 / 40},
                         {WingShape::widening, 1.0 / 8, 1.0 / 10},
                         {WingShape::rectangle, 1.0 / 12, 1.0 / 16}};
  std::vector<ShapeReport> out;
  for (const Paper& p : paper) {
    ShapeReport r = report_for(air, p.shape, chord_function(p.shape, L, W), L, W);
    r.paper_force_coefficient = p.force;
    r.paper_torque_coefficient = p.torque;
    r.area_m2 = 0.5 * W * L;
    out.push_back(r);
  }
  return out;
}

ShapeReport analyze_planform(const AirParams& air, const Planform& planform) {
  const double L = planform.span_m;
  double area = 0;
  for (double c : planform.chord_m) area += c * L / static_cast<double>(planform.chord_m.size());
  ShapeReport r = report_for(air, WingShape::mesh, chord_function(planform), L, 2.0 * area / L);
  r.area_m2 = area;
  return r;
}

std::vector<ForcePoint> force_curves(const FlightModel& m, const std::vector<double>& vzs,
                                     double step) {
  const double omega = mean_angular_speed_rad_s(m.params.stroke);
  const double L = m.params.butterfly.wing_length_m;
  const int n = static_cast<int>(std::floor(std::numbers::pi / step + 1e-9));
  std::vector<ForcePoint> out;
  for (double vz : vzs)
    for (bool up : {true, false})
      for (int i = 0; i <= n; ++i) {
        const double phi = -std::numbers::pi / 2 + i * step;
        const WingForces f =
            tilted_wing_forces(m.wing_coefficient_kg_m, L, up ? omega : -omega, phi, vz);
        out.push_back({vz, up, phi, f.fy_n, f.fz_n});
      }
  return out;
}

}  // namespace papilio::physics
