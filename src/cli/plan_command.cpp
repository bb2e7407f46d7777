// papilio plan: choose the controls that fly the scene's [path] (MODEL.md §8).
#include <algorithm>
#include <chrono>
#include <iostream>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "clip/flight.h"
#include "io/controls/control_file.h"
#include "io/export/trajectory_file.h"
#include "io/file/file_names.h"
#include "io/file/output_file.h"
#include "io/plot/figures.h"
#include "io/plot/gnuplot_writer.h"
#include "plan/number_text.h"
#include "plan/plan_report.h"

namespace papilio::cli {
namespace {

struct PlanCommandOptions {
  SceneOptions scene;
  std::string out;
  std::string trajectory;   // optional: the replayed flight, as simulate --out writes it
  std::string plot;         // optional: --plot FILE.png|svg
  std::int64_t stride = 1;  // --trajectory: every Nth RK4 step
  bool json = false;
  bool allow_misses = false;
};

nlohmann::ordered_json report_json(const plan::PathSpec& path, const clip::PlannedFlight& p,
                                   const plan::PlanReport& r) {
  nlohmann::ordered_json j;
  j["waypoints"] = nlohmann::json::array();
  for (std::size_t k = 0; k < r.waypoints.size(); ++k) {
    const plan::Waypoint& w = path.waypoints[k];
    if (w.routed) continue;  // the router's, not the user's (route_points below)
    nlohmann::ordered_json wj;
    wj["index"] = plan::user_waypoint_number(path.waypoints, k);
    wj["position_m"] = {w.position_m.x, w.position_m.y, w.position_m.z};
    wj["reached_s"] = r.waypoints[k].reached_s;
    wj["miss_m"] = r.waypoints[k].miss_m;
    if (r.waypoints[k].hover_max_deviation_m >= 0)
      wj["hover_max_deviation_m"] = r.waypoints[k].hover_max_deviation_m;
    j["waypoints"].push_back(wj);
  }
  j["mean_deviation_m"] = r.mean_deviation_m;
  j["rms_deviation_m"] = r.rms_deviation_m;
  j["max_deviation_m"] = r.max_deviation_m;
  j["max_deviation_s"] = r.max_deviation_s;
  j["mean_time_error_m"] = r.mean_time_error_m;
  j["max_time_error_m"] = r.max_time_error_m;
  j["max_bank_deg"] = r.max_bank_deg;
  j["planning_s"] = p.planning_s;
  j["half_strokes"] = p.plan.schedule.half_strokes.size();
  j["half_strokes_simulated"] = p.plan.half_strokes_simulated;
  j["duration_s"] = p.plan.schedule.end_s;
  // Round the set (docs/set.md): the curve flown against the one through the
  // user's waypoints alone, and the points the router added.
  j["route_length_m"] = p.route.route_length_m;
  j["straight_length_m"] = p.route.straight_length_m;
  j["legs_routed"] = p.route.legs_routed;
  j["route_points"] = nlohmann::json::array();
  for (const plan::Waypoint& w : path.waypoints)
    if (w.routed) j["route_points"].push_back({w.position_m.x, w.position_m.y, w.position_m.z});
  return j;
}

int run_plan(const PlanCommandOptions& o, const CommonOptions& common) {
  const io::SceneConfig config = load_scene(o.scene);
  if (!config.path)
    throw InputError(
        "plan: the scene has no [path]; add [[path.waypoint]] tables "
        "(docs/planner.md)");
  // Every output checked before planning; written all or none.
  io::check_output_file(o.out, "--out");
  if (!o.trajectory.empty()) {
    io::trajectory_format_for(o.trajectory);
    io::check_output_file(o.trajectory, "--trajectory");
  }
  if (!o.plot.empty()) {
    io::check_plot_path(o.plot, "--plot");
    io::check_output_file(o.plot, "--plot");
  }
  const clip::PlannedFlight planned = clip::plan_scene_flight(config, nullptr, common.quiet);
  const physics::FlightModel replay =
      physics::make_flight_model(planned.flight, planned.plan.schedule);
  const std::int64_t steps = physics::step_count(replay.params.simulation);
  if (!o.trajectory.empty()) io::check_trajectory_samples(steps, o.stride, "--trajectory");
  const plan::PlanReport& report = planned.report;
  if (!o.allow_misses) clip::check_plan_misses(planned.path, report);
  io::OutputSet outputs;
  io::write_control_schedule(outputs.staged(o.out), planned.plan.schedule, config.flight.stroke);
  if (!o.trajectory.empty())
    io::write_trajectory(outputs.staged(o.trajectory), physics::record_flight(replay, o.stride));
  if (!o.plot.empty()) {
    io::write_plot(io::plan_figure(planned.path, planned.plan.reference,
                                   physics::record_flight(replay, io::plot_stride(steps)),
                                   1.0 / planned.flight.stroke.frequency_hz),
                   outputs.staged(o.plot));
  }
  outputs.commit();
  const nlohmann::ordered_json j = report_json(planned.path, planned, report);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else if (!common.quiet) {
    std::cout << "planned " << planned.plan.schedule.end_s << " s of flight ("
              << planned.plan.schedule.half_strokes.size() << " half-strokes) in "
              << planned.planning_s << " s; wrote " << o.out << "\n";
    for (const auto& w : j["waypoints"])
      std::cout << "waypoint " << w["index"] << ": reached at " << w["reached_s"]
                << " s, missed by " << w["miss_m"].get<double>() * 100 << " cm\n";
    std::cout << "path deviation: mean " << report.mean_deviation_m * 100 << " cm, rms "
              << report.rms_deviation_m * 100 << " cm, largest " << report.max_deviation_m * 100
              << " cm; largest bank " << report.max_bank_deg << " deg\n";
  }
  return 0;
}

}  // namespace

void register_plan(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<PlanCommandOptions>();
  CLI::App* c = app.add_subcommand(
      "plan", "Choose the controls (φ, bank per half-stroke) that fly the scene's [path]");
  add_scene_options(*c, o->scene);
  c->add_option("--out", o->out, "Write the control schedule here (CSV)")->required();
  c->add_option("--trajectory", o->trajectory,
                "Also write the planned flight's trajectory (.csv or .json, as simulate --out)");
  c->add_option("--stride", o->stride, "Write every Nth RK4 step to --trajectory (default 1: all)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000000}));
  add_allow_misses_flag(*c, o->allow_misses);
  c->add_flag("--json", o->json, "Print the report as JSON to stdout");
  c->add_option("--plot", o->plot,
                "Draw the path, waypoints, flown trajectory and bank over time (.png or .svg)");
  c->callback(
      [o, &action] { action = [o](const CommonOptions& common) { return run_plan(*o, common); }; });
}

}  // namespace papilio::cli
