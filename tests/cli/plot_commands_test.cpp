// --plot (docs/plots.md): Fig. 3, Fig. 4, the planform and a planned
// flight drawn by gnuplot, through the real binary; the figures' data
// checked where it is built (io/plot/figures.h).
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "io/plot/figures.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PlotCommands, EveryPlotIsWrittenWhole) {
  const fs::path dir = fresh_folder("plots", "all");
  std::ofstream(dir / "path.toml") << "[[path.waypoint]]\nposition_m = [0, 0, 4]\n"
                                      "[[path.waypoint]]\nposition_m = [1.5, 0.3, 6]\n";
  struct Case {
    std::string command, file;
  };
  for (const Case& c :
       {Case{"analyze forces --plot", "fig3.svg"},
        Case{"simulate --set simulation.duration_s=4 --plot", "fig4.png"},
        Case{"analyze planform --set butterfly.wing_shape=mesh --plot", "planform.svg"},
        Case{"plan --scene " + (dir / "path.toml").string() + " --out " + (dir / "c.csv").string() +
                 " --plot",
             "plan.png"}}) {
    const CommandResult r = run_papilio(c.command + " " + (dir / c.file).string());
    ASSERT_EQ(r.exit_code, 0) << c.command << ": " << r.err;
    const std::string bytes = read(dir / c.file);
    if (c.file.ends_with(".png")) {
      EXPECT_EQ(bytes.substr(1, 3), "PNG") << c.file;
      EXPECT_GT(bytes.size(), 10000u) << c.file;
    } else {
      EXPECT_NE(bytes.find("</svg>"), std::string::npos) << c.file;
    }
  }
  // The legends are the figures' own.
  EXPECT_NE(read(dir / "fig3.svg").find("m/s, downstroke"), std::string::npos);
  EXPECT_NE(read(dir / "planform.svg").find("the paper"), std::string::npos);
  // Only the outputs: no staging folder is left.
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
}

TEST(PlotCommands, AForcesPlotAloneLeavesStdoutToIt) {
  const fs::path dir = fresh_folder("plots", "quiet");
  const CommandResult r = run_papilio("analyze forces --plot " + (dir / "f.png").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
}

TEST(PlotCommands, ABadPlotNameIsExitTwoAndWritesNothing) {
  const fs::path dir = fresh_folder("plots", "bad");
  for (const std::string command :
       {"simulate --plot", "analyze forces --plot", "analyze planform --plot"}) {
    const CommandResult r = run_papilio(command + " " + (dir / "f.jpg").string());
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(
        r.err.find("--plot " + (dir / "f.jpg").string() + ": a plot is written as .png or .svg"),
        std::string::npos)
        << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(PlotCommands, PlanformCsvIsTheChordAlongTheSpan) {
  const CommandResult r = run_papilio(
      "analyze planform --set butterfly.wing_shape=widening --set butterfly.wing_length_m=0.05 "
      "--set butterfly.wing_width_m=0.03");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x_s_m,chord_m");
  int rows = 0;
  double x = -1, c = -1;
  while (std::getline(in, line)) {
    ++rows;
    std::sscanf(line.c_str(), "%lf,%lf", &x, &c);
    EXPECT_NEAR(c, 0.03 * x / 0.05, 1e-9) << line;  // widening: W x / L
  }
  EXPECT_EQ(rows, 201);
  EXPECT_NEAR(x, 0.05, 1e-12);
}

TEST(Figures, Fig3HasBothForcesPerSpeedAndStrokeInMillinewtons) {
  std::vector<physics::ForcePoint> points;
  for (double vz : {0.0, 2.0})
    for (bool up : {true, false})
      for (int i = 0; i < 3; ++i) points.push_back({vz, up, 0.1 * i, 0.001 * (i + 1), -0.002});
  const io::PlotFigure f = io::forces_figure(points);
  ASSERT_EQ(f.panels.size(), 2u);
  ASSERT_EQ(f.panels[0].series.size(), 4u);
  const io::PlotSeries& first = f.panels[0].series[0];
  EXPECT_EQ(first.label, "v_z = 0 m/s, upstroke");
  EXPECT_NEAR(first.y[2], 3.0, 1e-12);                          // 0.003 N in mN
  EXPECT_NEAR(first.x[1], 0.1 * 180 / 3.14159265358979, 1e-9);  // degrees
  EXPECT_NEAR(f.panels[1].series[3].y[0], -2.0, 1e-12);
  // A speed's two strokes share a colour; the downstroke is dashed.
  EXPECT_EQ(f.panels[0].series[0].color, f.panels[0].series[1].color);
  EXPECT_NE(f.panels[0].series[0].color, f.panels[0].series[2].color);
  EXPECT_EQ(f.panels[0].series[1].style, io::PlotStyle::dashed);
}

TEST(Figures, Fig4IsHeightAgainstDistanceWithTheBeatMean) {
  std::vector<physics::TrajectorySample> samples;
  for (int i = 0; i <= 100; ++i) {
    physics::TrajectorySample s;
    s.t_s = 0.01 * i;
    s.state.z_m = 0.03 * i;
    s.state.y_m = 0.01 * std::sin(2 * 3.14159265358979 * 10 * s.t_s);  // a 10 Hz bob
    samples.push_back(s);
  }
  const io::PlotFigure f = io::trajectory_figure(samples, 0.1);
  ASSERT_EQ(f.panels.size(), 1u);
  ASSERT_EQ(f.panels[0].series.size(), 2u);
  EXPECT_EQ(f.panels[0].series[0].x.size(), 101u);
  EXPECT_NEAR(f.panels[0].series[0].x[100], 3.0, 1e-12);
  // Averaged over a stroke period, the bob is gone in the middle of the run.
  EXPECT_NEAR(f.panels[0].series[1].y[50], 0.0, 1e-3);
}

}  // namespace
}  // namespace papilio::testing
