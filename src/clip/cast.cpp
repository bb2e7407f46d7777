#include "clip/cast.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>

#include "base/input_error.h"
#include "base/number_text.h"
#include "base/stop_request.h"
#include "clip/cruiser_watch.h"
#include "clip/flight.h"
#include "clip/progress.h"
#include "clip/scene_set.h"
#include "physics/flock.h"
#include "physics/parallel_for.h"
#include "physics/simulation.h"
#include "physics/trim.h"
#include "plan/body_position.h"
#include "plan/clearance.h"
#include "plan/group_planner.h"
#include "plan/route.h"
#include "scene/wing_planform.h"

namespace papilio::clip {
namespace {

bool any_path(const std::vector<plan::GroupMember>& members) {
  for (const plan::GroupMember& m : members)
    if (m.path) return true;
  return false;
}

// Every member's run in all: ~7 minutes on two cores at most.
constexpr double kMaxFlockSteps = 1e10;
constexpr double kMaxFlockPoseBytes = 4e9;

}  // namespace

std::string flock_member_name(std::size_t k) {
  char name[48];
  std::snprintf(name, sizeof name, "flock_%04zu", k);
  return name;
}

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
    throw InputError(
        "flock.count = " + std::to_string(scene.flock.count) + " and " +
        std::to_string(scene.instances.size()) +
        " [[butterfly_instance]] tables: a scene has a [flock] or instances, not both");
}

CastSetup set_up_cast(const io::SceneConfig& scene, const BoundModel* bound, const SceneSet* set) {
  CastSetup s;
  s.base = scene_flight_params(scene, bound);
  s.members = cast_members(scene, s.base, &s.scales, bound);
  // Every member flies until the latest path's end (each planned flight settles after it).
  s.end_s = plan::group_end_s(s.members, s.base.simulation.duration_s);
  // Members on a path are routed and planned clear of it; cruisers are watched (cruiser_watch.h).
  std::optional<BoundModel> loaded;
  const BoundModel& model = bound ? *bound : loaded.emplace(load_bound_model(scene));
  s.world = scene_world(scene, set);
  for (std::size_t k = 0; k < s.members.size(); ++k) {
    const scene::ModelBinding* binding = &model.binding;
    if (k < scene.instances.size() && !scene.instances[k].model_file.empty())
      if (const auto* own = model.own_binding(instance_model_path(scene, scene.instances[k])))
        binding = own;
    s.reach_m.push_back(butterfly_reach_m(
        model.model, *binding, s.members[k].params.butterfly.wing_length_m, s.scales[k]));
  }
  return s;
}

physics::FlightModel clip_flight(const io::SceneConfig& scene, const std::string& controls_file,
                                 const BoundModel* bound, std::optional<CastSetup>* cast,
                                 bool quiet, bool allow_misses, const SceneSet* set) {
  if (cast) cast->reset();
  check_cast_choice(scene);
  if (cast_count(scene) == 0)
    return flight_for(scene, controls_file, bound, quiet, allow_misses, set);
  if (!controls_file.empty())
    throw InputError(cast_text(scene) +
                     ": --controls replays one butterfly's schedule; a flock is planned from "
                     "its [path] or cruises");
  CastSetup setup = set_up_cast(scene, bound, set);
  setup.allow_misses = allow_misses;
  physics::FlightParams p = setup.base;
  p.simulation.duration_s = setup.end_s;
  if (cast) *cast = std::move(setup);
  return physics::make_flight_model(p);
}

void check_flock_size(const io::SceneConfig& scene, double poses_per_member, double duration_s) {
  const double count = cast_count(scene);
  // A flock's members share 9 trims and take 2 coarse runs each; an
  // instance's own trim flies up to ~50 runs (a 1° scan over 0-45°, then the
  // bracket's few steps), counted here as 50. Planning a path costs about 4
  // runs (measured: a 7 s path planned in 65 ms, its replay in 17 ms), counted as 8.
  double runs_each = scene.path ? 8.0 : 1.0;
  if (!scene.instances.empty()) {
    runs_each = 8.0;
    for (const io::ButterflyInstance& b : scene.instances)
      if (!b.scene_path && !b.own_path) runs_each = 51.0;
  }
  const double steps =
      count * runs_each * std::ceil(duration_s / scene.flight.simulation.time_step_s);
  if (steps > kMaxFlockSteps)
    throw InputError(
        cast_text(scene) + " x the flight's RK4 steps (" + message_number(duration_s) + " s)" +
        (runs_each > 1
             ? " x " + std::to_string(static_cast<int>(runs_each)) + " (each one's trim or plan)"
             : "") +
        " = " + message_number(steps) +
        "; a flock runs at most 1e10 steps in all (lower flock.count, "
        "simulation.duration_s or the path's length)");
  const double bytes = count * poses_per_member * static_cast<double>(sizeof(anim::Pose));
  if (bytes > kMaxFlockPoseBytes) {
    std::ostringstream m;
    m << cast_text(scene) << " x the frames' poses = " << count * poses_per_member
      << " poses, about " << bytes / 1e9
      << " GB; a flock keeps at most 4 GB of poses (lower flock.count, "
      << "render.fps, render.motion_blur_samples or the --frames range)";
    throw InputError(m.str());
  }
}

namespace {

// The scene's [path] moved by `by` (a flock member's or instance's start).
plan::PathSpec shifted(plan::PathSpec path, const glm::dvec3& by) {
  for (plan::Waypoint& w : path.waypoints) w.position_m += by;
  for (plan::GuideKey& k : path.guide) k.position_m += by;
  return path;
}

physics::State start_at(const glm::dvec3& p, double heading_deg) {
  physics::State start;
  start.x_m = p.x;
  start.y_m = p.y;
  start.z_m = p.z;
  start.heading_rad = physics::deg_to_rad(heading_deg);
  return start;
}

// [[butterfly_instance]] b's parameters: the scene's butterfly with its own
// size, mass, frequency and phase (φ_up still the scene's).
// Each model file's own planform, measured once (~0.1 s each).
using PlanformCache = std::map<std::filesystem::path, physics::Planform>;

physics::FlightParams instance_params(const io::SceneConfig& scene, const io::ButterflyInstance& b,
                                      const physics::FlightParams& base, double& scale,
                                      PlanformCache& planforms, const BoundModel* bound) {
  physics::FlightParams p = base;
  physics::ButterflyParams& butterfly = p.butterfly;
  scale = 1;
  if (butterfly.wing_shape == physics::WingShape::mesh && !b.model_file.empty()) {
    // Its own wings (MODEL.md §8 "Planform"), as scene_flight_params measures the scene's.
    const std::filesystem::path file = instance_model_path(scene, b);
    auto found = planforms.find(file);
    if (found == planforms.end()) {
      throw_if_stop_requested();
      // The clip's model holds it already (bound_model.h); else it is loaded here.
      const scene::ModelBinding* merged = bound ? bound->own_binding(file) : nullptr;
      std::optional<BoundModel> own;
      if (!merged) own = load_model_file(scene, file);
      found =
          planforms
              .emplace(file, merged ? scene::measure_wing_planforms(bound->model, *merged).mean
                                    : scene::measure_wing_planforms(own->model, own->binding).mean)
              .first;
    }
    butterfly.planform = found->second;
    butterfly.wing_length_m = butterfly.planform.span_m;
  }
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
  return p;
}

// A cruising instance's φ_up for level flight from its own start and heading.
void trim_instance(const std::string& name, const physics::State& start, physics::FlightParams& p) {
  const physics::TrimResult trim = physics::trim_phi_up(p);
  if (!trim.found)
    throw InputError("butterfly_instance '" + name + "' has no level flight (" + trim.message +
                     "); change its mass_kg, wing_length_m, wing_width_m or frequency_hz");
  double phi_deg = trim.phi_up_deg;
  // The trim flew from the origin along +z; moving air differs from place
  // to place and by heading, so one secant step on its own run, as a
  // flock's member gets (physics/flock.h).
  if (physics::make_flight_model(p).moving_air)
    phi_deg = physics::secant_phi_up_deg(p, start, phi_deg);
  p.stroke.phi_up_rad = physics::deg_to_rad(phi_deg);
}

// Members on the scene's shared path fly it on one clock: its reference is
// timed by what all of `timing` can fly (~20 ms each), so each keeps its
// offset from the others.
void share_clock(std::vector<plan::GroupMember>& members, const std::vector<bool>& shared,
                 const std::vector<physics::FlightParams>& timing) {
  if (timing.empty()) return;
  std::vector<plan::FlightLimits> each(timing.size());
  physics::parallel_for(timing.size(), 0, [&](std::size_t k) {
    throw_if_stop_requested();
    each[k] = plan::flight_limits(physics::make_flight_model(timing[k]));
  });
  const plan::FlightLimits common = plan::common_limits(each);
  for (std::size_t k = 0; k < members.size(); ++k)
    if (shared[k]) {
      members[k].limits = common;
      members[k].clock = 0;
    }
}

// The members flying the scene's shared path on one clock (each the path
// shifted by its start), as one body for routing: the path shifted to their
// mean offset, and the ball about it that holds every member's reach.
struct SharedRoute {
  std::vector<std::size_t> members;
  std::vector<glm::dvec3> offsets_m;  // each member's path from `path`
  plan::PathSpec path;
  glm::dvec3 start_m{0.0};
  double reach_m = 0;
};

SharedRoute share_route(const std::vector<plan::GroupMember>& members, const CastSetup& setup) {
  SharedRoute r;
  if (!setup.world) return r;
  for (std::size_t k = 0; k < members.size(); ++k)
    if (members[k].path && members[k].clock == 0 && members[k].path->guide.empty() &&
        !members[k].path->waypoints.empty())
      r.members.push_back(k);
  if (r.members.empty()) return r;
  const plan::PathSpec& first = *members[r.members[0]].path;
  glm::dvec3 mean(0.0);
  for (std::size_t k : r.members) {
    r.offsets_m.push_back(members[k].path->waypoints[0].position_m - first.waypoints[0].position_m);
    mean += r.offsets_m.back();
  }
  mean /= static_cast<double>(r.members.size());
  for (std::size_t i = 0; i < r.members.size(); ++i) {
    r.offsets_m[i] -= mean;
    r.reach_m = std::max(r.reach_m, glm::length(r.offsets_m[i]) + setup.reach_m[r.members[i]]);
  }
  r.path = shifted(first, mean);
  r.path.source =
      first.source + ", as its " + std::to_string(r.members.size()) + " members fly it together";
  r.start_m = plan::body_position_m(members[r.members[0]].start) + mean;
  return r;
}

}  // namespace

std::vector<plan::GroupMember> cast_members(const io::SceneConfig& scene,
                                            const physics::FlightParams& base,
                                            std::vector<double>* scales, const BoundModel* bound) {
  std::vector<plan::GroupMember> members;
  std::optional<plan::PathSpec> shared;
  if (scene.path) shared = scene_path_spec(scene);
  std::vector<bool> on_shared;
  PlanformCache planforms;
  if (!scene.instances.empty()) {
    bool shared_flown = false;
    for (const io::ButterflyInstance& b : scene.instances) {
      plan::GroupMember m;
      m.name = b.name;
      double scale = 1;
      m.params = instance_params(scene, b, base, scale, planforms, bound);
      m.start = start_at(b.start_m, b.heading_deg);
      if (b.scene_path) {
        if (!shared)
          throw InputError("butterfly_instance '" + b.name +
                           "' has path = \"scene\", and the scene has no [path]");
        m.path = shifted(*shared, b.start_m);
        shared_flown = true;
      } else if (b.own_path) {
        m.path = b.own_path;
      }
      on_shared.push_back(b.scene_path);
      if (scales) scales->push_back(scale);
      members.push_back(std::move(m));
    }
    if (shared && !shared_flown)
      throw InputError("the scene's [path] is flown by none of its " +
                       std::to_string(scene.instances.size()) +
                       " [[butterfly_instance]] tables; set path = \"scene\" on those that "
                       "fly it");
    std::vector<physics::FlightParams> timing;
    for (std::size_t k = 0; k < members.size(); ++k)
      if (on_shared[k]) timing.push_back(members[k].params);
    share_clock(members, on_shared, timing);
    return members;
  }
  for (physics::FlockMember& f : physics::make_flock(base, scene.flock)) {
    plan::GroupMember m;
    m.name = flock_member_name(members.size());
    m.params = f.params;
    m.start = f.start;
    if (shared) m.path = shifted(*shared, plan::body_position_m(f.start));
    if (scales) scales->push_back(f.size);
    members.push_back(std::move(m));
  }
  // A flock's members are timed by its ranges' grid: nine butterflies, not every member.
  if (shared)
    share_clock(members, std::vector<bool>(members.size(), true),
                physics::flock_grid_params(base, scene.flock));
  return members;
}

CastFlights fly_cast(const io::SceneConfig& scene, const std::optional<CastSetup>& given,
                     bool quiet) {
  std::optional<CastSetup> made;
  const CastSetup& setup = given ? *given : made.emplace(set_up_cast(scene));
  CastFlights cast;
  const physics::FlightParams& base = setup.base;
  cast.members = setup.members;
  cast.scales = setup.scales;
  std::vector<plan::GroupMember>& members = cast.members;
  plan::GroupPlanOptions group;
  group.separation_m = scene.flock.separation_m;
  group.report = !setup.allow_misses;
  // Before any trim: bound what keeping them apart would hold.
  plan::check_group_size(members.size(), setup.end_s, base.simulation.time_step_s, group);
  // Cruisers are trimmed level for their own parameters (a flock's from a shared grid).
  PhaseProgress trims("trim", "butterflies", quiet);
  if (!scene.instances.empty()) {
    const ProgressCallback progress = trims.callback();
    std::atomic<std::int64_t> trimmed{0};
    physics::parallel_for(members.size(), 0, [&](std::size_t k) {
      if (!members[k].path) trim_instance(members[k].name, members[k].start, members[k].params);
      if (progress) progress(++trimmed, static_cast<std::int64_t>(members.size()));
    });
  } else if (!scene.path) {
    std::vector<physics::FlockMember> flock = physics::make_flock(base, scene.flock);
    physics::trim_flock(flock, scene.flock, 0, trims.callback());
    for (std::size_t k = 0; k < flock.size(); ++k) members[k].params = flock[k].params;
  }
  // A member on a path starts clear and is planned clear (plan/clearance.h).
  auto clearance_of = [&](std::size_t k) {
    return plan::Clearance{setup.world.get(), setup.reach_m[k], members[k].path->clearance_m};
  };
  for (std::size_t k = 0; k < members.size(); ++k)
    if (members[k].path && setup.world) {
      plan::PathSpec named = *members[k].path;
      named.source = "'" + members[k].name + "': " + named.source;
      plan::check_point_clear(plan::body_position_m(members[k].start), named.source + ": its start",
                              clearance_of(k));
      plan::check_path_clear(named, clearance_of(k));
    }
  if (any_path(members) || scene.flock.separation_m > 0) {
    PhaseProgress plans("plan", "butterflies", quiet);
    group.progress = plans.callback();
    if (setup.world)
      for (std::size_t k = 0; k < members.size(); ++k)
        group.clearances.push_back(members[k].path ? clearance_of(k) : plan::Clearance{});
    // A member on a path of its own is routed round the set as one butterfly
    // is (plan/route.h), again with a wider margin while its flight still
    // comes too near (separation may have bent it). Members sharing a path's
    // clock fly one path shifted, so theirs is routed once for them all.
    const std::vector<double> margins_m = {0.03, 0.06, 0.12};
    std::vector<std::size_t> margin(members.size(), 0);
    std::vector<std::optional<plan::PathSpec>> users(members.size());
    auto routable = [&](std::size_t k) {
      return setup.world && members[k].path && members[k].clock < 0 &&
             members[k].path->guide.empty();
    };
    SharedRoute shared = share_route(members, setup);
    std::size_t shared_margin = 0;
    auto route_shared = [&] {
      plan::PathSpec routed =
          plan::route_path(shared.path, shared.start_m,
                           {setup.world.get(), shared.reach_m, shared.path.clearance_m},
                           margins_m[shared_margin])
              .path;
      for (std::size_t i = 0; i < shared.members.size(); ++i) {
        const std::string source = members[shared.members[i]].path->source;
        members[shared.members[i]].path = shifted(routed, shared.offsets_m[i]);
        members[shared.members[i]].path->source = source;
      }
    };
    auto shared_routed = [&](std::size_t k) {
      return std::find(shared.members.begin(), shared.members.end(), k) != shared.members.end();
    };
    if (!shared.members.empty()) route_shared();
    auto route = [&](std::size_t k) {
      plan::PathSpec named = *users[k];
      named.source = "'" + members[k].name + "': " + named.source;
      plan::PathSpec routed = plan::route_path(named, plan::body_position_m(members[k].start),
                                               clearance_of(k), margins_m[margin[k]])
                                  .path;
      routed.source = users[k]->source;
      members[k].path = std::move(routed);
    };
    for (std::size_t k = 0; k < members.size(); ++k)
      if (routable(k)) {
        users[k] = members[k].path;
        route(k);
      }
    plan::GroupPlan planned = plan::plan_group(members, group);
    for (bool again = true; again;) {
      again = false;
      for (std::size_t k = 0; k < members.size(); ++k)
        if (planned.contacts[k] && routable(k) && margin[k] + 1 < margins_m.size()) {
          ++margin[k];
          // A wider margin may close the gap the narrower one found: then
          // the member keeps that route, and its contact is the report.
          const plan::PathSpec narrower = *members[k].path;
          try {
            route(k);
            again = true;
          } catch (const InputError&) {
            members[k].path = narrower;
            margin[k] = margins_m.size() - 1;
          }
        }
      if (!shared.members.empty() && shared_margin + 1 < margins_m.size() &&
          std::any_of(shared.members.begin(), shared.members.end(),
                      [&](std::size_t k) { return planned.contacts[k].has_value(); })) {
        ++shared_margin;
        const std::vector<plan::GroupMember> narrower = members;
        try {
          route_shared();
          again = true;
        } catch (const InputError&) {
          members = narrower;
          shared_margin = margins_m.size() - 1;
        }
      }
      if (again) planned = plan::plan_group(members, group);
    }
    // A member that gave way has no report: it leaves its path on purpose.
    for (std::size_t k = 0; k < members.size(); ++k)
      if (planned.reports[k])
        check_plan_misses(*members[k].path, *planned.reports[k], members[k].name);
    cast.flights = std::move(planned.flights);
    cast.closest_m = planned.closest_m;
    cast.bent = planned.bent;
    for (std::size_t k = 0; k < members.size(); ++k)
      if (planned.contacts[k])
        throw InputError(
            "'" + members[k].name + "': " + members[k].path->source + ": the planned flight " +
            plan::contact_text(*planned.contacts[k], clearance_of(k)) +
            (routable(k) || shared_routed(k)
                 ? "; no route the tracker could hold was found: move its waypoints, or "
                   "add some, so the path passes further from it"
                 : "; a guide is not bent round a set: move its keys so it passes clear"));
  } else {
    for (const plan::GroupMember& m : members)
      cast.flights.push_back(physics::make_flight_model(m.params));
  }
  return cast;
}

scene::Cast bake_cast(const io::SceneConfig& scene, const physics::FlightModel& flight,
                      const anim::BakeOptions& options, const std::optional<CastSetup>& setup,
                      bool quiet) {
  if (cast_count(scene) == 0) return scene::single_cast(anim::bake_track(flight, options));
  const double frames = static_cast<double>(
      (options.last_frame < 0 ? anim::frame_count(flight, options.fps, options.time_scale)
                              : options.last_frame + 1) -
      options.first_frame);
  check_flock_size(scene, frames * (1.0 + std::max(0, options.motion_blur_samples)),
                   flight.params.simulation.duration_s);
  std::optional<CastSetup> made;
  if (!setup) made = set_up_cast(scene);
  const std::optional<CastSetup>& set_up = setup ? setup : made;
  const CastFlights flown = fly_cast(scene, set_up, quiet);
  CruiserWatch cruisers(*set_up);
  std::vector<scene::CastMember> cast(flown.members.size());
  PhaseProgress baking("bake", "butterflies", quiet);
  const ProgressCallback progress = baking.callback();
  std::atomic<std::int64_t> baked{0};
  physics::parallel_for(cast.size(), 0, [&](std::size_t k) {
    scene::CastMember& m = cast[k];
    m.name = flown.members[k].name;
    m.track =
        anim::bake_track(flown.flights[k], options, flown.members[k].start, cruisers.observer(k));
    m.track.path_m = {};  // a flock draws no trail
    m.scale = flown.scales[k];
    if (scene.instances.empty())
      m.tint = scene::flock_tint(scene.flock.seed, k, scene.flock_tint_variation);
    if (progress) progress(++baked, static_cast<std::int64_t>(cast.size()));
  });
  warn_of_contact(cruisers.text());  // as a replay's: the model's flight, said once
  return scene::flock_cast(std::move(cast));
}

}  // namespace papilio::clip
