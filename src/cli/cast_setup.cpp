#include "cli/cast_setup.h"

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "base/input_error.h"
#include "cli/flight_setup.h"
#include "physics/flock.h"
#include "physics/parallel_for.h"
#include "physics/simulation.h"
#include "physics/trim.h"

namespace papilio::cli {
namespace {
// Every member's run in all: ~7 minutes on two cores at most.
constexpr double kMaxFlockSteps = 1e10;
constexpr double kMaxFlockPoseBytes = 4e9;

std::string member_name(std::size_t k) {
  char name[48];
  std::snprintf(name, sizeof name, "flock_%04zu", k);
  return name;
}
}  // namespace

int cast_count(const io::SceneConfig& scene) {
  return scene.instances.empty() ? scene.flock.count : static_cast<int>(scene.instances.size());
}

std::string cast_text(const io::SceneConfig& scene) {
  return scene.instances.empty()
             ? "flock.count " + std::to_string(scene.flock.count)
             : std::to_string(scene.instances.size()) + " [[butterfly_instance]] tables";
}

void check_cast_choice(const io::SceneConfig& scene) {
  if (scene.flock.count > 0 && !scene.instances.empty())
    throw InputError("flock.count = " + std::to_string(scene.flock.count) + " and " +
                     std::to_string(scene.instances.size()) +
                     " [[butterfly_instance]] tables: a scene has a [flock] or instances, not both");
}

physics::FlightModel clip_flight(const io::SceneConfig& scene, const std::string& controls_file) {
  check_cast_choice(scene);
  if (cast_count(scene) == 0) return flight_for(scene, controls_file);
  if (!controls_file.empty() || scene.path)
    throw InputError(cast_text(scene) +
                     ": a flock cruises the paper's flight; --controls and a [path] fly one "
                     "butterfly so far");
  return physics::make_flight_model(scene_flight_params(scene));
}

void check_flock_size(const io::SceneConfig& scene, double poses_per_member) {
  const double count = cast_count(scene);
  // A flock's members share 9 trims and take 2 coarse runs each; an
  // instance's own trim flies up to ~50 runs (a 1° scan over 0-45°, then the
  // bracket's few steps), counted here as 50.
  const double runs_each = scene.instances.empty() ? 1.0 : 51.0;
  const double steps =
      count * runs_each * static_cast<double>(physics::step_count(scene.flight.simulation));
  if (steps > kMaxFlockSteps)
    throw InputError(cast_text(scene) + " x the run's RK4 steps" +
                     (scene.instances.empty() ? "" : " x 51 (each instance's trim)") + " = " +
                     std::to_string(steps) +
                     "; a flock runs at most 1e10 steps in all (lower flock.count or "
                     "simulation.duration_s)");
  const double bytes = count * poses_per_member * static_cast<double>(sizeof(anim::Pose));
  if (bytes > kMaxFlockPoseBytes) {
    std::ostringstream m;
    m << cast_text(scene) << " x the frames' poses = " << count * poses_per_member << " poses, about "
      << bytes / 1e9 << " GB; a flock keeps at most 4 GB of poses (lower flock.count, "
      << "render.fps, render.motion_blur_samples or the --frames range)";
    throw InputError(m.str());
  }
}

namespace {

// [[butterfly_instance]] k: the scene's butterfly with its own parameters and
// phase, trimmed level for them, at its start and heading.
scene::CastMember bake_instance(const io::ButterflyInstance& b, const physics::FlightParams& base,
                                const anim::BakeOptions& options) {
  physics::FlightParams p = base;
  physics::ButterflyParams& butterfly = p.butterfly;
  double scale = 1;
  if (b.wing_length_m) {
    scale = *b.wing_length_m / butterfly.wing_length_m;
    butterfly.wing_length_m = *b.wing_length_m;
    butterfly.planform.span_m *= scale;
  }
  if (b.wing_width_m) {
    for (double& c : butterfly.planform.chord_m) c *= *b.wing_width_m / butterfly.wing_width_m;
    butterfly.wing_width_m = *b.wing_width_m;
  }
  if (b.mass_kg) butterfly.mass_kg = *b.mass_kg;
  if (b.frequency_hz) p.stroke.frequency_hz = *b.frequency_hz;
  p.stroke.phase_rad = 2.0 * std::numbers::pi * b.phase;
  const physics::TrimResult trim = physics::trim_phi_up(p);
  if (!trim.found)
    throw InputError("butterfly_instance '" + b.name + "' has no level flight (" + trim.message +
                     "); change its mass_kg, wing_length_m, wing_width_m or frequency_hz");
  physics::State start;
  start.x_m = b.start_m.x;
  start.y_m = b.start_m.y;
  start.z_m = b.start_m.z;
  start.heading_rad = physics::deg_to_rad(b.heading_deg);
  double phi_deg = trim.phi_up_deg;
  if (physics::make_flight_model(p).moving_air) {
    // The trim flew from the origin along +z; moving air differs from place
    // to place and by heading, so one secant step on its own run, as a
    // flock's member gets (physics/flock.h).
    auto climb = [&](double deg) {
      physics::FlightParams q = p;
      q.stroke.phi_up_rad = physics::deg_to_rad(deg);
      return physics::summarize_flight(physics::make_flight_model(q), start).mean_climb_rate_m_s;
    };
    constexpr double kDeltaDeg = 0.25;
    const double r0 = climb(phi_deg), r1 = climb(phi_deg + kDeltaDeg);
    if (r1 != r0) phi_deg = std::clamp(phi_deg - r0 * kDeltaDeg / (r1 - r0), -90.0, 90.0);
  }
  p.stroke.phi_up_rad = physics::deg_to_rad(phi_deg);
  scene::CastMember m;
  m.name = b.name;
  m.track = anim::bake_track(physics::make_flight_model(p), options, start);
  m.track.path_m = {};
  m.scale = scale;
  return m;
}

}  // namespace

scene::Cast bake_cast(const io::SceneConfig& scene, const physics::FlightModel& flight,
                      const anim::BakeOptions& options) {
  if (cast_count(scene) == 0) return scene::single_cast(anim::bake_track(flight, options));
  const double frames = static_cast<double>(
      (options.last_frame < 0 ? anim::frame_count(flight, options.fps, options.time_scale)
                              : options.last_frame + 1) -
      options.first_frame);
  check_flock_size(scene, frames * (1.0 + std::max(0, options.motion_blur_samples)));
  if (!scene.instances.empty()) {
    const physics::FlightParams base = scene_flight_params(scene);
    std::vector<scene::CastMember> members(scene.instances.size());
    physics::parallel_for(members.size(), 0, [&](std::size_t k) {
      members[k] = bake_instance(scene.instances[k], base, options);
    });
    return scene::flock_cast(std::move(members));
  }
  std::vector<physics::FlockMember> flock =
      physics::make_flock(scene_flight_params(scene), scene.flock);
  physics::trim_flock(flock, scene.flock);
  std::vector<scene::CastMember> members(flock.size());
  physics::parallel_for(flock.size(), 0, [&](std::size_t k) {
    scene::CastMember& m = members[k];
    m.name = member_name(k);
    m.track = anim::bake_track(physics::make_flight_model(flock[k].params), options, flock[k].start);
    m.track.path_m = {};  // a flock draws no trail
    m.scale = flock[k].size;
    m.tint = scene::flock_tint(scene.flock.seed, k, scene.flock_tint_variation);
  });
  return scene::flock_cast(std::move(members));
}

}  // namespace papilio::cli
