#include "anim/bake.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "base/input_error.h"
#include "physics/simulation.h"

namespace papilio::anim {
namespace {

using physics::State;

Pose pose_at(const physics::FlightModel& m, double t, const State& x, double smoothing_s) {
  Pose p;
  p.t_s = t;
  p.state = x;
  p.forces = physics::forces_at(m, t, x);
  p.body_position_m = {x.x_m, x.y_m, x.z_m};
  p.body_pitch_rad = rendered_pitch_rad(m, t, smoothing_s);
  p.body_heading_rad = x.heading_rad;
  p.body_bank_rad = p.forces.stroke.bank_rad;
  p.wing_theta_rad = p.forces.stroke.theta_rad;
  return p;
}

}  // namespace

std::int64_t frame_count(const physics::FlightModel& m, double fps, double time_scale) {
  const double frames = m.params.simulation.duration_s * fps * time_scale;
  return static_cast<std::int64_t>(std::floor(frames + 1e-9)) + 1;
}

double rendered_pitch_rad(const physics::FlightModel& m, double t, double smoothing_s) {
  if (smoothing_s <= 0) return physics::kinematics_at(m, t).stroke.phi_rad;
  // Box filter: the mean of the two-valued φ over [t - w/2, t + w/2] (midpoint rule).
  constexpr int samples = 64;
  double sum = 0;
  for (int i = 0; i < samples; ++i) {
    const double ti = t + smoothing_s * ((i + 0.5) / samples - 0.5);
    sum += physics::kinematics_at(m, ti).stroke.phi_rad;
  }
  return sum / samples;
}

namespace {

// A time to sample and the pose it fills, keyed by the RK4 step it falls in.
struct Target {
  double t_s;
  Pose* pose;
};
using TargetsByStep = std::multimap<std::int64_t, Target>;

// The body's position and its running trapezoid integral at the steps that
// bound a pose's beat window (two a pose), so the mean over the window is
// O(1) and memory follows the poses asked for, not the length of the run.
struct StepPositions {
  std::vector<std::int64_t> steps;  // ascending, each once
  std::vector<glm::dvec3> position;
  std::vector<glm::dvec3> prefix;
  std::size_t index_of(std::int64_t step) const {
    return static_cast<std::size_t>(std::lower_bound(steps.begin(), steps.end(), step) -
                                    steps.begin());
  }
};

// The steps of the stroke period before time t (the beat window of add_beat_mean).
std::pair<std::int64_t, std::int64_t> beat_window(const physics::FlightModel& m, double t_s) {
  const double h = m.params.simulation.time_step_s;
  const std::int64_t steps = physics::step_count(m.params.simulation);
  const double period_s = 1.0 / m.params.stroke.frequency_hz;
  const std::int64_t i1 = std::min(steps, static_cast<std::int64_t>(std::floor(t_s / h + 1e-9)));
  const std::int64_t i0 = std::max<std::int64_t>(0, i1 - std::llround(period_s / h));
  return {i0, i1};
}

// Every frame time, and each frame's shutter sub-times when blur is on.
TargetsByStep schedule_samples(const physics::FlightModel& m, const BakeOptions& o, Track& track) {
  const double h = m.params.simulation.time_step_s;
  const double duration = m.params.simulation.duration_s;
  const int blur = o.motion_blur_samples > 1 ? o.motion_blur_samples : 0;
  TargetsByStep targets;
  auto want = [&](double t, Pose* pose) {
    t = std::clamp(t, 0.0, duration);
    const auto step = std::min(static_cast<std::int64_t>(std::floor(t / h + 1e-9)),
                               physics::step_count(m.params.simulation));
    targets.insert({step, {t, pose}});
  };
  const double frame_interval_s = 1.0 / (o.fps * o.time_scale);
  for (std::size_t i = 0; i < track.poses.size(); ++i) {
    const double t =
        frame_time_s(o.fps, o.time_scale, o.first_frame + static_cast<std::int64_t>(i));
    want(t, &track.poses[i]);
    for (int j = 0; j < blur; ++j) {
      const double offset = ((j + 0.5) / blur - 0.5) * o.shutter_fraction * frame_interval_s;
      want(t + offset, &track.shutter_samples[i][static_cast<std::size_t>(j)]);
    }
  }
  return targets;
}

// One run of the physics fills every target, the trail's path and the
// positions at the beat windows' ends.
StepPositions run_and_sample(const physics::FlightModel& m, const BakeOptions& o,
                             const TargetsByStep& targets, const State& start,
                             const physics::StateObserver& also, Track& track) {
  const double h = m.params.simulation.time_step_s;
  StepPositions s;
  for (const auto& [step, target] : targets) {
    const auto [i0, i1] = beat_window(m, target.t_s);
    s.steps.push_back(i0);
    s.steps.push_back(i1);
  }
  std::sort(s.steps.begin(), s.steps.end());
  s.steps.erase(std::unique(s.steps.begin(), s.steps.end()), s.steps.end());
  s.position.resize(s.steps.size());
  s.prefix.resize(s.steps.size());
  const auto path_stride = std::max<std::int64_t>(1, std::llround(track.path_interval_s / h));
  track.path_interval_s = static_cast<double>(path_stride) * h;
  glm::dvec3 previous(0.0), prefix(0.0);
  std::size_t next = 0;  // the next of s.steps to record
  auto sample = [&](std::int64_t i, double t_step, const State& x) {
    if (also) also(t_step, x);
    const glm::dvec3 position{x.x_m, x.y_m, x.z_m};
    prefix = i == 0 ? glm::dvec3(0.0) : prefix + 0.5 * h * (previous + position);
    previous = position;
    if (next < s.steps.size() && s.steps[next] == i) {
      s.position[next] = position;
      s.prefix[next] = prefix;
      ++next;
    }
    if (i % path_stride == 0) track.path_m.push_back({x.x_m, x.y_m, x.z_m});
    for (auto [it, end] = targets.equal_range(i); it != end; ++it) {
      const double dt = it->second.t_s - t_step;
      const State at = std::abs(dt) < 1e-12 ? x : physics::step(m, t_step, dt, x);
      *it->second.pose = pose_at(m, it->second.t_s, at, o.pitch_smoothing_s);
    }
  };
  // Flown only as far as the last pose asked needs: a pose, its beat window
  // and the trail up to it all lie at or before its step, and the steps
  // flown are the same as in the whole run's (a farm's first chunk need not
  // fly the clip to its end).
  physics::run_flight(m, sample, start, targets.empty() ? 0 : targets.rbegin()->first);
  return s;
}

// The mean position and velocity over the stroke period before the pose (cameras use them).
void add_beat_mean(const physics::FlightModel& m, const StepPositions& s, Pose& p) {
  const double h = m.params.simulation.time_step_s;
  const auto [i0, i1] = beat_window(m, p.t_s);
  if (i1 == i0) {
    p.beat_mean_position_m = p.body_position_m;
    return;
  }
  const std::size_t a = s.index_of(i0), b = s.index_of(i1);
  const double span = static_cast<double>(i1 - i0) * h;
  p.beat_mean_position_m = (s.prefix[b] - s.prefix[a]) / span;
  p.beat_mean_velocity_m_s = (s.position[b] - s.position[a]) / span;
}

}  // namespace

Track bake_track(const physics::FlightModel& m, const BakeOptions& o, const State& start,
                 const physics::StateObserver& also) {
  // Stage 1: check the range. fps and time_scale are preconditions: the
  // scene's keys (render.fps, render.time_scale) are checked where they are read.
  if (!(o.fps > 0) || !std::isfinite(o.fps))
    throw std::invalid_argument("bake_track: fps must be finite and > 0, got " +
                                std::to_string(o.fps));
  if (!(o.time_scale > 0) || !std::isfinite(o.time_scale))
    throw std::invalid_argument("bake_track: time_scale must be finite and > 0, got " +
                                std::to_string(o.time_scale));
  const std::int64_t total = frame_count(m, o.fps, o.time_scale);
  const std::int64_t last = o.last_frame < 0 ? total - 1 : o.last_frame;
  if (o.first_frame < 0 || last < o.first_frame || last >= total)
    throw InputError("frame range " + std::to_string(o.first_frame) + "-" + std::to_string(last) +
                     " is outside the clip's frames 0-" + std::to_string(total - 1));

  // Stage 2: room for every pose, and when each is to be sampled.
  Track track;
  track.fps = o.fps;
  track.time_scale = o.time_scale;
  track.first_frame = o.first_frame;
  const std::size_t n = static_cast<std::size_t>(last - o.first_frame + 1);
  track.poses.resize(n);
  const int blur = o.motion_blur_samples > 1 ? o.motion_blur_samples : 0;
  if (blur) track.shutter_samples.assign(n, std::vector<Pose>(static_cast<std::size_t>(blur)));
  const TargetsByStep targets = schedule_samples(m, o, track);

  // Stage 3: one physics run fills them.
  const StepPositions positions = run_and_sample(m, o, targets, start, also, track);

  // Stage 4: the stroke-period means the cameras follow.
  for (Pose& p : track.poses) add_beat_mean(m, positions, p);
  for (auto& frame : track.shutter_samples)
    for (Pose& p : frame) add_beat_mean(m, positions, p);
  return track;
}

}  // namespace papilio::anim
