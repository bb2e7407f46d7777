// papilio trim: find the upstroke tilt that gives level flight (MODEL.md §8).
#include <iostream>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "clip/flight.h"
#include "physics/trim.h"

namespace papilio::cli {
namespace {

struct TrimCommandOptions {
  SceneOptions scene;
  physics::TrimOptions search;
  bool json = false;
};

int run_trim(const TrimCommandOptions& o, const CommonOptions&) {
  const io::SceneConfig config = load_scene(o.scene);
  if (!(o.search.phi_min_deg < o.search.phi_max_deg) || o.search.phi_min_deg < -90 ||
      o.search.phi_max_deg > 90)
    throw InputError("--min-deg and --max-deg must satisfy -90 <= min < max <= 90");
  const physics::TrimResult r = physics::trim_phi_up(clip::scene_flight_params(config), o.search);
  if (!r.found) throw InputError("trim: " + r.message);
  const double phi_down_deg = physics::rad_to_deg(config.flight.stroke.phi_down_rad);
  if (o.json) {
    nlohmann::ordered_json j;
    j["phi_up_deg"] = r.phi_up_deg;
    j["phi_down_deg"] = phi_down_deg;
    j["residual_mean_climb_rate_m_s"] = r.residual_climb_rate_m_s;
    j["mean_forward_speed_m_s"] = r.mean_forward_speed_m_s;
    j["simulations"] = r.simulations;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "level flight at phi_up = " << r.phi_up_deg << " deg (phi_down = " << phi_down_deg
              << " deg held)\n"
              << "residual mean climb rate over the second half: "
              << r.residual_climb_rate_m_s * 100 << " cm/s\n"
              << "mean forward speed there: " << r.mean_forward_speed_m_s * 100 << " cm/s\n"
              << "simulations run: " << r.simulations << "\n";
  }
  return 0;
}

}  // namespace

void register_trim(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<TrimCommandOptions>();
  CLI::App* c = app.add_subcommand("trim", "Find phi_up (phi_down held) for level flight");
  add_scene_options(*c, o->scene);
  c->add_option("--min-deg", o->search.phi_min_deg, "Lowest phi_up searched (default 0)");
  c->add_option("--max-deg", o->search.phi_max_deg, "Highest phi_up searched (default 45)");
  c->add_flag("--json", o->json, "Print JSON");
  c->callback(
      [o, &action] { action = [o](const CommonOptions& common) { return run_trim(*o, common); }; });
}

}  // namespace papilio::cli
