// Figures drawn by gnuplot (io/plot/gnuplot_writer.h): a PNG or SVG on disk
// is whole, nothing else is left, and bad input is an InputError.
#include "io/plot/gnuplot_writer.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "base/input_error.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("papilio_plot_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

PlotFigure sine_figure() {
  PlotFigure f;
  f.title = "a test's figure";
  PlotPanel a{"sine", "t [s]", "y [m]", {}, false};
  PlotSeries s{"sin t", {}, {}, PlotStyle::line};
  PlotSeries c{"cos t (dashed)", {}, {}, PlotStyle::dashed};
  for (int i = 0; i <= 100; ++i) {
    s.x.push_back(i * 0.1);
    s.y.push_back(std::sin(i * 0.1));
    c.x.push_back(i * 0.1);
    c.y.push_back(std::cos(i * 0.1));
  }
  a.series = {s, c};
  PlotPanel b{
      "points", "x [m]", "z [m]", {{"marks", {0, 1, 2}, {0, 1, 0}, PlotStyle::points}}, true};
  f.panels = {a, b};
  return f;
}

TEST(GnuplotWriter, APngIsWholeAndNothingElseIsLeft) {
  const fs::path dir = fresh("png");
  write_plot(sine_figure(), dir / "fig.png");
  const std::string png = read(dir / "fig.png");
  ASSERT_GT(png.size(), 2000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);  // the staging folder is gone
  fs::remove_all(dir);
}

TEST(GnuplotWriter, AnSvgCarriesTheTitlesAxesAndLegend) {
  const fs::path dir = fresh("svg");
  write_plot(sine_figure(), dir / "fig.svg");
  const std::string svg = read(dir / "fig.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  for (const char* text : {"sine", "sin t", "marks", "points"})
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  fs::remove_all(dir);
}

TEST(GnuplotWriter, TheScriptQuotesLabelsAndLaysOutEveryPanel) {
  PlotFigure f = sine_figure();
  f.panels[0].series[0].label = "it's";
  const std::string script = gnuplot_script(f, "/tmp/x.png", "/tmp/d");
  EXPECT_NE(script.find("set multiplot layout 2,1"), std::string::npos);
  EXPECT_NE(script.find("'it''s'"), std::string::npos);
  EXPECT_NE(script.find("set size ratio -1"), std::string::npos);  // the equal-scale panel
  EXPECT_NE(script.find("pngcairo"), std::string::npos);
  EXPECT_NE(gnuplot_script(f, "/tmp/x.svg", "/tmp/d").find("set terminal svg"), std::string::npos);
}

TEST(GnuplotWriter, BadNamesAndAMissingGnuplotAreInputErrors) {
  const fs::path dir = fresh("bad");
  try {
    write_plot(sine_figure(), dir / "fig.jpg");
    FAIL() << "a .jpg was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".png or .svg"), std::string::npos) << e.what();
  }
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", "/nonexistent", 1);
  try {
    write_plot(sine_figure(), dir / "fig.png");
    ADD_FAILURE() << "no gnuplot, yet a plot";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("apt-get install gnuplot-nox"), std::string::npos)
        << e.what();
  }
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THROW(check_plot_path(dir / "a\nb.png", "--plot"), InputError);
  // A relative name that looks like one of gnuplot's pipes is still a file.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  write_plot(sine_figure(), "|touch pwned.png");
  fs::current_path(cwd);
  EXPECT_TRUE(fs::exists(dir / "|touch pwned.png"));
  EXPECT_FALSE(fs::exists(dir / "pwned.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace papilio::io
