// papilio render and info from the outside: bad input exits 2 and leaves no file.
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "io/image/image_decode.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) { return testing::fresh_folder("render_cli", name); }

std::size_t files_in(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::recursive_directory_iterator(dir)) ++n;
  return n;
}

TEST(RenderCommandGLTest, WritesCompletePngFramesNamedByThePattern) {
  const fs::path dir = fresh_folder("ok");
  const CommandResult r = run_papilio("render --frames 3-7:2 --size 96x54 --quiet --output " +
                                      (dir / "f_###.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
  for (const char* name : {"f_003.png", "f_005.png", "f_007.png"}) {
    std::ifstream in(dir / name, std::ios::binary);
    ASSERT_TRUE(in) << name;
    char magic[8];
    in.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << name;
  }
  EXPECT_EQ(files_in(dir), 3u);  // no temporary files left behind
}

TEST(RenderCommandGLTest, ProgressSummaryOnStderr) {
  const fs::path dir = fresh_folder("progress");
  const CommandResult r =
      run_papilio("render --frames 0-1 --size 64x36 --output " + (dir / "f_#.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("2 frames"), std::string::npos) << r.err;
}

TEST(InfoCommandGLTest, PrintsBackendRendererVersionAndAssimp) {
  for (const char* backend : {"osmesa", "egl"}) {
    const CommandResult r = run_papilio(std::string("info --gl ") + backend);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(std::string("gl backend: ") + backend), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("GL_RENDERER: llvmpipe"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("GL_VERSION: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("assimp: 5."), std::string::npos) << r.out;
  }
}

TEST(InfoCommandGLTest, AFailedContextNamesBackendRequestAndMesasAnswer) {
  // Capping Mesa at GL 2.1 makes the 3.3 core context we ask for impossible.
  CommandResult r = run_command("MESA_GL_VERSION_OVERRIDE=2.1 " + std::string(PAPILIO_BINARY_DIR) +
                                "/papilio info --gl osmesa");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("osmesa: OSMesaCreateContextAttribs(RGBA, core profile, GL 3.3)"),
            std::string::npos)
      << r.err;
  r = run_command("MESA_GL_VERSION_OVERRIDE=2.1 " + std::string(PAPILIO_BINARY_DIR) +
                  "/papilio info --gl egl");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("egl: eglCreateContext(desktop GL 3.3 core)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("EGL_BAD_MATCH"), std::string::npos) << r.err;
}

TEST(RenderCommandGLTest, EglBackendRendersTheSameFrame) {
  const fs::path dir = fresh_folder("egl");
  const std::string common = " --frames 30 --size 64x36 --quiet --output ";
  ASSERT_EQ(run_papilio("render --gl osmesa" + common + (dir / "osmesa.png").string()).exit_code,
            0);
  ASSERT_EQ(run_papilio("render --gl egl" + common + (dir / "egl.png").string()).exit_code, 0);
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_GT(bytes(dir / "osmesa.png").size(), 100u);
  EXPECT_EQ(bytes(dir / "osmesa.png"), bytes(dir / "egl.png"));
}

TEST(RenderCommandGLTest, MotionBlurSmearsTheBeatingWings) {
  // Frame 3 (t = 0.05 s) is mid-downstroke: the wings sweep fastest there.
  const fs::path dir = fresh_folder("blur");
  const std::string common = " --frames 3 --size 160x90 --transparent --quiet --output ";
  ASSERT_EQ(run_papilio("render" + common + (dir / "sharp.png").string()).exit_code, 0);
  ASSERT_EQ(run_papilio("render --motion-blur 8" + common + (dir / "blur.png").string()).exit_code,
            0);
  auto partly_covered = [](const fs::path& p) {
    const papilio::Image t = io::read_image_file(p);
    int n = 0;
    for (std::size_t i = 3; i < t.rgba.size(); i += 4) n += t.rgba[i] > 0 && t.rgba[i] < 255;
    return n;
  };
  // MSAA edges give a few partial pixels; the blur's sweep gives many more.
  EXPECT_GT(partly_covered(dir / "blur.png"), 3 * partly_covered(dir / "sharp.png"));
}

struct BadRender {
  std::string args;     // {} is replaced by the test's output folder
  std::string message;  // a piece the error must contain
  friend void PrintTo(const BadRender& b, std::ostream* os) { *os << "papilio render " << b.args; }
};

class BadRenderInputGLTest : public ::testing::TestWithParam<BadRender> {};

TEST_P(BadRenderInputGLTest, ExitsTwoWithAClearMessageAndWritesNothing) {
  // One folder per case: ctest runs the cases in parallel processes.
  const fs::path dir = fresh_folder("bad_" + std::to_string(GetParam().args.size()) + "_" +
                                    std::to_string(std::hash<std::string>{}(GetParam().args)));
  std::string args = GetParam().args;
  if (const auto at = args.find("{}"); at != std::string::npos) args.replace(at, 2, dir.string());
  const bool sized = args.find("--size") != std::string::npos;
  const CommandResult r =
      run_papilio("render --quiet " + std::string(sized ? "" : "--size 64x36 ") + args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Render, BadRenderInputGLTest,
    ::testing::Values(
        BadRender{"--size 0x36 --output {}/f_#.png", "--size 0x36 (width): key 'render.width_px'"},
        BadRender{"--size 99999x36 --frames 0 --output {}/f_#.png", "--size 99999x36 (width)"},
        BadRender{"--size 64by36 --output {}/f_#.png", "--size '64by36': expected WIDTHxHEIGHT"},
        BadRender{"--frames 0,,3 --output {}/f_#.png", "empty item"},
        BadRender{"--frames '' --output {}/f_#.png", "it is empty"},
        BadRender{"--frames 0 --sidecar clip --no-overwrite --output {}/f_#.png",
                  "--sidecar clip writes one file"},
        BadRender{"--frames 0 --sidecar clip --placeholders --output {}/f_#.png",
                  "--sidecar clip writes one file"},
        BadRender{"--frames 0 --motion-blur 65 --output {}/f_#.png",
                  "must be an integer in [0, 64]"},
        BadRender{"--frames 0 --motion-blur -1 --output {}/f_#.png",
                  "must be an integer in [0, 64]"},
        BadRender{"--frames 0 --motion-blur 1000000 --output {}/f_#.png",
                  "must be an integer in [0, 64]"},
        BadRender{
            "--frames 0-3 --camera fixed --set camera.fixed_position_m=[0,5,0] --output {}/f_#.png",
            "cannot be aimed; move it (camera.fixed_position_m)"},
        // Frame 0 is baked only for frame 1's vector pass, and named so.
        BadRender{"--frames 1-3 --camera fixed --set camera.fixed_position_m=[0,5,0] --output "
                  "{}/f_#.exr --set \"render.passes=['beauty','vector']\"",
                  "at frame 0 (t = 0.000000 s), which frame 1's motion passes look at, the fixed"},
        BadRender{"--frames 0 --set camera.follow_offset_m=[0,0,0] --output {}/f_#.png",
                  "off the vertical"},
        BadRender{"--frames 0 --set camera.follow_offset_m=[0,0,1e300] --output {}/f_#.png",
                  "within +-1e5 m"},
        BadRender{"--frames 0 --size 16384x16384 --output {}/f_#.png",
                  "MB of GL buffers; at most 4096 MB"},
        // Fits as PNG (3 GiB), not with the EXR float targets (render/frame/gl_memory.h).
        BadRender{"--frames 0 --size 8192x8192 --output {}/f_#.exr --set "
                  "\"render.passes=['beauty','cryptomatte']\"",
                  "8192x8192 at msaa 4 with EXR data passes needs about 15104 MB of GL buffers"},
        BadRender{"--frames 0 --set environment.ground_height_m=1e300 --output {}/f_#.png",
                  "[-1e4, 1e4]"},
        BadRender{"--frames 0 --set environment.sun_intensity=1e300 --output {}/f_#.png",
                  "[0, 1000]"},
        BadRender{"--frames 0 --fps 1e-300 --output {}/f_#.png", "[0.001, 10000]"},
        BadRender{"--output ''", "key 'render.output' must be an output path pattern"},
        BadRender{"--camera '' --output {}/f_#.png", "key 'camera.mode' must be one of"},
        BadRender{"--threads 100000 --output {}/f_#.png", "--threads"},
        BadRender{"--threads 0 --output {}/f_#.png", "--threads"},
        BadRender{"--frames 0 --set render.video_crf=20 --output {}/f_#.png",
                  "render.video_crf: only H.264 (.mp4) and VP9 (.webm) video"},
        BadRender{"--frames 0 --set render.video_crf=20 --output {}/c.mov", "is ProRes 4444"},
        BadRender{"--frames 0 --set render.exr_compression=dwaa --output {}/f_#.png",
                  "render.exr_compression: only an EXR output"},
        BadRender{"--frames 0 --set environment.ground_height_m=0.5 --output {}/f_#.png",
                  "is not below the butterfly's start"},
        BadRender{"--set flock.count=3 --set flock.scatter_m=[0,1e4,0] --output {}/f_#.png",
                  "not above the ground"},
        BadRender{"--fps 1e7 --output {}/f_#.png",
                  "--fps 1e7: key 'render.fps' must be a number in [0.001, 10000]"},
        BadRender{"--time-scale 1e300 --output {}/f_#.png", "[0.001, 1000]"},
        BadRender{"--fps 10000 --time-scale 1000 --output {}/f_#.png", "a clip has at most 1e+06"},
        BadRender{"--frames 0-3 --output {}/f.png", "has no '#'"},
        BadRender{"--frames 5-2 --output {}/f_#.png", "the range is empty"},
        BadRender{"--frames 0-99999 --output {}/f_#.png", "outside the clip"},
        BadRender{"--frames 0 --set model.file=" PAPILIO_SOURCE_DIR
                  "/README.md --output {}/f_#.png",
                  "a model file is .glb"},
        BadRender{"--frames 0 --set model.body_node=Torso --output {}/f_#.png",
                  "has no node 'Torso'"},
        BadRender{"--fps 0 --output {}/f_#.png", "--fps"},
        BadRender{"--frames 0 --msaa 99 --output {}/f_#.png", "msaa 99"},
        BadRender{"--camera top --output {}/f_#.png",
                  "--camera top: key 'camera.mode' must be one of"},
        BadRender{"--gl vulkan --output {}/f_#.png", "GL backend 'vulkan'"},
        BadRender{"--set flock.count=3 --controls x.csv --output {}/f_#.png",
                  "--controls replays one butterfly's schedule; a flock is planned"},
        BadRender{"--set flock.count=3 --set flock.tint_variation=0.9 --output {}/f_#.png",
                  "key 'flock.tint_variation' must be a number in [0, 0.5]"},
        BadRender{"--set flock.count=10000 --set flock.separation_m=0.01 --set "
                  "flock.scatter_m=[100,3,100] --output {}/f_#.png",
                  "samples of 1 ms; at most 5e7 (about 1.2 GB)"},
        BadRender{"--set flock.count=10000 --fps 600 --output {}/f_#.png",
                  "a flock keeps at most 4 GB of poses"},
        BadRender{"--set flock.count=1000 --sidecar clip --output {}/f_#.png",
                  "--sidecar clip with flock.count 1000 x 1201 frames"},
        BadRender{"--scene " PAPILIO_SOURCE_DIR "/docs/scenes/instances.toml --set flock.count=3 "
                  "--output {}/f_#.png",
                  "a scene has a [flock] or instances, not both"}));

}  // namespace
}  // namespace papilio::testing
