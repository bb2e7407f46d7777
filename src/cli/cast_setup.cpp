#include "cli/cast_setup.h"

#include <cstdio>
#include <sstream>

#include "base/input_error.h"
#include "cli/flight_setup.h"
#include "physics/flock.h"
#include "physics/parallel_for.h"
#include "physics/simulation.h"

namespace papilio::cli {
namespace {
// Every member's run in all: ~7 minutes on two cores at most.
constexpr double kMaxFlockSteps = 1e10;
constexpr double kMaxFlockPoseBytes = 4e9;

std::string member_name(std::size_t k) {
  char name[16];
  std::snprintf(name, sizeof name, "flock_%04zu", k);
  return name;
}
}  // namespace

physics::FlightModel clip_flight(const io::SceneConfig& scene, const std::string& controls_file) {
  if (scene.flock.count == 0) return flight_for(scene, controls_file);
  if (!controls_file.empty() || scene.path)
    throw InputError("flock.count = " + std::to_string(scene.flock.count) +
                     ": a flock cruises the paper's flight; --controls and a [path] fly one "
                     "butterfly so far (set flock.count = 0)");
  return physics::make_flight_model(scene_flight_params(scene));
}

void check_flock_size(const io::SceneConfig& scene, double poses_per_member) {
  const double count = scene.flock.count;
  const double steps = count * static_cast<double>(physics::step_count(scene.flight.simulation));
  if (steps > kMaxFlockSteps)
    throw InputError("flock.count x the run's RK4 steps = " + std::to_string(steps) +
                     "; a flock runs at most 1e10 steps in all (lower flock.count or "
                     "simulation.duration_s)");
  const double bytes = count * poses_per_member * static_cast<double>(sizeof(anim::Pose));
  if (bytes > kMaxFlockPoseBytes) {
    std::ostringstream m;
    m << "flock.count x the frames' poses = " << count * poses_per_member << " poses, about "
      << bytes / 1e9 << " GB; a flock keeps at most 4 GB of poses (lower flock.count, "
      << "render.fps, render.motion_blur_samples or the --frames range)";
    throw InputError(m.str());
  }
}

scene::Cast bake_cast(const io::SceneConfig& scene, const physics::FlightModel& flight,
                      const anim::BakeOptions& options) {
  if (scene.flock.count == 0) return scene::single_cast(anim::bake_track(flight, options));
  const double frames = static_cast<double>(
      (options.last_frame < 0 ? anim::frame_count(flight, options.fps, options.time_scale)
                              : options.last_frame + 1) -
      options.first_frame);
  check_flock_size(scene, frames * (1.0 + std::max(0, options.motion_blur_samples)));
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
