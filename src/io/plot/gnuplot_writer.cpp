#include "io/plot/gnuplot_writer.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/file/atomic_file.h"
#include "io/file/child_process.h"
#include "io/file/file_names.h"
#include "io/file/output_format.h"
#include "io/file/staging.h"

namespace papilio::io {
namespace {

// A gnuplot single-quoted string: a quote inside is doubled.
std::string quoted(const std::string& text) {
  std::string out(1, '\'');
  out.reserve(text.size() + 8);
  for (char c : text) {
    if (c == '\'') out.push_back('\'');  // doubled
    out.push_back(c == '\n' ? ' ' : c);
  }
  out.push_back('\'');
  return out;
}

std::filesystem::path data_file(const std::filesystem::path& folder, std::size_t panel,
                                std::size_t series) {
  std::string name(1, 'p');
  name.append(std::to_string(panel)).append("_s").append(std::to_string(series)).append(".dat");
  return folder / name;
}

std::string series_data(const PlotSeries& s) {
  std::string out;
  char line[64];
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      out += "\n";  // a gap in the line
      continue;
    }
    const int k = std::snprintf(line, sizeof line, "%.9g %.9g\n", s.x[i], s.y[i]);
    out.append(line, static_cast<std::size_t>(k));
  }
  return out;
}

bool has_point(const PlotSeries& s) {
  for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) return true;
  return false;
}

const char* style_of(PlotStyle style) {
  switch (style) {
    case PlotStyle::dashed:
      return "with lines lw 2 dt 2";
    case PlotStyle::points:
      return "with points pt 7 ps 1.2";
    case PlotStyle::line:
      break;
  }
  return "with lines lw 2";
}

}  // namespace

void check_plot_path(const std::filesystem::path& out, const std::string& option) {
  const std::string ext = lowercase_extension(out);
  if (ext.size() < 2 || !output_format_named(ext.substr(1), kPlot))
    throw InputError(option + " " + out.string() + ": a plot is written as " +
                     output_format_names(kPlot, "."));
  // The path goes into gnuplot's script as a quoted string: no line breaks.
  for (char c : out.string())
    if (static_cast<unsigned char>(c) < 0x20)
      throw InputError(option + ": the file name holds a control character");
  if (!find_program_on_path("gnuplot"))
    throw InputError(option +
                     " needs gnuplot, and `gnuplot` is not on PATH; install Debian's "
                     "package: apt-get install gnuplot-nox");
}

std::string gnuplot_script(const PlotFigure& figure, const std::filesystem::path& picture,
                           const std::filesystem::path& data_folder) {
  std::ostringstream g;
  const bool svg = lowercase_extension(picture) == ".svg";
  g << "set terminal " << (svg ? "svg" : "pngcairo") << " size " << figure.width_px << ","
    << figure.height_px << (svg ? " dynamic background rgb 'white'" : "")
    << " enhanced font 'Sans,11'\n";
  g << "set output " << quoted(picture.string()) << "\n";
  g << "set grid\nset key outside right top\nset datafile missing 'NaN'\n";
  g << "set multiplot layout " << std::max<std::size_t>(1, figure.panels.size()) << ",1 title "
    << quoted(figure.title) << "\n";
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const PlotPanel& panel = figure.panels[p];
    g << "set title " << quoted(panel.title) << "\n";
    g << "set xlabel " << quoted(panel.x_label) << "\nset ylabel " << quoted(panel.y_label) << "\n";
    g << (panel.equal_scale ? "set size ratio -1\n" : "set size noratio\n");
    // A series with no point is left out (gnuplot cannot scale an axis on nothing).
    std::vector<std::size_t> drawn;
    for (std::size_t s = 0; s < panel.series.size(); ++s)
      if (has_point(panel.series[s])) drawn.push_back(s);
    if (drawn.empty()) {
      g << "plot [0:1] [0:1] NaN notitle\n";
      continue;
    }
    g << "plot ";
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      const PlotSeries& series = panel.series[drawn[k]];
      g << (k ? ", \\\n     " : "") << quoted(data_file(data_folder, p, drawn[k]).string())
        << " using 1:2 " << style_of(series.style)
        << (series.color > 0 ? " lc " + std::to_string(series.color) : std::string()) << " title "
        << quoted(series.label);
    }
    g << "\n";
  }
  g << "unset multiplot\nset output\n";
  return g.str();
}

void write_plot(const PlotFigure& figure, const std::filesystem::path& out) {
  check_plot_path(out, "plot");
  const std::optional<std::filesystem::path> gnuplot = find_program_on_path("gnuplot");
  if (!gnuplot)
    throw InputError(
        "a plot needs gnuplot, and `gnuplot` is not on PATH; install Debian's "
        "package: apt-get install gnuplot-nox");
  const StagingFolder work(out);
  // Absolute, so no name in the script starts with '|' or '<' (gnuplot's pipes).
  const std::filesystem::path folder = std::filesystem::absolute(work.path());
  const std::filesystem::path picture = folder / ("plot" + lowercase_extension(out));
  for (std::size_t p = 0; p < figure.panels.size(); ++p)
    for (std::size_t s = 0; s < figure.panels[p].series.size(); ++s)
      write_file_atomically(data_file(folder, p, s), series_data(figure.panels[p].series[s]));
  const std::filesystem::path script = folder / "figure.gp";
  write_file_atomically(script, gnuplot_script(figure, picture, folder));
  throw_if_stop_requested();
  const std::filesystem::path log = folder / "gnuplot.log";
  const int status = run_program({gnuplot->string(), script.string()}, log, folder);
  std::error_code error;
  if (status != 0 || !std::filesystem::is_regular_file(picture, error) ||
      std::filesystem::file_size(picture, error) == 0)
    throw std::runtime_error("gnuplot could not draw " + out.string() + " (exit " +
                             std::to_string(status) + "); the end of its output:\n" +
                             log_tail(log, 10));
  std::filesystem::rename(picture, out);
}

}  // namespace papilio::io
