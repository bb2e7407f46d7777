#pragma once
// Baking a physics run into a Track of Poses at the output frame rate.
// Frame k shows physics time k / (fps * time_scale) exactly: where that time is
// a whole number of steps the step's state is used; otherwise one partial RK4
// step from the step before reaches it, which keeps the integrator's 4th order.

#include <cstdint>

#include "anim/track.h"
#include "physics/simulation.h"

namespace papilio::anim {

struct BakeOptions {
  double fps = 60;
  double time_scale = 1;  // 4 plays the flight four times slower
  std::int64_t first_frame = 0;
  std::int64_t last_frame = -1;   // inclusive; -1 = the run's last frame
  int motion_blur_samples = 0;    // 0 or 1: off; N: N poses across the shutter
  double shutter_fraction = 0.5;  // of a frame interval, centred on the frame time
  double pitch_smoothing_s = 0;   // 0: φ switches sharply, as in the physics
};

// Number of frames in the whole run: frames 0 .. floor(duration * fps * time_scale).
std::int64_t frame_count(const physics::FlightModel& m, double fps, double time_scale);

// `start`: where the run begins (a flock's member starts scattered).
// The run is flown as far as the last frame asked needs (its shutter
// included), no further. `also` rides along it, at every RK4 step flown.
Track bake_track(const physics::FlightModel& m, const BakeOptions& options,
                 const physics::State& start = physics::State{},
                 const physics::StateObserver& also = {});

// φ as rendered: the physics' φ, or its mean over a window centred on t.
double rendered_pitch_rad(const physics::FlightModel& m, double t_s, double smoothing_s);

}  // namespace papilio::anim
