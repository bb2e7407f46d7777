#pragma once
// Figures drawn by gnuplot, driven as a program (Debian's gnuplot-nox): we
// write each series as a data file and the figure as a script into a staging
// folder beside the output, run `gnuplot script`, and move the picture into
// place only when gnuplot succeeded, so a plot on disk is whole or absent.
// gnuplot rather than PLplot: its cairo PNG and its SVG terminals are in
// one Debian package with no plotting code of ours to keep, and a child
// process is stopped with papilio (io/file/child_process.h).

#include <cstdint>
#include <filesystem>

#include "io/plot/plot_figure.h"

namespace papilio::io {

// InputError unless `out` ends in .png or .svg (naming the option).
void check_plot_path(const std::filesystem::path& out, const std::string& option);

// Every how many RK4 steps a plot samples a flight of `steps`: about 20,000
// samples at most, evenly spaced (a path may last an hour).
inline std::int64_t plot_stride(std::int64_t steps) {
  constexpr std::int64_t kMaxPlotSamples = 20000;
  return steps > kMaxPlotSamples ? (steps + kMaxPlotSamples - 1) / kMaxPlotSamples : 1;
}

// Draws `figure` into `out` (.png: cairo, .svg). InputError when gnuplot is
// not installed (naming the package) or the folder cannot be written;
// std::runtime_error with gnuplot's last lines when it fails.
void write_plot(const PlotFigure& figure, const std::filesystem::path& out);

// The gnuplot script for `figure`, reading series s of panel p from
// data_file(p, s) and writing `picture` (what write_plot runs; for tests).
std::string gnuplot_script(const PlotFigure& figure, const std::filesystem::path& picture,
                           const std::filesystem::path& data_folder);

}  // namespace papilio::io
