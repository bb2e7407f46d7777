// A camera read from a DCC file renders the shot it was laid out for: export
// the default clip (its render_camera), read that camera back as
// [camera] file / node, and the frame equals the frame rendered with papilio's
// own camera within the golden tolerance. Bad camera files are exit 2.
#include <gtest/gtest.h>

#include "golden_image.h"
#include "support/command_line.h"

namespace papilio::golden {
namespace {

const std::string kSmall =
    " --quiet --set render.width_px=256 --set render.height_px=144 --set render.fps=60"
    " --set camera.trail=false";  // the side camera's default trail is not the camera's

TEST(CameraFileGLTest, AnExportedCameraReadBackRendersTheSameFrame) {
  const fs::path dir = testing::fresh_folder("golden", "camera_file");
  for (const char* mode : {"follow", "side", "orbit"}) {
    const std::string own = (dir / (std::string(mode) + "_own_####.png")).string();
    const std::string read = (dir / (std::string(mode) + "_read_####.png")).string();
    const std::string exported = (dir / (std::string(mode) + ".glb")).string();
    ASSERT_EQ(testing::run_papilio("export --quiet --fps 60 --frames 0-400 --set camera.mode=" +
                                   std::string(mode) + " --out " + exported)
                  .exit_code,
              0);
    ASSERT_EQ(testing::run_papilio("render --frames 300-300 --camera " + std::string(mode) +
                                   kSmall + " --output " + own)
                  .exit_code,
              0);
    const testing::CommandResult r =
        testing::run_papilio("render --frames 300-300" + kSmall + " --set camera.file='\"" +
                             exported + "\"' --set camera.node=render_camera --output " + read);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const papilio::Image expected = read_png(dir / (std::string(mode) + "_own_0300.png"));
    const papilio::Image actual = read_png(dir / (std::string(mode) + "_read_0300.png"));
    const Tolerance tolerance;
    const Comparison c = compare_images(expected, actual, tolerance);
    std::cout << mode << ": " << c.describe(tolerance) << "\n";
    EXPECT_TRUE(c.within(tolerance)) << mode << ": " << c.describe(tolerance);
  }
}

TEST(CameraFileGLTest, BadCameraFilesAreExitTwoNamingTheFileAndNode) {
  const fs::path dir = testing::fresh_folder("golden", "camera_file_bad");
  const std::string shot = (dir / "shot.glb").string();
  ASSERT_EQ(testing::run_papilio("export --quiet --fps 10 --frames 0-10 --out " + shot).exit_code,
            0);
  struct Case {
    std::string sets, says;
  } cases[] = {
      {"--set camera.file='\"" + shot + "\"' --set camera.node=Crane",
       "node 'Crane': no node of that name (cameras in the file: 'render_camera')"},
      {"--set camera.file='\"" + shot + "\"' --set camera.node=body",
       "node 'body': the node carries no camera"},
      {"--set camera.file='\"" + (dir / "shot.fbx").string() + "\"'",
       "a camera is read from glTF (.glb or .gltf)"},
      {"--set camera.file='\"" + (dir / "missing.glb").string() + "\"'",
       "does not exist or is not a regular file"},
      {"--set camera.mode=file", "camera.mode = \"file\" needs camera.file"},
  };
  for (const Case& c : cases) {
    const testing::CommandResult r =
        testing::run_papilio("render --frames 0-0" + kSmall + " " + c.sets + " --output " +
                             (dir / "out/f_####.png").string());
    EXPECT_EQ(r.exit_code, 2) << c.sets << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.sets << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << c.sets;
  }
}

}  // namespace
}  // namespace papilio::golden
