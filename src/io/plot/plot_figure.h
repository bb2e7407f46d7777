#pragma once
// A figure as plain data (docs/plots.md): panels stacked top to bottom, each
// with its axes' titles and units and its labelled series, for a plotting
// program to draw (io/plot/gnuplot_writer.h).

#include <string>
#include <vector>

namespace papilio::io {

enum class PlotStyle { line, dashed, points };

struct PlotSeries {
  std::string label;  // the legend's entry
  std::vector<double> x, y;
  PlotStyle style = PlotStyle::line;
  int color = 0;  // 1, 2, ...: series of one colour belong together; 0: the next colour
};

struct PlotPanel {
  std::string title;
  std::string x_label, y_label;  // with units: "phi [deg]"
  std::vector<PlotSeries> series;
  bool equal_scale = false;  // a metre on x is a metre on y (a path seen from above)
};

struct PlotFigure {
  std::string title;
  std::vector<PlotPanel> panels;
  int width_px = 1000;
  int height_px = 700;
};

}  // namespace papilio::io
