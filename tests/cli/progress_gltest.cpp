// `render --progress openjd|json`: the lines a scheduler reads on stdout,
// from real runs, whole and interrupted. After a stop the last line is what
// is on disk.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/command_line.h"
#include "support/signalled_run.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  return names;
}

std::string frame_file(std::int64_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "f_%04lld.png", static_cast<long long>(frame));
  return name;
}

// Each openjd_progress value, in order; every other line must be a status.
std::vector<double> openjd_percents(const std::vector<std::string>& lines) {
  std::vector<double> percents;
  for (const std::string& line : lines) {
    if (line.rfind("openjd_progress: ", 0) == 0) {
      percents.push_back(std::stod(line.substr(17)));
    } else {
      EXPECT_EQ(line.rfind("openjd_status: ", 0), 0u) << "not an OpenJD line: " << line;
    }
  }
  return percents;
}

TEST(RenderProgressGLTest, OpenjdReportsAWholeRunToOneHundredPercent) {
  const fs::path dir = fresh_folder("progress", "openjd_whole");
  const CommandResult r = run_papilio(
      "render --quiet --progress openjd --size 160x90 --frames 0-9 "
      "--output " +
      (dir / "f_####.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "") << "--quiet: nothing on stderr";
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front().rfind("openjd_status: ", 0), 0u) << lines.front();
  const std::vector<double> percents = openjd_percents(lines);
  ASSERT_EQ(percents.size(), 11u) << r.out;  // 0, then one a frame
  for (std::size_t i = 1; i < percents.size(); ++i) EXPECT_GT(percents[i], percents[i - 1]);
  EXPECT_DOUBLE_EQ(percents.back(), 100.0);
  EXPECT_EQ(lines.back(), "openjd_status: done: 10 frames written, 0 skipped");
  EXPECT_EQ(files_in(dir).size(), 10u);
}

TEST(RenderProgressGLTest, JsonNamesEveryFrameOnceWithItsCountAndRate) {
  const fs::path dir = fresh_folder("progress", "json_whole");
  const CommandResult r = run_papilio(
      "render --progress json --size 160x90 --frames 0-7:2,20 "
      "--output " +
      (dir / "f_####.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("render:"), std::string::npos)
      << "the lines replace the human one: " << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 5u) << r.out;
  std::set<std::int64_t> frames;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto j = nlohmann::json::parse(lines[i]);
    frames.insert(j.at("frame").get<std::int64_t>());
    EXPECT_EQ(j.at("done"), static_cast<int>(i + 1));
    EXPECT_EQ(j.at("total"), 5);
    ASSERT_TRUE(j.at("fps").is_number()) << lines[i];
    EXPECT_GT(j.at("fps").get<double>(), 0.0);
    EXPECT_GE(j.at("eta_s").get<double>(), 0.0);
  }
  EXPECT_EQ(frames, (std::set<std::int64_t>{0, 2, 4, 6, 20}));
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(lines.back()).at("eta_s").get<double>(), 0.0);
}

TEST(RenderProgressGLTest, AFailedOpenjdRunSaysWhyOnAFailLine) {
  const fs::path dir = fresh_folder("progress", "openjd_fail");
  const CommandResult r = run_papilio("render --progress openjd --frames 5000 --output " +
                                      (dir / "f_####.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("openjd_fail: ", 0), 0u) << r.out;
  EXPECT_NE(lines.back().find("5000"), std::string::npos) << "names the frame: " << lines.back();
  EXPECT_NE(r.err.find("5000"), std::string::npos) << "stderr keeps the error: " << r.err;
  EXPECT_TRUE(files_in(dir).empty());
}

// A long render stopped once three frames are reported.
struct StoppedRender {
  Stopped stopped;
  std::vector<std::string> lines;
  std::set<std::string> on_disk;
};

StoppedRender render_then_stop(const std::string& name, const std::string& format,
                               std::vector<std::string> more = {}, std::size_t lines_before = 6) {
  const fs::path dir = fresh_folder("progress", name);
  const fs::path frames = dir / "frames";
  fs::create_directories(frames);
  const fs::path out = dir / "stdout.txt";
  StoppedRender r;
  std::vector<std::string> args = {"render", "--quiet", "--progress", format,
                                   "--size", "160x90",  "--output",   "f_####.png"};
  args.insert(args.end(), more.begin(), more.end());
  r.stopped = run_and_signal(
      frames, args, SIGINT,
      [&out, lines_before] { return lines_of(file_text(out)).size() >= lines_before; }, out);
  r.lines = lines_of(file_text(out));
  r.on_disk = files_in(frames);
  return r;
}

TEST(RenderProgressGLTest, AnInterruptedJsonRunsLastLineIsWhatIsOnDisk) {
  const StoppedRender r = render_then_stop("json_stopped", "json");
  EXPECT_EQ(r.stopped.exit_code, 130);
  ASSERT_FALSE(r.lines.empty());
  const auto last = nlohmann::json::parse(r.lines.back());
  EXPECT_EQ(last.at("done").get<std::size_t>(), r.on_disk.size());
  EXPECT_LT(r.on_disk.size(), 1201u) << "the render was not stopped";
  // Every frame named is on disk, and every file on disk was named.
  std::set<std::string> named;
  for (const std::string& line : r.lines)
    named.insert(frame_file(nlohmann::json::parse(line).at("frame").get<std::int64_t>()));
  EXPECT_EQ(named, r.on_disk);
}

TEST(RenderProgressGLTest, AnInterruptedOpenjdRunsLastPercentIsWhatIsOnDisk) {
  const StoppedRender r = render_then_stop("openjd_stopped", "openjd");
  EXPECT_EQ(r.stopped.exit_code, 130);
  const std::vector<double> percents = openjd_percents(r.lines);
  ASSERT_FALSE(percents.empty());
  const std::size_t total = 1201;  // the default clip: 20 s at 60 fps, frames 0-1200
  // Printed to 0.01 %: within half of that of the share on disk.
  EXPECT_NEAR(percents.back(), 100.0 * static_cast<double>(r.on_disk.size()) / total, 0.005 + 1e-9);
  EXPECT_EQ(r.lines.back(), "openjd_status: interrupted: " + std::to_string(r.on_disk.size()) +
                                " frames written, 0 skipped, of 1201");
}

// Stopped inside a frame's 64 sub-frames, not between frames: the same
// last lines.
TEST(RenderProgressGLTest, AStopInsideAFramesSubFramesStillEndsWithItsStatus) {
  const StoppedRender r =
      render_then_stop("openjd_stopped_in_frame", "openjd", {"--motion-blur", "64"}, 4);
  EXPECT_EQ(r.stopped.exit_code, 130);
  const std::vector<double> percents = openjd_percents(r.lines);
  ASSERT_FALSE(percents.empty());
  EXPECT_NEAR(percents.back(), 100.0 * static_cast<double>(r.on_disk.size()) / 1201.0,
              0.005 + 1e-9);
  EXPECT_EQ(r.lines.back(), "openjd_status: interrupted: " + std::to_string(r.on_disk.size()) +
                                " frames written, 0 skipped, of 1201");
}

TEST(RenderProgressGLTest, ABadSceneKeyIsAnOpenjdFailLineToo) {
  const CommandResult r = run_papilio("render --progress openjd --set flock.count=-3");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out.rfind("openjd_fail: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("flock.count"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace papilio::testing
