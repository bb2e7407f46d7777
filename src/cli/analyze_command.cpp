// papilio analyze shapes|forces|planform|max-speed: the paper's §3-4 analyses.
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "base/number_text.h"
#include "cli/commands.h"
#include "cli/scene_options.h"
#include "clip/flight.h"
#include "io/file/atomic_file.h"
#include "io/file/file_names.h"
#include "io/file/output_folder.h"
#include "io/plot/figures.h"
#include "io/plot/gnuplot_writer.h"
#include "physics/analysis.h"
#include "physics/max_speed.h"
#include "physics/wing_shape.h"

namespace papilio::cli {
namespace {

struct AnalyzeOptions {
  SceneOptions scene;
  bool json = false;
  std::string vz_m_s = "0,2,4";  // --vz, checked item by item
  double phi_step_deg = 1.0;
  std::string out;
  std::string plot;  // --plot FILE.png|svg
};

// The paper's coefficient, or null for a measured planform (it has none).
nlohmann::ordered_json paper_or_null(double v) {
  return v > 0 ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

int analyze_shapes(const AnalyzeOptions& o) {
  const io::SceneConfig c = load_scene(o.scene);
  auto reports = physics::analyze_shapes(c.flight.air, c.flight.butterfly.wing_length_m,
                                         c.flight.butterfly.wing_width_m);
  // The model's own wings beside the paper's three, when the scene flies them.
  if (c.flight.butterfly.wing_shape == physics::WingShape::mesh)
    reports.push_back(
        physics::analyze_planform(c.flight.air, clip::scene_flight_params(c).butterfly.planform));
  std::size_t best_speed = 0, best_torque = 0;
  for (std::size_t i = 1; i < reports.size(); ++i) {
    if (reports[i].speed_efficiency_kg_m > reports[best_speed].speed_efficiency_kg_m)
      best_speed = i;
    if (reports[i].torque_efficiency_per_m > reports[best_torque].torque_efficiency_per_m)
      best_torque = i;
  }
  const auto name = [&](std::size_t i) {
    return std::string(physics::wing_shape_name(reports[i].shape));
  };
  if (o.json) {
    nlohmann::ordered_json j;
    for (const auto& r : reports)
      j["shapes"].push_back(
          {{"shape", physics::wing_shape_name(r.shape)},
           {"s2_m4", r.moments.s2_m4},
           {"s3_m5", r.moments.s3_m5},
           {"wing_length_m", r.wing_length_m},
           {"area_m2", r.area_m2},
           {"force_per_alpha_vw2", r.force_coefficient},
           {"paper_force_per_alpha_vw2", paper_or_null(r.paper_force_coefficient)},
           {"torque_per_alpha_L_vw2", r.torque_coefficient},
           {"paper_torque_per_alpha_L_vw2", paper_or_null(r.paper_torque_coefficient)},
           {"speed_efficiency_kg_m", r.speed_efficiency_kg_m},
           {"torque_efficiency_per_m", r.torque_efficiency_per_m}});
    j["best_speed_efficiency"] = name(best_speed);
    j["best_torque_efficiency"] = name(best_torque);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << std::left << std::setw(11) << "shape" << std::setw(26) << "F/(a vw^2) [paper]"
            << std::setw(26) << "tau/(a L vw^2) [paper]" << std::setw(18) << "F/vw^2 [kg/m]"
            << std::setw(14) << "F/tau [1/m]" << std::setw(14) << "S2 [m^4]" << std::setw(14)
            << "S3 [m^5]"
            << "area [cm^2]\n";
  for (const auto& r : reports) {
    std::ostringstream f, t;
    const auto paper = [](double v) {
      std::ostringstream s;
      s << std::setprecision(3) << " [" << (v > 0 ? "1/" : "-");
      if (v > 0) s << 1.0 / v;
      s << "]";
      return s.str();
    };
    f << std::setprecision(10) << r.force_coefficient << paper(r.paper_force_coefficient);
    t << std::setprecision(10) << r.torque_coefficient << paper(r.paper_torque_coefficient);
    std::cout << std::setw(11) << physics::wing_shape_name(r.shape) << std::setw(26) << f.str()
              << std::setw(26) << t.str() << std::setw(18) << r.speed_efficiency_kg_m
              << std::setw(14) << r.torque_efficiency_per_m << std::setw(14) << r.moments.s2_m4
              << std::setw(14) << r.moments.s3_m5 << r.area_m2 * 1e4 << "\n";
  }
  std::cout << "best speed efficiency (F/vw^2): " << name(best_speed) << "\n"
            << "best torque efficiency (F/tau): " << name(best_torque) << "\n";
  return 0;
}

// --vz: up to 1000 finite speeds within +-100 m/s; an empty item is an error, not skipped.
std::vector<double> parse_speeds(const std::string& text) {
  constexpr std::size_t kMaxSpeeds = 1000;
  std::vector<double> speeds;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double v = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || error != std::errc() || end != item.data() + item.size() ||
        !std::isfinite(v) || std::abs(v) > 100) {
      throw InputError("--vz '" + item.substr(0, 40) +
                       "': each speed must be a number within +-100 m/s " +
                       "(the list is comma-separated, e.g. 0,2,4)");
    }
    speeds.push_back(v);
    if (speeds.size() > kMaxSpeeds) throw InputError("--vz lists more than 1000 speeds");
    if (comma == std::string::npos) return speeds;
    start = comma + 1;
  }
}

int analyze_forces(const AnalyzeOptions& o) {
  // 0.001° gives 180,001 points a curve: the bound on the table's size.
  if (!(o.phi_step_deg >= 0.001 && o.phi_step_deg <= 90))
    throw InputError("--phi-step-deg must be in [0.001, 90], got " +
                     message_number(o.phi_step_deg));
  if (!o.plot.empty()) io::check_plot_path(o.plot, "--plot");
  const io::SceneConfig c = load_scene(o.scene);
  const auto points =
      physics::force_curves(physics::make_flight_model(clip::scene_flight_params(c)),
                            parse_speeds(o.vz_m_s), physics::deg_to_rad(o.phi_step_deg));
  std::ostringstream text;
  text << std::setprecision(17);
  if (o.json) {
    nlohmann::ordered_json j;
    j["omega_rad_s"] = physics::mean_angular_speed_rad_s(c.flight.stroke);
    for (const auto& p : points)
      j["points"].push_back({{"vz_m_s", p.vz_m_s},
                             {"stroke", p.upstroke ? "up" : "down"},
                             {"phi_deg", physics::rad_to_deg(p.phi_rad)},
                             {"fy_n", p.fy_n},
                             {"fz_n", p.fz_n}});
    text << j.dump(2) << "\n";
  } else {
    text << "vz_m_s,stroke,phi_deg,fy_n,fz_n\n";
    for (const auto& p : points)
      text << p.vz_m_s << ',' << (p.upstroke ? "up" : "down") << ','
           << physics::rad_to_deg(p.phi_rad) << ',' << p.fy_n << ',' << p.fz_n << "\n";
  }
  // With --plot alone the figure was asked for, not the table on stdout.
  if (o.out.empty() && (o.plot.empty() || o.json)) {
    std::cout << text.str();
  } else if (!o.out.empty()) {
    io::prepare_output_folder(io::folder_of(o.out));
    io::write_file_atomically(o.out, text.str());
  }
  if (!o.plot.empty()) {  // last: the table is written by now
    io::prepare_output_folder(io::folder_of(o.plot));
    io::write_plot(io::forces_figure(points), o.plot);
  }
  return 0;
}

// c(x_s) of the scene's wing: its shape's, or the model's own for wing_shape = "mesh".
int analyze_planform(const AnalyzeOptions& o) {
  if (!o.plot.empty()) io::check_plot_path(o.plot, "--plot");
  const io::SceneConfig c = load_scene(o.scene);
  const physics::ButterflyParams butterfly = clip::scene_flight_params(c).butterfly;
  if (!o.plot.empty()) {
    io::prepare_output_folder(io::folder_of(o.plot));
    io::write_plot(io::planform_figure(butterfly), o.plot);
    if (!o.json) return 0;
  }
  const physics::ChordFunction chord = physics::chord_function(butterfly);
  const double length_m = butterfly.wing_shape == physics::WingShape::mesh
                              ? butterfly.planform.span_m
                              : butterfly.wing_length_m;
  constexpr int kSamples = 200;
  if (o.json) {
    nlohmann::ordered_json j;
    j["wing_shape"] = physics::wing_shape_name(butterfly.wing_shape);
    j["span_m"] = length_m;
    for (int i = 0; i <= kSamples; ++i) {
      const double x = length_m * i / kSamples;
      j["chord"].push_back({{"x_s_m", x}, {"chord_m", chord(x)}});
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << std::setprecision(9) << "x_s_m,chord_m\n";
  for (int i = 0; i <= kSamples; ++i) {
    const double x = length_m * i / kSamples;
    std::cout << x << ',' << chord(x) << "\n";
  }
  return 0;
}

int analyze_max_speed(const AnalyzeOptions& o) {
  const io::SceneConfig c = load_scene(o.scene);
  const physics::MaxSpeed m =
      physics::max_forward_speed(physics::make_flight_model(clip::scene_flight_params(c)));
  if (o.json) {
    nlohmann::ordered_json j;
    j["body_area_m2"] = c.flight.butterfly.body_area_m2;
    j["omega_rad_s"] = m.omega_rad_s;
    j["sweep_max_speed_m_s"] = m.sweep_m_s;
    j["closed_form_max_speed_m_s"] = m.closed_form_m_s;
    j["closed_form_valid"] = m.closed_form_valid;
    j["best_phi_deg"] = m.best_phi_deg;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "body area A_b = " << c.flight.butterfly.body_area_m2 * 1e4
            << " cm^2, omega = " << m.omega_rad_s << " rad/s\n"
            << "largest forward speed, 1 cm/s sweep: " << m.sweep_m_s * 100 << " cm/s (best tilt "
            << m.best_phi_deg << " deg)\n"
            << "closed form L w (8 S2 / (27 L^2 A_b))^(1/3): " << m.closed_form_m_s * 100 << " cm/s"
            << (m.closed_form_valid ? "" : " (outside its validity: sin phi* > 1)") << "\n"
            << "(the paper reports 380 cm/s, which this model gives at A_b = 1.53 cm^2)\n";
  return 0;
}

}  // namespace

void register_analyze(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* c =
      app.add_subcommand("analyze", "The paper's analyses: shapes, forces, planform, max-speed");
  c->require_subcommand(1);
  auto add = [&](const char* name, const char* help, int (*run)(const AnalyzeOptions&)) {
    CLI::App* s = c->add_subcommand(name, help);
    add_scene_options(*s, o->scene);
    s->add_flag("--json", o->json, "Print JSON");
    s->callback([o, run, &action] { action = [o, run](const CommonOptions&) { return run(*o); }; });
    return s;
  };
  add("shapes", "Force and torque of the three planforms (eqs. 4, 6) and their efficiencies",
      analyze_shapes);
  CLI::App* forces =
      add("forces", "Fig. 3: F_y, F_z against phi for several v_z (CSV or JSON)", analyze_forces);
  forces->add_option("--vz", o->vz_m_s, "Forward speeds in m/s, comma-separated (default 0,2,4)");
  forces->add_option("--phi-step-deg", o->phi_step_deg, "Step in phi (default 1)");
  forces->add_option("--out", o->out, "Write to a file instead of stdout");
  forces->add_option("--plot", o->plot, "Draw the paper's Fig. 3 into a .png or .svg");
  CLI::App* planform =
      add("planform", "The wing's chord c(x_s) from the hinge (CSV or JSON, or --plot)",
          analyze_planform);
  planform->add_option("--plot", o->plot,
                       "Draw c(x_s) beside the paper's three shapes into a .png or .svg");
  add("max-speed", "Largest forward speed (section 4): 1 cm/s sweep and closed form",
      analyze_max_speed);
}

}  // namespace papilio::cli
