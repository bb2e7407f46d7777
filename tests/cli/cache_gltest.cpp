// `simulate --cache` then `render --cache` and `export --cache`: frames,
// sidecars and exports are byte for byte those of a run without the cache;
// a cache made for another scene or setting, or a broken one, is exit 2
// naming the difference, with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

const std::string kFlock = " --set flock.count=12 --set simulation.duration_s=2";

// Every file of `a` has the same bytes in `b`, and `b` holds no other.
void expect_same_files(const fs::path& a, const fs::path& b) {
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(a)) {
    const fs::path other = b / entry.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(file_text(entry.path()), file_text(other)) << entry.path().filename();
    ++files;
  }
  std::size_t others = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(b)) ++others;
  EXPECT_EQ(files, others);
  EXPECT_GT(files, 0u);
}

TEST(FlightCacheGLTest, AFlocksFramesAndSidecarsFromTheCacheAreThoseWithoutIt) {
  const fs::path dir = fresh_folder("cache", "flock");
  const std::string cache = (dir / "flock.papilio-cache").string();
  const CommandResult made = run_papilio("simulate --quiet --cache " + cache + kFlock);
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const std::string frames = " --frames 0-2,60,120 --sidecar --size 160x90 --output ";
  ASSERT_EQ(run_papilio("render --quiet" + kFlock + frames + (dir / "plain/f_####.png").string())
                .exit_code,
            0);
  const CommandResult cached = run_papilio("render --quiet --cache " + cache + kFlock + frames +
                                           (dir / "cached/f_####.png").string());
  ASSERT_EQ(cached.exit_code, 0) << cached.err;
  expect_same_files(dir / "plain", dir / "cached");
  // The look is the render's own: another size and samples from the same cache.
  const std::string look = " --frames 30 --size 120x68 --msaa 1 --camera side --output ";
  ASSERT_EQ(run_papilio("render --quiet" + kFlock + look + (dir / "plain_look/f_####.png").string())
                .exit_code,
            0);
  const CommandResult looked = run_papilio("render --quiet --cache " + cache + kFlock + look +
                                           (dir / "cached_look/f_####.png").string());
  ASSERT_EQ(looked.exit_code, 0) << looked.err;
  expect_same_files(dir / "plain_look", dir / "cached_look");
}

TEST(FlightCacheGLTest, APlannedPathsFramesAndExportFromTheCacheAreThoseWithoutIt) {
  const fs::path dir = fresh_folder("cache", "planned");
  const fs::path scene = dir / "path.toml";
  std::ofstream(scene) << "[path]\ncruise_speed_m_s = 1.5\n"
                          "[[path.waypoint]]\nposition_m = [0.3, 0.2, 1.5]\n"
                          "[[path.waypoint]]\nposition_m = [0.0, 0.0, 3.0]\nhover_s = 0.3\n";
  const std::string s = " --scene " + scene.string();
  const std::string cache = (dir / "path.papilio-cache").string();
  ASSERT_EQ(run_papilio("simulate --quiet --cache " + cache + s).exit_code, 0);
  const std::string frames = " --frames 0,45-47,100 --sidecar --size 160x90 --output ";
  ASSERT_EQ(
      run_papilio("render --quiet" + s + frames + (dir / "plain/f_####.png").string()).exit_code,
      0);
  ASSERT_EQ(run_papilio("render --quiet --cache " + cache + s + frames +
                        (dir / "cached/f_####.png").string())
                .exit_code,
            0);
  expect_same_files(dir / "plain", dir / "cached");
  fs::create_directories(dir / "export_plain");
  fs::create_directories(dir / "export_cached");
  ASSERT_EQ(run_papilio("export --quiet" + s + " --frames 10-90 --out " +
                        (dir / "export_plain/flight.glb").string())
                .exit_code,
            0);
  const CommandResult exported =
      run_papilio("export --quiet --cache " + cache + s + " --frames 10-90 --out " +
                  (dir / "export_cached/flight.glb").string());
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  expect_same_files(dir / "export_plain", dir / "export_cached");
}

// Exit 2, the message holds `needle`, and the output folder holds nothing.
void expect_refused(const std::string& args, const fs::path& out, const std::string& needle) {
  const CommandResult r =
      run_papilio(args + " --frames 0 --size 160x90 --output " + (out / "f_####.png").string());
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "written: " << out;
}

TEST(FlightCacheGLTest, ACacheForAnotherRunOrABrokenOneIsExitTwoNamingWhy) {
  const fs::path dir = fresh_folder("cache", "refused");
  const fs::path scene = dir / "flock.toml";
  std::ofstream(scene) << "[flock]\ncount = 12\n[simulation]\nduration_s = 2\n";
  const std::string s = " --scene " + scene.string();
  const fs::path cache = dir / "flock.papilio-cache";
  ASSERT_EQ(run_papilio("simulate --quiet --cache " + cache.string() + s).exit_code, 0);
  const std::string use = "render --cache " + cache.string() + s;
  expect_refused(use + " --set flock.count=13", dir / "out1", "this run adds 'set flock.count=13'");
  expect_refused(use + " --fps 30", dir / "out2", "render.fps was 60, now 30");
  expect_refused(use + " --set render.motion_blur_samples=4", dir / "out3",
                 "render.motion_blur_samples was 0, now 4");
  std::ofstream(scene, std::ios::app) << "[butterfly]\nmass_kg = 0.33e-3\n";
  expect_refused(use, dir / "out4", "the scene file is not the one it was made from");
  // Broken: cut short, or not a cache at all.
  std::ofstream(scene, std::ios::trunc) << "[flock]\ncount = 12\n[simulation]\nduration_s = 2\n";
  const std::string whole = file_text(cache);
  std::ofstream(cache, std::ios::binary | std::ios::trunc) << whole.substr(0, whole.size() / 3);
  expect_refused(use, dir / "out5", "not a usable papilio flight cache: truncated");
  expect_refused("render --cache " + scene.string() + s, dir / "out6", "does not start as one");
  // What simulate --cache does not do.
  const CommandResult both =
      run_papilio("simulate --summary --cache " + (dir / "x.papilio-cache").string() + s);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("writes the flight cache alone"), std::string::npos) << both.err;
  EXPECT_FALSE(fs::exists(dir / "x.papilio-cache"));
}

}  // namespace
}  // namespace papilio::testing
