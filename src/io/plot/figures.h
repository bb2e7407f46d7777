#pragma once
// The figures behind --plot (docs/plots.md): the paper's Fig. 3 and Fig. 4,
// a planform's chord, and a planned flight, as PlotFigure data.

#include <vector>

#include "io/plot/plot_figure.h"
#include "physics/analysis.h"
#include "physics/params.h"
#include "physics/simulation.h"
#include "plan/path.h"
#include "plan/reference_path.h"

namespace papilio::io {

// Fig. 3: F_y and F_z against φ, one line per speed and stroke (downstrokes dashed).
PlotFigure forces_figure(const std::vector<physics::ForcePoint>& points);

// Fig. 4: y against z, the flight and its path averaged over each stroke period.
PlotFigure trajectory_figure(const std::vector<physics::TrajectorySample>& samples,
                             double stroke_period_s);

// c(x_s) of the scene's wing beside the paper's three shapes at its L and W.
PlotFigure planform_figure(const physics::ButterflyParams& butterfly, int samples = 400);

// A planned flight: the path seen from above and from the side, with its
// waypoints and the flown (beat-averaged) body centre, and the bank over time.
PlotFigure plan_figure(const plan::PathSpec& path, const plan::ReferencePath& reference,
                       const std::vector<physics::TrajectorySample>& flown, double stroke_period_s);

}  // namespace papilio::io
