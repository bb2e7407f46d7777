// papilio simulate: run the flight, write the trajectory, print a summary.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "cli/commands.h"
#include "cli/json_output.h"
#include "cli/scene_options.h"
#include "clip/cast.h"
#include "clip/cast_cache.h"
#include "clip/clip.h"
#include "clip/cruiser_watch.h"
#include "clip/flight.h"
#include "clip/progress.h"
#include "io/cache/flight_cache.h"
#include "io/export/trajectory_file.h"
#include "io/file/file_names.h"
#include "io/file/output_file.h"
#include "io/plot/figures.h"
#include "io/plot/gnuplot_writer.h"
#include "physics/flock.h"
#include "physics/parallel_for.h"

namespace papilio::cli {
namespace {

struct SimulateOptions {
  SceneOptions scene;
  std::string controls;
  std::string out;
  bool summary = false;
  std::int64_t stride = 1;
  std::string plot;   // --plot FILE.png|svg: Fig. 4
  std::string cache;  // --cache FILE: the clip's cast for render and export
  bool allow_misses = false;
};

// --cache: the whole clip's cast planned, flown and baked once, for render
// and export to read (clip/cast_cache.h, docs/farm.md).
int write_cache(const io::SceneConfig& config, const SimulateOptions& o, bool quiet) {
  if (!o.out.empty() || !o.plot.empty() || o.summary)
    throw InputError("--cache " + o.cache +
                     " writes the flight cache alone; give --out, --plot or --summary in a run "
                     "of their own");
  io::check_output_file(o.cache, "--cache");
  // Every file it names is read now, before the long work.
  std::vector<std::string> identity = clip::cache_identity(
      config, {o.scene.scene_file, source_overrides(o.scene)}, o.controls, o.allow_misses);
  clip::ClipRequest request;
  request.controls_file = o.controls;
  request.quiet = quiet;
  request.allow_misses = o.allow_misses;
  const clip::Clip clip = clip::prepare_clip(config, request);
  const io::FlightCache cache = clip::make_flight_cache(clip, std::move(identity));
  io::write_flight_cache(cache, o.cache);
  if (!quiet)
    std::cerr << "papilio: wrote the flight cache " << o.cache << ": " << cache.members.size()
              << (cache.members.size() == 1 ? " butterfly" : " butterflies") << ", frames 0-"
              << clip.frames.back() << ", " << std::filesystem::file_size(o.cache) / (1 << 20)
              << " MiB\n";
  return 0;
}

// The paper's Fig. 4 of this flight: about 20,000 samples at most, evenly spaced.
void plot_flight(const physics::FlightModel& model, const std::filesystem::path& plot) {
  const std::int64_t stride = io::plot_stride(physics::step_count(model.params.simulation));
  io::write_plot(io::trajectory_figure(physics::record_flight(model, stride),
                                       1.0 / model.params.stroke.frequency_hz),
                 plot);
}

// A replay's or a cruiser's first touch of the set or the ground: null when none.
void add_contact(nlohmann::ordered_json& j, const std::optional<plan::SurfaceContact>& contact) {
  j["first_contact_s"] = nullptr;
  if (!contact) return;
  j["first_contact_s"] = contact->t_s;
  j["first_contact_surface"] = contact->surface;
  const glm::dvec3 p = contact->point_m;
  j["first_contact_point_m"] = {p.x, p.y, p.z};
}

// [flock]: every member made, trimmed for level flight and flown (physics/flock.h).
int run_flock(const io::SceneConfig& config, const SimulateOptions& o, bool quiet) {
  if (!o.controls.empty() || !o.out.empty() || !o.plot.empty())
    throw InputError("flock.count = " + std::to_string(config.flock.count) +
                     ": simulate reports the flock; --controls, --out and --plot fly "
                     "one butterfly so far (set flock.count = 0)");
  clip::check_flock_size(config, 0, config.flight.simulation.duration_s);
  std::vector<physics::FlockMember> members =
      physics::make_flock(clip::scene_flight_params(config), config.flock);
  clip::PhaseProgress trims("trim", "butterflies", quiet);
  const physics::FlockTrim trim = physics::trim_flock(members, config.flock, 0, trims.callback());
  clip::CruiserWatch cruisers(clip::set_up_cast(config));
  std::vector<physics::StateObserver> watches(members.size());
  for (std::size_t k = 0; k < members.size(); ++k) watches[k] = cruisers.observer(k);
  const std::vector<physics::FlightSummary> runs = physics::summarize_flock(members, 0, watches);
  clip::warn_of_contact(cruisers.text());
  double slowest = 1e300, fastest = -1e300, mean = 0, worst_climb = 0;
  for (const physics::FlightSummary& r : runs) {
    slowest = std::min(slowest, r.mean_forward_speed_m_s);
    fastest = std::max(fastest, r.mean_forward_speed_m_s);
    mean += r.mean_forward_speed_m_s / static_cast<double>(runs.size());
    worst_climb = std::max(worst_climb, std::abs(r.mean_climb_rate_m_s));
  }
  if (o.summary) {
    nlohmann::ordered_json j;
    j["count"] = config.flock.count;
    j["seed"] = config.flock.seed;
    j["trim"] = {{"grid_sizes", trim.grid_sizes},
                 {"grid_frequencies", trim.grid_frequencies},
                 {"simulations", trim.simulations}};
    for (std::size_t k = 0; k < members.size(); ++k) {
      const physics::FlockMember& m = members[k];
      j["members"].push_back({{"size", m.size},
                              {"frequency_hz", m.params.stroke.frequency_hz},
                              {"phase_deg", physics::rad_to_deg(m.params.stroke.phase_rad)},
                              {"phi_up_deg", physics::rad_to_deg(m.params.stroke.phi_up_rad)},
                              {"start_m", {m.start.x_m, m.start.y_m, m.start.z_m}},
                              {"mean_forward_speed_m_s", runs[k].mean_forward_speed_m_s},
                              {"mean_climb_rate_m_s", runs[k].mean_climb_rate_m_s}});
      add_contact(j["members"].back(), cruisers.contact(k));
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "flew a flock of " << runs.size() << " for " << runs.front().final_t_s
            << " s, each trimmed for level flight (" << trim.simulations << " simulations)\n"
            << "mean forward speed (second half): " << mean * 100 << " cm/s (" << slowest * 100
            << " to " << fastest * 100 << ")\n"
            << "largest mean climb rate (second half): " << worst_climb * 100 << " cm/s\n";
  return 0;
}

// Instances, or a flock on a [path] or kept apart: every member trimmed or
// planned (clip/cast.h) and flown.
int run_group(const io::SceneConfig& config, const SimulateOptions& o, bool quiet) {
  if (!o.controls.empty() || !o.out.empty() || !o.plot.empty())
    throw InputError(clip::cast_text(config) +
                     ": simulate reports the group; --controls, --out and --plot fly one "
                     "butterfly so far");
  std::optional<clip::CastSetup> setup;
  clip::check_flock_size(config, 0,
                         clip::clip_flight(config, "", nullptr, &setup, quiet, o.allow_misses)
                             .params.simulation.duration_s);
  const clip::CastFlights cast = clip::fly_cast(config, setup, quiet);
  clip::CruiserWatch cruisers(*setup);
  std::vector<physics::FlightSummary> runs(cast.flights.size());
  physics::parallel_for(runs.size(), 0, [&](std::size_t k) {
    runs[k] =
        physics::summarize_flight(cast.flights[k], cast.members[k].start, cruisers.observer(k));
  });
  clip::warn_of_contact(cruisers.text());
  const bool checked = !std::isnan(cast.closest_m);
  if (o.summary) {
    nlohmann::ordered_json j;
    j["count"] = runs.size();
    j["duration_s"] = runs.front().final_t_s;
    j["members"] = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const plan::GroupMember& m = cast.members[k];
      const physics::State& end = runs[k].final_state;
      j["members"].push_back({{"name", m.name},
                              {"scale", cast.scales[k]},
                              {"frequency_hz", m.params.stroke.frequency_hz},
                              {"phase_deg", physics::rad_to_deg(m.params.stroke.phase_rad)},
                              {"planned", m.path.has_value()},
                              {"start_m", {m.start.x_m, m.start.y_m, m.start.z_m}},
                              {"end_m", {end.x_m, end.y_m, end.z_m}},
                              {"mean_forward_speed_m_s", runs[k].mean_forward_speed_m_s},
                              {"mean_climb_rate_m_s", runs[k].mean_climb_rate_m_s}});
      if (!m.path)
        add_contact(j["members"].back(), cruisers.contact(k));  // the planner keeps the rest clear
    }
    if (checked) {
      j["separation_m"] = config.flock.separation_m;
      // +inf (no pair within separation + 1 m) is written as null.
      j["closest_m"] = std::isfinite(cast.closest_m) ? nlohmann::ordered_json(cast.closest_m)
                                                     : nlohmann::ordered_json();
      j["bent"] = cast.bent;
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "flew " << runs.size() << " butterflies for " << runs.front().final_t_s << " s\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const physics::State& end = runs[k].final_state;
    std::cout << "  " << cast.members[k].name << ": "
              << (cast.members[k].path ? "planned" : "cruised") << ", ends at (" << end.x_m << ", "
              << end.y_m << ", " << end.z_m << ") m\n";
  }
  if (checked) {
    std::cout << "kept at least " << config.flock.separation_m << " m apart";
    if (std::isfinite(cast.closest_m)) std::cout << " (closest " << cast.closest_m << " m)";
    std::cout << "; " << cast.bent << " gave way\n";
  }
  return 0;
}

int run_simulate(const SimulateOptions& o, const CommonOptions& common) {
  const io::SceneConfig config = load_scene(o.scene);
  clip::check_cast_choice(config);
  if (!o.cache.empty()) return write_cache(config, o, common.quiet);
  if (!config.instances.empty() ||
      (config.flock.count > 0 && (config.path || config.flock.separation_m > 0)))
    return run_group(config, o, common.quiet);
  if (config.flock.count > 0) return run_flock(config, o, common.quiet);
  // Every output checked before the flight; written all or none.
  if (!o.plot.empty()) {
    io::check_plot_path(o.plot, "--plot");
    io::check_output_file(o.plot, "--plot");
  }
  if (!o.out.empty()) {
    io::trajectory_format_for(o.out);
    io::check_output_file(o.out, "--out");
  }
  const physics::FlightModel model =
      clip::flight_for(config, o.controls, nullptr, common.quiet, o.allow_misses);
  physics::FlightSummary s;
  io::OutputSet outputs;
  std::size_t samples_written = 0;
  if (!o.out.empty()) {
    // Every recorded sample is held in memory and written: bound them before the run.
    io::check_trajectory_samples(physics::step_count(model.params.simulation), o.stride, "--out");
    physics::RecordedFlight run = physics::record_and_summarize_flight(model, o.stride);
    io::write_trajectory(outputs.staged(o.out), run.samples);
    samples_written = run.samples.size();
    s = run.summary;
  } else {
    s = physics::summarize_flight(model);
  }
  if (!o.plot.empty()) plot_flight(model, outputs.staged(o.plot));
  outputs.commit();
  if (!o.out.empty() && !common.quiet)
    std::cerr << "papilio: wrote " << samples_written << " samples to " << o.out << "\n";
  const clip::FlightContact contact = clip::flight_contact(config, model);
  clip::warn_of_contact(contact.text);
  if (o.summary) {
    nlohmann::ordered_json j = summary_json(s);
    add_contact(j, contact.contact);
    std::cout << j.dump(2) << "\n";
  } else if (o.out.empty()) {
    std::cout << "simulated " << s.final_t_s << " s in " << s.steps << " RK4 steps\n"
              << "mean forward speed (second half): " << s.mean_forward_speed_m_s * 100 << " cm/s\n"
              << "mean climb rate (second half):    " << s.mean_climb_rate_m_s * 100 << " cm/s\n"
              << "lowest point: y = " << s.min_y_m << " m at t = " << s.min_y_time_s << " s\n"
              << "final position: y = " << s.final_state.y_m << " m, z = " << s.final_state.z_m
              << " m\n";
  }
  return 0;
}

}  // namespace

void register_simulate(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* c = app.add_subcommand("simulate", "Run the flight model (MODEL.md) and report it");
  add_scene_options(*c, o->scene);
  add_controls_option(*c, o->controls);
  add_allow_misses_flag(*c, o->allow_misses);
  c->add_option("--out", o->out, "Write the trajectory to a .csv or .json file");
  c->add_flag("--summary", o->summary, "Print a JSON summary to stdout");
  c->add_option("--plot", o->plot, "Draw the paper's Fig. 4 (y against z) into a .png or .svg");
  c->add_option("--cache", o->cache,
                "Write the clip's planned and flown cast to this flight cache, for render and "
                "export --cache (docs/farm.md)");
  c->add_option("--stride", o->stride, "Write every Nth RK4 step to --out (default 1: all)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000000}));
  c->callback([o, &action] {
    action = [o](const CommonOptions& common) { return run_simulate(*o, common); };
  });
}

}  // namespace papilio::cli
