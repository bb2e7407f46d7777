#include "io/plot/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "base/number_text.h"
#include "physics/params.h"
#include "physics/wing_shape.h"
#include "plan/plan_report.h"

namespace papilio::io {

PlotFigure forces_figure(const std::vector<physics::ForcePoint>& points) {
  // One series per (speed, stroke), in the order the points come.
  std::vector<std::pair<double, bool>> keys;
  std::vector<double> speeds;
  std::map<std::pair<double, bool>, std::pair<PlotSeries, PlotSeries>> lines;
  for (const physics::ForcePoint& p : points) {
    const std::pair<double, bool> key{p.vz_m_s, p.upstroke};
    auto [it, fresh] = lines.try_emplace(key);
    if (fresh) {
      keys.push_back(key);
      const std::string label =
          "v_z = " + number_text(p.vz_m_s) + " m/s, " + (p.upstroke ? "upstroke" : "downstroke");
      const PlotStyle style = p.upstroke ? PlotStyle::line : PlotStyle::dashed;
      // One colour per speed (in the order they come), the downstroke dashed.
      if (std::find(speeds.begin(), speeds.end(), p.vz_m_s) == speeds.end())
        speeds.push_back(p.vz_m_s);
      const int color =
          1 + static_cast<int>(std::find(speeds.begin(), speeds.end(), p.vz_m_s) - speeds.begin());
      it->second = {{label, {}, {}, style, color}, {label, {}, {}, style, color}};
    }
    it->second.first.x.push_back(physics::rad_to_deg(p.phi_rad));
    it->second.first.y.push_back(p.fy_n * 1e3);
    it->second.second.x.push_back(physics::rad_to_deg(p.phi_rad));
    it->second.second.y.push_back(p.fz_n * 1e3);
  }
  PlotPanel fy{"F_y, the lift (paper Fig. 3, top)", "{/Symbol f} [deg]", "F_y [mN]", {}, false};
  PlotPanel fz{
      "F_z, the thrust (paper Fig. 3, bottom)", "{/Symbol f} [deg]", "F_z [mN]", {}, false};
  for (const auto& key : keys) {
    fy.series.push_back(lines[key].first);
    fz.series.push_back(lines[key].second);
  }
  return {"Wing forces at {/Symbol q} = 0 against the tilt {/Symbol f}, both strokes",
          {fy, fz},
          1000,
          800};
}

PlotFigure trajectory_figure(const std::vector<physics::TrajectorySample>& samples,
                             double stroke_period_s) {
  PlotSeries flight{"the body centre", {}, {}, PlotStyle::line};
  PlotSeries mean{"averaged over each stroke period", {}, {}, PlotStyle::dashed};
  for (const physics::TrajectorySample& s : samples) {
    flight.x.push_back(s.state.z_m);
    flight.y.push_back(s.state.y_m);
  }
  for (const glm::dvec3& p : plan::beat_averaged_positions(samples, stroke_period_s)) {
    mean.x.push_back(p.z);
    mean.y.push_back(p.y);
  }
  const double end_s = samples.empty() ? 0.0 : samples.back().t_s;
  return {"The flight seen from the side (paper Fig. 4), " + number_text(end_s) + " s",
          {{"height against distance flown", "z [m]", "y [m]", {flight, mean}, false}},
          1200,
          500};
}

PlotFigure planform_figure(const physics::ButterflyParams& butterfly, int samples) {
  const double length_m = butterfly.wing_shape == physics::WingShape::mesh
                              ? butterfly.planform.span_m
                              : butterfly.wing_length_m;
  PlotPanel panel{"chord c(x_s) along the span from the hinge", "x_s [cm]", "c [cm]", {}, true};
  auto series = [&](const physics::ChordFunction& chord, const std::string& label,
                    PlotStyle style) {
    PlotSeries s{label, {}, {}, style};
    for (int i = 0; i <= samples; ++i) {
      const double x = length_m * i / samples;
      s.x.push_back(x * 100);
      s.y.push_back(chord(x) * 100);
    }
    panel.series.push_back(std::move(s));
  };
  series(physics::chord_function(butterfly),
         "this scene's (" + std::string(physics::wing_shape_name(butterfly.wing_shape)) + ")",
         PlotStyle::line);
  for (physics::WingShape shape :
       {physics::WingShape::rectangle, physics::WingShape::widening, physics::WingShape::narrowing})
    if (shape != butterfly.wing_shape)
      series(physics::chord_function(shape, length_m, butterfly.wing_width_m),
             "the paper's " + std::string(physics::wing_shape_name(shape)), PlotStyle::dashed);
  return {"Wing planform, L = " + number_text(length_m * 100) + " cm", {panel}, 1000, 600};
}

PlotFigure plan_figure(const plan::PathSpec& path, const plan::ReferencePath& reference,
                       const std::vector<physics::TrajectorySample>& flown,
                       double stroke_period_s) {
  PlotSeries curve_top{"the path", {}, {}, PlotStyle::dashed};
  PlotSeries curve_side = curve_top;
  for (const glm::dvec3& p : reference.curve_m) {
    curve_top.x.push_back(p.z);
    curve_top.y.push_back(p.x);
    curve_side.x.push_back(p.z);
    curve_side.y.push_back(p.y);
  }
  PlotSeries flown_top{"flown (averaged over each stroke)", {}, {}, PlotStyle::line};
  PlotSeries flown_side = flown_top;
  for (const glm::dvec3& p : plan::beat_averaged_positions(flown, stroke_period_s)) {
    flown_top.x.push_back(p.z);
    flown_top.y.push_back(p.x);
    flown_side.x.push_back(p.z);
    flown_side.y.push_back(p.y);
  }
  PlotSeries marks_top{"waypoints", {}, {}, PlotStyle::points};
  PlotSeries marks_side = marks_top;
  for (const plan::Waypoint& w : path.waypoints) {
    marks_top.x.push_back(w.position_m.z);
    marks_top.y.push_back(w.position_m.x);
    marks_side.x.push_back(w.position_m.z);
    marks_side.y.push_back(w.position_m.y);
  }
  PlotSeries bank{"bank {/Symbol b}", {}, {}, PlotStyle::line};
  for (const physics::TrajectorySample& s : flown) {
    bank.x.push_back(s.t_s);
    bank.y.push_back(physics::rad_to_deg(s.forces.stroke.bank_rad));
  }
  return {
      "Planned flight",
      {{"from above (x to the butterfly's left)",
        "z [m]",
        "x [m]",
        {curve_top, flown_top, marks_top},
        true},
       {"from the side", "z [m]", "y [m]", {curve_side, flown_side, marks_side}, false},
       {"bank over time (left wing down positive)", "t [s]", "{/Symbol b} [deg]", {bank}, false}},
      1000,
      1100};
}

}  // namespace papilio::io
