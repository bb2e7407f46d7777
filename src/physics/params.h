#pragma once
// Fixed parameters of a flight (MODEL.md "Parameters and defaults").
// Plain structs, SI units inside; degrees appear only in the scene file.

#include <numbers>
#include <vector>

#include "physics/wind.h"

namespace papilio::physics {

enum class WingShape { narrowing, widening, rectangle, mesh };

// A measured planform (WingShape::mesh, scene/wing_planform.h): the chord at
// the centres of equal cells over [0, span], linear between them, falling to
// the first and last value at the ends.
struct Planform {
  double span_m = 0;
  std::vector<double> chord_m;
};

struct AirParams {
  double density_kg_m3 = 1.28;
  double drag_coefficient = 2.2;
  double gravity_m_s2 = 9.8;
  WindField wind;  // still air by default (MODEL.md §8 "Wind")
};

struct ButterflyParams {
  double mass_kg = 0.319e-3;
  double wing_length_m = 0.055;
  double wing_width_m = 0.05;
  WingShape wing_shape = WingShape::widening;
  // WingShape::mesh: the model's own, measured when the flight is set up
  // (clip/flight.h); wing_length_m is then its span.
  Planform planform;
  double body_area_m2 = 1.0e-4;
  // v_s of the heading equation (docs/flight-model-3d.md): below this forward speed a
  // bank turns the heading ever more slowly, so a hover has no singular turn rate.
  double heading_speed_scale_m_s = 0.2;
  // τ of the heading equation: the body turns into its air velocity (a weathervane,
  // the hindwings' tails behind the centre) within about a half-stroke.
  double heading_alignment_time_s = 0.05;
};

constexpr double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

struct StrokeParams {
  double frequency_hz = 10.0;
  double amplitude_rad = std::numbers::pi / 2.0;
  double phi_up_rad = deg_to_rad(12.77);
  double phi_down_rad = 0.0;
  // θ(t) = Θ sin(2π f t + phase): a flock's butterflies do not beat in sync.
  // 0 is the paper's stroke; a control schedule needs 0 (its half-strokes
  // are timed from the paper's reversals).
  double phase_rad = 0.0;
};

// The most RK4 steps one flight may take: the default run is 240,000 steps
// (20 ms); 1e9 is about 80 s. Scenes and control schedules are checked against it.
inline constexpr double kMaxSimulationSteps = 1e9;

struct SimulationParams {
  double duration_s = 20.0;
  double time_step_s = 1.0 / 12000.0;
};

struct FlightParams {
  AirParams air;
  ButterflyParams butterfly;
  StrokeParams stroke;
  SimulationParams simulation;
};

// The paper's swallowtail (MODEL.md table); equal to the embedded default scene.
inline FlightParams paper_defaults() { return FlightParams{}; }

}  // namespace papilio::physics
