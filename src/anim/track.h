#pragma once
// The baked animation: one Pose per output frame (DESIGN.md "bake"). Pure data,
// shared by the renderer (through scene/) and the exporters (io/).

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "physics/flight.h"

namespace papilio::anim {

struct Pose {
  double t_s = 0;                   // physics time shown
  glm::dvec3 body_position_m{0.0};  // (x, y, z) in world axes (MODEL.md frame)
  double body_pitch_rad = 0;        // φ, nose-up positive (rotation about +x by -φ)
  double body_heading_rad = 0;      // ψ about +y (0: flying along +z)
  double body_bank_rad = 0;         // β about the heading, left wing down positive
  double wing_theta_rad = 0;        // θ; left wing +θ, right wing -θ about the body's long axis
  physics::State state;             // full physics state at t_s
  physics::ForceSample forces;      // eq. 11's wing forces at t_s
  // Body position averaged over the stroke period before t_s (the wing-beat
  // bob averages out) and the mean velocity over that window; cameras use them.
  glm::dvec3 beat_mean_position_m{0.0};
  glm::dvec3 beat_mean_velocity_m_s{0.0};
};

struct Track {
  double fps = 60;
  double time_scale = 1;  // > 1 slows the clip (slow motion)
  std::int64_t first_frame = 0;
  std::vector<Pose> poses;  // poses[i] is frame first_frame + i
  // Motion blur: shutter_samples[i] holds the sub-frame poses of frame i
  // (empty when blur is off).
  std::vector<std::vector<Pose>> shutter_samples;
  // The body's path at a fixed interval (for trails) from the start to the
  // last frame baked: the trail draws it up to each frame's instant, so any
  // shard of a clip sees the same path at its frames.
  double path_interval_s = 1.0 / 120.0;
  std::vector<glm::dvec3> path_m;
};

// Physics time shown by output frame k: k / (fps * time_scale).
inline double frame_time_s(double fps, double time_scale, std::int64_t frame) {
  return static_cast<double>(frame) / (fps * time_scale);
}

}  // namespace papilio::anim
