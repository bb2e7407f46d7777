#include "physics/wind.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "physics/seeded_random.h"

namespace papilio::physics {
namespace {

using SplitMix = SeededRandom;

struct Unit {
  double x, y, z;
};

Unit on_sphere(SplitMix& r) {
  const double cz = 2.0 * r.uniform() - 1.0;
  const double a = 2.0 * std::numbers::pi * r.uniform();
  const double s = std::sqrt(std::max(0.0, 1.0 - cz * cz));
  return {s * std::cos(a), s * std::sin(a), cz};
}

Unit cross(const Unit& a, const Unit& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

double pulse(const Gust& g, double t) {
  const double s = (t - g.start_s) / g.duration_s;
  if (s <= 0.0 || s >= 1.0) return 0.0;
  return 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * s));
}

AirVelocity series_at(const std::vector<WindKey>& keys, double t) {
  if (t <= keys.front().t_s) return keys.front().wind;
  if (t >= keys.back().t_s) return keys.back().wind;
  const auto after = std::upper_bound(keys.begin(), keys.end(), t,
                                      [](double v, const WindKey& k) { return v < k.t_s; });
  const WindKey& b = *after;
  const WindKey& a = *(after - 1);
  const double s = (t - a.t_s) / (b.t_s - a.t_s);
  return {a.wind.x_m_s + s * (b.wind.x_m_s - a.wind.x_m_s),
          a.wind.y_m_s + s * (b.wind.y_m_s - a.wind.y_m_s),
          a.wind.z_m_s + s * (b.wind.z_m_s - a.wind.z_m_s)};
}

}  // namespace

std::vector<TurbulenceMode> make_turbulence(const TurbulenceParams& p) {
  std::vector<TurbulenceMode> modes;
  if (p.intensity_m_s <= 0.0) return modes;
  SplitMix r(p.seed);
  // Each mode adds A²/2 · E[â_j²] = A²/6 to a component's mean square.
  const double amplitude = p.intensity_m_s * std::sqrt(6.0 / kTurbulenceModes);
  for (int i = 0; i < kTurbulenceModes; ++i) {
    const Unit k_dir = on_sphere(r);
    // Wavelength log-uniform in [½, 2] length scales.
    const double wavelength_m = p.length_scale_m * std::exp2(2.0 * r.uniform() - 1.0);
    const double k = 2.0 * std::numbers::pi / wavelength_m;
    // A direction perpendicular to k, uniform around it: k̂ × (random unit),
    // drawn again in the (measure-zero) case that the two are parallel.
    Unit a_dir{0, 0, 0};
    double n = 0;
    while (n < 1e-9) {
      a_dir = cross(k_dir, on_sphere(r));
      n = std::sqrt(a_dir.x * a_dir.x + a_dir.y * a_dir.y + a_dir.z * a_dir.z);
    }
    a_dir = {a_dir.x / n, a_dir.y / n, a_dir.z / n};
    TurbulenceMode m;
    m.kx = k * k_dir.x;
    m.ky = k * k_dir.y;
    m.kz = k * k_dir.z;
    m.ax = amplitude * a_dir.x;
    m.ay = amplitude * a_dir.y;
    m.az = amplitude * a_dir.z;
    m.omega_rad_s = p.intensity_m_s * k;
    m.phase_rad = 2.0 * std::numbers::pi * r.uniform();
    modes.push_back(m);
  }
  return modes;
}

AirVelocity wind_at(const WindField& w, double x_m, double y_m, double z_m, double t_s) {
  AirVelocity u = w.constant;
  if (!w.series.empty()) {
    const AirVelocity s = series_at(w.series, t_s);
    u.x_m_s += s.x_m_s;
    u.y_m_s += s.y_m_s;
    u.z_m_s += s.z_m_s;
  }
  for (const Gust& g : w.gusts) {
    const double f = pulse(g, t_s);
    u.x_m_s += f * g.peak.x_m_s;
    u.y_m_s += f * g.peak.y_m_s;
    u.z_m_s += f * g.peak.z_m_s;
  }
  for (const TurbulenceMode& m : w.turbulence) {
    const double c =
        std::cos(m.kx * x_m + m.ky * y_m + m.kz * z_m - m.omega_rad_s * t_s + m.phase_rad);
    u.x_m_s += m.ax * c;
    u.y_m_s += m.ay * c;
    u.z_m_s += m.az * c;
  }
  return u;
}

}  // namespace papilio::physics
