// Ctrl-C and SIGTERM stop a render between frames: exit 128 + the signal,
// every PNG on disk whole, no temporary file left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "io/image/image_decode.h"
#include "support/command_line.h"
#include "support/decoded_video.h"
#include "support/read_exr.h"
#include "support/signalled_run.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

// Ready after `delay`.
Stopped run_and_signal_after(const fs::path& dir, const std::vector<std::string>& args,
                             int signal_number, std::chrono::milliseconds delay) {
  const auto at = std::chrono::steady_clock::now() + delay;
  return run_and_signal(dir, args, signal_number,
                        [at] { return std::chrono::steady_clock::now() >= at; });
}

// A long render, signalled once its first frame is on disk.
Stopped render_and_signal(const fs::path& dir, int signal_number) {
  return run_and_signal(dir, {"render", "--quiet", "--size", "160x90", "--output", "f_####.png"},
                        signal_number, [&dir] { return fs::exists(dir / "f_0000.png"); });
}

void expect_only_whole_frames(const fs::path& dir) {
  std::size_t frames = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.front(), 'f') << "left behind: " << name;
    EXPECT_NO_THROW(io::read_image_file(entry.path())) << name;
    ++frames;
  }
  EXPECT_GT(frames, 0u);
  EXPECT_LT(frames, 1201u) << "the render was not stopped";
}

// A render signalled after its first frame ends with 128 + the signal and
// leaves only whole frames.
void expect_render_stops(const std::string& name, int signal_number, int exit_code) {
  const fs::path dir = fresh_folder("signals", name);
  const Stopped s = render_and_signal(dir, signal_number);
  EXPECT_EQ(s.exit_code, exit_code);
  // Liveness, not a benchmark: the render checks between frames (a few ms each here).
  EXPECT_LT(s.seconds_to_exit, 10.0);
  expect_only_whole_frames(dir);
}

TEST(SignalsGLTest, SigintStopsTheRenderWithExit130) { expect_render_stops("sigint", SIGINT, 130); }

TEST(SignalsGLTest, SigtermStopsTheRenderWithExit143) {
  expect_render_stops("sigterm", SIGTERM, 143);
}

// SIGHUP (an ssh session dropping) is a stop like SIGTERM: exit 129, and a
// video stopped so is a shorter clip with no temporary file beside it.
TEST(SignalsGLTest, SighupStopsARenderLikeSigtermWithExit129) {
  expect_render_stops("sighup", SIGHUP, 129);
  const fs::path video_dir = fresh_folder("signals", "sighup_video");
  const Stopped v = run_and_signal_after(
      video_dir, {"render", "--quiet", "--size", "320x180", "--output", "h.mp4"}, SIGHUP,
      std::chrono::milliseconds(1500));
  EXPECT_EQ(v.exit_code, 129);
  for (const auto& e : fs::directory_iterator(video_dir))
    EXPECT_EQ(e.path().filename().string(), "h.mp4") << "left behind";
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    names.push_back(e.path().filename().string());
  return names;
}

TEST(SignalsGLTest, HugeMotionBlurStopsWithinAFrame) {
  const fs::path dir = fresh_folder("signals", "blur");
  // 64 sub-frames at 1280x720: a frame takes seconds, so the stop is seen inside it.
  const Stopped s = run_and_signal_after(
      dir, {"render", "--quiet", "--motion-blur", "64", "--output", "f_####.png"}, SIGTERM,
      std::chrono::milliseconds(1500));
  EXPECT_EQ(s.exit_code, 143);
  EXPECT_LT(s.seconds_to_exit, 2.0) << "one sub-frame is a few tens of ms";
  for (const std::string& name : names_in(dir))
    EXPECT_NE(name.front(), '.') << "left behind: " << name;
}

TEST(SignalsGLTest, ALongSimulationStopsAndLeavesNoFile) {
  const fs::path dir = fresh_folder("signals", "simulate");
  // 20,000 s of flight: 2.4e8 steps, about 20 s of computing.
  const Stopped s = run_and_signal_after(
      dir,
      {"simulate", "--set", "simulation.duration_s=20000", "--stride", "100", "--out", "long.csv"},
      SIGINT, std::chrono::milliseconds(500));
  EXPECT_EQ(s.exit_code, 130);
  EXPECT_LT(s.seconds_to_exit, 2.0);
  EXPECT_TRUE(names_in(dir).empty()) << names_in(dir).front();
}

TEST(SignalsGLTest, AFlockStopsOnEveryThreadWithinASecond) {
  const fs::path dir = fresh_folder("signals", "flock");
  // 10,000 butterflies: a minute and more of computing on two cores.
  const Stopped s = run_and_signal_after(dir, {"simulate", "--set", "flock.count=10000"}, SIGTERM,
                                         std::chrono::milliseconds(1500));
  EXPECT_EQ(s.exit_code, 143);
  EXPECT_LT(s.seconds_to_exit, 1.0) << "each thread checks every 4096 steps (~0.3 ms)";
}

// A flock's render, stopped while its members are baked and then while its
// frames are drawn: exit 143, and only whole frames on disk.
TEST(SignalsGLTest, AFlocksRenderStopsWhileBakingAndWhileDrawing) {
  const fs::path dir = fresh_folder("signals", "flock_render");
  // Baking 300 members over 4 s takes about 1.5 s; then 241 frames to draw.
  for (const int delay_ms : {500, 4000}) {
    const Stopped s = run_and_signal_after(
        dir,
        {"render", "--set", "flock.count=300", "--set", "simulation.duration_s=4", "--size",
         "320x180", "--output", "f_#.png"},
        SIGTERM, std::chrono::milliseconds(delay_ms));
    EXPECT_EQ(s.exit_code, 143) << delay_ms << " ms";
    EXPECT_LT(s.seconds_to_exit, 1.0) << delay_ms << " ms";
    for (const std::string& name : names_in(dir)) {
      EXPECT_EQ(name.rfind("f_", 0), 0u) << name << ": a temporary file was left";
      EXPECT_TRUE(io::read_image_file(dir / name).width == 320) << name;
    }
  }
}

// A flock planned on a path and kept apart (~10 s of planning on two cores),
// stopped while the members plan on their own and while they give way.
TEST(SignalsGLTest, AGroupPlanStopsWithinASecond) {
  const fs::path dir = fresh_folder("signals", "group_plan");
  for (const int delay_ms : {700, 5000}) {
    const Stopped s = run_and_signal_after(
        dir,
        {"render", "--scene", PAPILIO_SOURCE_DIR "/docs/scenes/flock_path.toml", "--set",
         "flock.count=200", "--set", "flock.separation_m=0.12", "--set",
         "flock.scatter_m=[1.5, 0.4, 1.5]", "--size", "64x36", "--output", "f_#.png"},
        SIGTERM, std::chrono::milliseconds(delay_ms));
    EXPECT_EQ(s.exit_code, 143) << delay_ms << " ms";
    EXPECT_LT(s.seconds_to_exit, 1.0) << delay_ms << " ms";
    EXPECT_TRUE(names_in(dir).empty()) << delay_ms << " ms: " << names_in(dir).front();
  }
}

TEST(SignalsGLTest, ABigExportStopsAndLeavesNoStagingFolder) {
  const fs::path dir = fresh_folder("signals", "export");
  // The largest export allowed, 200,000 keys (about a second and a half in all), stopped at
  // several points, including inside assimp's export, which cannot be stopped midway.
  for (const int delay_ms : {100, 500, 800}) {
    const Stopped s = run_and_signal_after(
        dir, {"export", "--format", "glb", "--fps", "9999", "--out", "big.glb"}, SIGTERM,
        std::chrono::milliseconds(delay_ms));
    EXPECT_EQ(s.exit_code, 143) << delay_ms << " ms";
    // Liveness, not a benchmark: about half a second inside assimp at worst (measured 0.55 s).
    EXPECT_LT(s.seconds_to_exit, 2.0) << delay_ms << " ms";
    const auto left = names_in(dir);
    EXPECT_TRUE(left.empty()) << delay_ms << " ms: " << left.front();
  }
}

// A stopped video is finalized as a shorter clip that plays (the frames
// encoded so far), never a broken container, and nothing else is left.
TEST(SignalsGLTest, AStoppedVideoIsAShorterClipThatPlays) {
  for (const char* name : {"clip.mp4", "clip.webm", "clip.mov"}) {
    SCOPED_TRACE(name);
    const fs::path dir = fresh_folder("signals", std::string("video_") + name);
    // Signalled once the encoder has written its first packets.
    const Stopped s = run_and_signal(
        dir, {"render", "--quiet", "--size", "320x180", "--output", name}, SIGINT, [&dir] {
          // Files come and go meanwhile (the folder's write probe): ask without throwing.
          std::error_code ec;
          for (const auto& e : fs::directory_iterator(dir, ec)) {
            const auto size = fs::file_size(e.path(), ec);
            if (!ec && size > 20000) return true;
          }
          return false;
        });
    EXPECT_EQ(s.exit_code, 130);
    EXPECT_LT(s.seconds_to_exit, 2.0) << "the encoder's flush is a fraction of a second";
    const auto left = names_in(dir);
    ASSERT_EQ(left.size(), 1u) << "left behind: " << left.front();
    EXPECT_EQ(left.front(), name);
    const DecodedVideo v = decode_video(dir / name);
    EXPECT_GT(v.frames.size(), 0u);
    EXPECT_LT(v.frames.size(), 1201u) << "the render was not stopped";
    EXPECT_NEAR(v.duration_s, static_cast<double>(v.frames.size()) / 60.0, 1e-3);
  }
}

// EXR frames go through the same atomic writes as PNGs: each file on disk
// opens whole in OpenEXR, nothing temporary is left.
TEST(SignalsGLTest, AStoppedExrRenderKeepsOnlyWholeFrames) {
  const fs::path dir = fresh_folder("signals", "exr");
  const Stopped s = run_and_signal(
      dir,
      {"render", "--quiet", "--size", "320x180", "--set",
       "render.passes=['beauty','depth','motion','cryptomatte']", "--output", "f_####.exr"},
      SIGTERM, [&dir] { return fs::exists(dir / "f_0002.exr"); });
  EXPECT_EQ(s.exit_code, 143);
  EXPECT_LT(s.seconds_to_exit, 2.0);
  std::size_t frames = 0;
  for (const std::string& name : names_in(dir)) {
    EXPECT_EQ(name.front(), 'f') << "left behind: " << name;
    EXPECT_NO_THROW(read_exr(dir / name)) << name;
    ++frames;
  }
  EXPECT_GE(frames, 3u);
  EXPECT_LT(frames, 1201u);
}

TEST(SignalsGLTest, AStoppedRenderLeavesNoSidecarWithoutItsFrameAndCountsWhatIsOnDisk) {
  const fs::path dir = fresh_folder("signals", "sidecar");
  const fs::path log = fresh_folder("signals", "sidecar_log") / "stderr.txt";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string binary = std::string(PAPILIO_BINARY_DIR) + "/papilio";
    const std::string output = (dir / "f_####.png").string();
    std::FILE* err = std::freopen(log.c_str(), "w", stderr);
    (void)err;
    ::execl(binary.c_str(), binary.c_str(), "render", "--quiet", "--size", "160x90", "--sidecar",
            "--output", output.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(dir / "f_0010.png") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const fs::path p = e.path();
    if (p.extension() == ".png") ++pngs;
    if (p.extension() == ".json") {
      fs::path png = p;
      png.replace_extension(".png");
      EXPECT_TRUE(fs::exists(png)) << p.filename() << " has no frame";
    }
  }
  std::ifstream in(log);
  const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(err.find("interrupted by SIGINT after " + std::to_string(pngs) + " frames"),
            std::string::npos)
      << err << " (" << pngs << " PNGs on disk)";
}

}  // namespace
}  // namespace papilio::testing
