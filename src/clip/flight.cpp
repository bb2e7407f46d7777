#include "clip/flight.h"

#include <iostream>

#include <chrono>
#include <filesystem>
#include <optional>

#include "base/input_error.h"
#include "clip/progress.h"
#include "clip/scene_set.h"
#include "io/controls/control_file.h"
#include "io/guide/guide_file.h"
#include "io/wind/wind_file.h"
#include "plan/number_text.h"
#include "plan/plan_report.h"
#include "scene/pose_transforms.h"
#include "scene/wing_planform.h"

namespace papilio::clip {
namespace {

// A waypoint missed by more than this is an error, unless --allow-misses; so
// is a guide strayed from by more (beat-averaged flight against the
// beat-averaged guide: within a beat the body swings some 6 cm, which is the
// physics). Following its own exported flight, papilio stays within 1.7 cm.
constexpr double kWaypointToleranceM = 0.05;

// The planner flies one butterfly, until it keeps a flock apart.
void refuse_flock(const io::SceneConfig& scene) {
  if (!scene.instances.empty())
    throw InputError(std::to_string(scene.instances.size()) +
                     " [[butterfly_instance]] tables: `papilio simulate`, `render` and `export` "
                     "fly them; plan takes one butterfly so far (plan each instance's path in "
                     "a scene of its own)");
  if (scene.flock.count > 0)
    throw InputError("flock.count = " + std::to_string(scene.flock.count) +
                     ": `papilio simulate`, `render` and `export` fly a flock; plan takes one "
                     "butterfly so far (set flock.count = 0)");
}

}  // namespace

void check_plan_misses(const plan::PathSpec& path, const plan::PlanReport& report,
                       const std::string& who) {
  const std::string lead = who.empty() ? "" : "'" + who + "': ";
  if (!path.guide.empty() && report.max_deviation_m > kWaypointToleranceM)
    throw InputError(
        lead + path.source + ": the flight strays " + plan::number(report.max_deviation_m * 100) +
        " cm from the guide at t = " + plan::number(report.max_deviation_s) +
        " s (both averaged over a wing beat); at most " + plan::number(kWaypointToleranceM * 100) +
        " cm (widen the guide's tight turns or slow it there, or accept it with "
        "--allow-misses)");
  for (std::size_t k = 0; k < report.waypoints.size(); ++k) {
    const double miss_m = report.waypoints[k].miss_m;
    if (path.waypoints[k].routed || !(miss_m > kWaypointToleranceM)) continue;
    throw InputError(
        lead + "waypoint " + std::to_string(plan::user_waypoint_number(path.waypoints, k)) +
        " at " + plan::vector_text(path.waypoints[k].position_m) + " m is missed by " +
        plan::number(miss_m * 100) + " cm; at most " + plan::number(kWaypointToleranceM * 100) +
        " cm (space the waypoints further apart, slow the path, or accept it "
        "with --allow-misses)");
  }
}

physics::FlightParams scene_flight_params(const io::SceneConfig& scene, const BoundModel* bound) {
  physics::FlightParams p = scene.flight;
  if (p.butterfly.wing_shape == physics::WingShape::mesh) {
    // The model's own wings (MODEL.md §8 "Planform"): their span is the wing length.
    std::optional<BoundModel> loaded;
    const BoundModel& model =
        bound ? *bound : loaded.emplace(load_model_file(scene, model_path(scene)));
    p.butterfly.planform = scene::measure_wing_planforms(model.model, model.binding).mean;
    p.butterfly.wing_length_m = p.butterfly.planform.span_m;
  }
  if (!scene.wind_file.empty()) {
    p.air.wind.series = io::read_wind_csv(io::beside_scene(scene, scene.wind_file));
  }
  return p;
}

plan::PathSpec scene_path_spec(const io::SceneConfig& scene) {
  plan::PathSpec path = scene.path.value();
  if (!scene.path_guide_file.empty()) {
    const std::filesystem::path file = io::beside_scene(scene, scene.path_guide_file);
    path.guide = io::read_guide(file, scene.path_guide_node);
    path.source = file.string();
    if (!scene.path_guide_node.empty()) path.source += " node '" + scene.path_guide_node + "'";
  }
  return path;
}

double butterfly_reach_m(const scene::Model& m, const scene::ModelBinding& b, double wing_length_m,
                         double scale) {
  const std::vector<glm::mat4> world = scene::rest_world_transforms(m);
  const glm::mat4 to_body = glm::inverse(world[static_cast<std::size_t>(b.body)]);
  double reach = 0;
  for (int wing : {b.left_wing, b.right_wing}) {
    const glm::vec3 hinge(to_body * world[static_cast<std::size_t>(wing)][3]);
    reach = std::max(reach, glm::length(glm::dvec3(hinge)) * scale + wing_length_m);
  }
  for (int mesh : m.nodes[static_cast<std::size_t>(b.body)].meshes)
    for (const scene::Vertex& v : m.meshes[static_cast<std::size_t>(mesh)].vertices)
      reach = std::max(reach, glm::length(glm::dvec3(v.position)) * scale);
  return reach;
}

double butterfly_reach_m(const BoundModel& bound, const physics::FlightParams& flight) {
  return butterfly_reach_m(bound.model, bound.binding, flight.butterfly.wing_length_m, 1.0);
}

PlannedFlight plan_scene_flight(const io::SceneConfig& scene, const BoundModel* bound, bool quiet,
                                const SceneSet* set) {
  refuse_flock(scene);
  PlannedFlight p;
  std::optional<BoundModel> loaded;
  const BoundModel& model =
      bound ? *bound : loaded.emplace(load_model_file(scene, model_path(scene)));
  p.flight = scene_flight_params(scene, &model);
  p.path = scene_path_spec(scene);
  p.world = scene_world(scene, set);
  p.reach_m = butterfly_reach_m(model, p.flight);
  const plan::Clearance clear{p.world.get(), p.reach_m, p.path.clearance_m};
  plan::check_point_clear(glm::dvec3(0.0), p.path.source + ": the start", clear);
  plan::check_path_clear(p.path, clear);
  const bool guided = !p.path.guide.empty();
  const auto start = std::chrono::steady_clock::now();
  PhaseProgress progress("plan", "wing beats", quiet);
  plan::PlanOptions options;
  options.progress = progress.callback();
  plan::RoutedPlan routed = plan::plan_clear_of_world(p.flight, p.path, clear, options);
  p.planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  p.route = std::move(routed.route);
  p.path = p.route.path;
  p.plan = std::move(routed.plan);
  p.report = std::move(routed.report);
  if (const auto& contact = routed.contact)
    throw InputError(p.path.source + ": the planned flight " + plan::contact_text(*contact, clear) +
                     (!guided ? "; no route the tracker could hold was found: move the waypoints, "
                                "or add some, so the path passes further from it"
                              : "; a guide is followed, not bent round the set: move the guide "
                                "clear of it"));
  return p;
}

FlightContact flight_contact(const io::SceneConfig& scene, const physics::FlightModel& flight,
                             const BoundModel* bound, const SceneSet* set) {
  std::optional<BoundModel> loaded;
  const BoundModel& model =
      bound ? *bound : loaded.emplace(load_model_file(scene, model_path(scene)));
  const std::shared_ptr<const world::SolidWorld> world = scene_world(scene, set);
  // Touching, not the planner's clearance: what the replay does is no choice of ours.
  const plan::Clearance clear{world.get(), butterfly_reach_m(model, flight.params), 0.0};
  FlightContact c;
  c.contact = plan::first_contact(flight, {}, clear);
  if (c.contact) c.text = "the flight " + plan::contact_text(*c.contact, clear);
  return c;
}

void warn_of_contact(const std::string& text) {
  if (!text.empty()) std::cerr << "papilio: warning: " << text << "\n";
}

physics::FlightModel flight_for(const io::SceneConfig& scene, const std::string& controls_file,
                                const BoundModel* bound, bool quiet, bool allow_misses,
                                const SceneSet* set) {
  refuse_flock(scene);
  if (controls_file.empty() && scene.path) {
    const PlannedFlight planned = plan_scene_flight(scene, bound, quiet, set);
    physics::FlightModel flight = physics::make_flight_model(planned.flight, planned.plan.schedule);
    if (!allow_misses) check_plan_misses(planned.path, planned.report);
    return flight;
  }
  const physics::FlightParams params = scene_flight_params(scene, bound);
  if (controls_file.empty()) return physics::make_flight_model(params);
  const physics::ControlSchedule schedule =
      io::read_control_schedule(controls_file, params.stroke, params.simulation);
  return physics::make_flight_model(params, schedule);
}

}  // namespace papilio::clip
