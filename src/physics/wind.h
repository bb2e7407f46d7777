#pragma once
// Moving air (MODEL.md §8 "Wind"): the air's velocity u(x, t) at a point. The
// flight equations use the butterfly's velocity minus u at its body wherever
// the paper's velocities are relative to still air (eq. 7's forward speed,
// eq. 10's body drag); u = 0 leaves §1-6 exactly as they are.
//
// u is the sum of four parts, each optional:
// - a constant wind;
// - a time series, linear between its keys and held beyond its ends;
// - gusts, each a "1 - cosine" pulse (the shape aviation's gust loads use):
//   peak · ½ (1 - cos(2π (t - start) / duration)) within its duration;
// - turbulence: a divergence-free field, the curl of a random vector
//   potential (curl noise, Bridson et al. 2007) made of Fourier modes, seeded.

#include <cstdint>
#include <vector>

namespace papilio::physics {

struct AirVelocity {
  double x_m_s = 0, y_m_s = 0, z_m_s = 0;
};

struct WindKey {
  double t_s = 0;
  AirVelocity wind;
};

struct Gust {
  double start_s = 0;
  double duration_s = 1;
  AirVelocity peak;
};

// One Fourier mode of the turbulence: velocity a cos(k·x - ω t + phase), with
// a ⊥ k, which is the curl of the potential (a × k) / |k|² sin(k·x - ω t + phase).
struct TurbulenceMode {
  double kx = 0, ky = 0, kz = 0;  // wave vector, rad/m
  double ax = 0, ay = 0, az = 0;  // amplitude, m/s, perpendicular to k
  double omega_rad_s = 0;
  double phase_rad = 0;
};

struct TurbulenceParams {
  double intensity_m_s = 0;   // RMS of each velocity component
  double length_scale_m = 1;  // the eddies' size: wavelengths within [½, 2] of it
  std::uint64_t seed = 1;
};

inline constexpr int kTurbulenceModes = 32;

// kTurbulenceModes modes, the same for the same parameters on every machine
// (a splitmix64 stream, no <random> distribution). Directions are uniform on
// the sphere, amplitudes scaled so each component's RMS is the intensity, and
// each mode turns over in time at ω = intensity · |k| (an eddy's own time).
std::vector<TurbulenceMode> make_turbulence(const TurbulenceParams& p);

struct WindField {
  AirVelocity constant;
  std::vector<WindKey> series;  // sorted by time, strictly increasing
  std::vector<Gust> gusts;
  TurbulenceParams turbulence_params;      // what `turbulence` is made from
  std::vector<TurbulenceMode> turbulence;  // make_turbulence(turbulence_params)

  bool still() const {
    return constant.x_m_s == 0 && constant.y_m_s == 0 && constant.z_m_s == 0 && series.empty() &&
           gusts.empty() && turbulence.empty();
  }
  // Only the constant part: the same everywhere at every time.
  bool uniform() const { return series.empty() && gusts.empty() && turbulence.empty(); }
};

AirVelocity wind_at(const WindField& w, double x_m, double y_m, double z_m, double t_s);

}  // namespace papilio::physics
