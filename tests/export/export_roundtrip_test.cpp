// papilio export, read back by real readers: assimp re-imports every glTF
// file; .chan files are parsed back; everything is compared with the Track
// and with the renderer's own pose and camera code (to 1e-5).
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <assimp/camera.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include "export/export_test_support.h"
#include "io/export/chan_writer.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

constexpr double kTol = 1e-5;
const std::vector<std::string> kOneSecond = {"simulation.duration_s=1"};
const std::string kOneSecondArgs = " --set simulation.duration_s=1";

std::filesystem::path fresh_folder(const std::string& name) {
  return testing::fresh_folder("export", name);
}

std::vector<std::string> folder_listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The JSON of a .gltf, or the JSON chunk of a .glb.
nlohmann::json gltf_json(const std::filesystem::path& file) {
  const std::string bytes = read_text(file);
  if (file.extension() == ".gltf") return nlohmann::json::parse(bytes);
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, length));
}

void check_gltf_round_trip(const std::filesystem::path& file, const ExpectedExport& e, double fps) {
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(file.string(), 0);
  ASSERT_NE(s, nullptr) << importer.GetErrorString();
  // Node names and hierarchy.
  for (const char* name :
       {"butterfly", "body", "wing_left", "wing_right", "thorax", "head", io::kCameraNodeName})
    EXPECT_NE(s->mRootNode->FindNode(name), nullptr) << name;
  EXPECT_STREQ(s->mRootNode->FindNode("body")->mParent->mName.C_Str(), "butterfly");
  EXPECT_STREQ(s->mRootNode->FindNode("wing_left")->mParent->mName.C_Str(), "body");
  EXPECT_EQ(s->mNumMeshes, e.model.meshes.size());
  EXPECT_GE(s->mNumMaterials, 2u);
  EXPECT_EQ(s->mNumTextures, 1u);  // the wing texture, embedded

  ASSERT_EQ(s->mNumAnimations, 1u);
  const aiAnimation& a = *s->mAnimations[0];
  EXPECT_STREQ(a.mName.C_Str(), io::kAnimationName);
  ASSERT_GT(a.mTicksPerSecond, 0.0);
  const std::size_t n = e.track.poses.size();
  const aiNodeAnim* body = channel_for(a, "body");
  const aiNodeAnim* left = channel_for(a, "wing_left");
  const aiNodeAnim* right = channel_for(a, "wing_right");
  const aiNodeAnim* cam = channel_for(a, io::kCameraNodeName);
  ASSERT_TRUE(body && left && right && cam);
  EXPECT_EQ(body->mNumPositionKeys, n);
  EXPECT_EQ(body->mNumRotationKeys, n);
  EXPECT_EQ(left->mNumRotationKeys, n);
  EXPECT_EQ(right->mNumRotationKeys, n);
  EXPECT_LE(left->mNumPositionKeys,
            1u);  // wings only turn (assimp adds the rest translation as one key)
  EXPECT_LE(right->mNumPositionKeys, 1u);
  EXPECT_EQ(cam->mNumPositionKeys, n);
  EXPECT_EQ(cam->mNumRotationKeys, n);

  const aiNode* body_node = s->mRootNode->FindNode("body");
  const aiNode* left_node = s->mRootNode->FindNode("wing_left");
  const aiNode* right_node = s->mRootNode->FindNode("wing_right");
  const aiNode* cam_node = s->mRootNode->FindNode(io::kCameraNodeName);
  double worst = 0, worst_time = 0;
  for (unsigned k = 0; k < n; ++k) {
    const std::int64_t frame = e.track.first_frame + k;
    // Key times: frame / fps seconds (the render's frame clock).
    for (const aiNodeAnim* ch : {body, left, right, cam}) {
      const double t =
          (ch->mNumRotationKeys ? ch->mRotationKeys[k].mTime : ch->mPositionKeys[k].mTime) /
          a.mTicksPerSecond;
      worst_time = std::max(worst_time, std::abs(t - static_cast<double>(frame) / fps));
    }
    // Body translation key is the Track's body position (its parent sits at the origin).
    const glm::dvec3 p = e.pose(frame).body_position_m;
    EXPECT_NEAR(body->mPositionKeys[k].mValue.x, p.x, kTol);
    EXPECT_NEAR(body->mPositionKeys[k].mValue.y, p.y, kTol);
    EXPECT_NEAR(body->mPositionKeys[k].mValue.z, p.z, kTol);
    // World placement as the renderer draws it, for the body and both wings.
    worst = std::max(worst, max_abs_diff(animated_world(*s, a, body_node, k),
                                         e.node_world(e.binding.body, frame)));
    worst = std::max(worst, max_abs_diff(animated_world(*s, a, left_node, k),
                                         e.node_world(e.binding.left_wing, frame)));
    worst = std::max(worst, max_abs_diff(animated_world(*s, a, right_node, k),
                                         e.node_world(e.binding.right_wing, frame)));
    // The camera node's world transform is the render camera's inverse view.
    const double cam_diff = max_abs_diff(animated_world(*s, a, cam_node, k), e.camera_world(frame));
    EXPECT_LT(cam_diff, kTol) << "camera at frame " << frame;
  }
  EXPECT_LT(worst_time, kTol);
  EXPECT_LT(worst, kTol);
  // The pitch is really in the keys: nose-up φ is a rotation by -φ about +x.
  const auto& q = body->mRotationKeys[n / 2].mValue;
  EXPECT_NEAR(2 * std::atan2(-q.x, q.w), e.pose(e.track.first_frame + n / 2).body_pitch_rad, kTol);

  // The camera: glTF perspective with the render's vertical FOV, looking down local -Z.
  ASSERT_EQ(s->mNumCameras, 1u);
  EXPECT_STREQ(s->mCameras[0]->mName.C_Str(), io::kCameraNodeName);
  EXPECT_NEAR(s->mCameras[0]->mLookAt.z, -1.0, 1e-6);
  EXPECT_NEAR(s->mCameras[0]->mAspect, e.aspect, 1e-6);
  const nlohmann::json j = gltf_json(file);
  EXPECT_NEAR(j["cameras"][0]["perspective"]["yfov"].get<double>(),
              glm::radians(e.scene.frame.camera.vertical_fov_deg), 1e-9);
  EXPECT_EQ(j["cameras"][0]["type"], "perspective");
  EXPECT_EQ(j["scenes"][0]["nodes"].size(), 2u);  // the butterfly's root and the camera
  // One animation; body: translation + rotation, wings: rotation only, camera: both.
  ASSERT_EQ(j["animations"].size(), 1u);
  std::map<std::string, std::set<std::string>> paths;
  for (const auto& ch : j["animations"][0]["channels"])
    paths[j["nodes"][ch["target"]["node"].get<std::size_t>()]["name"]].insert(ch["target"]["path"]);
  EXPECT_EQ(paths["body"], (std::set<std::string>{"translation", "rotation"}));
  EXPECT_EQ(paths["wing_left"], std::set<std::string>{"rotation"});
  EXPECT_EQ(paths["wing_right"], std::set<std::string>{"rotation"});
  EXPECT_EQ(paths[io::kCameraNodeName], (std::set<std::string>{"translation", "rotation"}));
  EXPECT_EQ(paths.size(), 4u);
  for (const auto& sampler : j["animations"][0]["samplers"])
    EXPECT_EQ(sampler.value("interpolation", "LINEAR"), "LINEAR");
  // Key times (float in the file): first and last.
  const auto& input = j["accessors"][j["animations"][0]["samplers"][0]["input"].get<std::size_t>()];
  EXPECT_EQ(input["count"].get<std::size_t>(), n);
  EXPECT_NEAR(input["min"][0].get<double>(), static_cast<double>(e.track.first_frame) / fps, kTol);
  EXPECT_NEAR(input["max"][0].get<double>(), static_cast<double>(e.track.first_frame + n - 1) / fps,
              kTol);
}

TEST(ExportGltf, GlbRoundTripMatchesTheTrackAndTheRenderCamera) {
  const auto dir = fresh_folder("glb");
  const CommandResult r =
      run_papilio("export --format glb --out " + (dir / "flight.glb").string() + kOneSecondArgs);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(folder_listing(dir), std::vector<std::string>{"flight.glb"});
  check_gltf_round_trip(dir / "flight.glb", expected_export(kOneSecond, 60, 0, 60), 60);
  std::filesystem::remove_all(dir);
}

TEST(ExportGltf, GltfWithBinRoundTripMatchesTheTrack) {
  const auto dir = fresh_folder("gltf");
  const CommandResult r =
      run_papilio("export --format gltf --out " + (dir / "flight.gltf").string() + kOneSecondArgs);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(folder_listing(dir), (std::vector<std::string>{"flight.bin", "flight.gltf"}));
  check_gltf_round_trip(dir / "flight.gltf", expected_export(kOneSecond, 60, 0, 60), 60);
  std::filesystem::remove_all(dir);
}

TEST(ExportGltf, FrameRangeAndFpsKeyAtFrameOverFps) {
  const auto dir = fresh_folder("range");
  const CommandResult ok = run_papilio("export --format glb --fps 30 --frames 12-24 --out " +
                                       (dir / "part.glb").string() + kOneSecondArgs);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  check_gltf_round_trip(dir / "part.glb", expected_export(kOneSecond, 30, 12, 24), 30);
  std::filesystem::remove_all(dir);
}

TEST(ExportGltf, OtherCameraModesLineUpToo) {
  const auto dir = fresh_folder("side");
  std::vector<std::string> overrides = kOneSecond;
  overrides.push_back("camera.mode=side");
  const CommandResult r = run_papilio("export --out " + (dir / "side.glb").string() +
                                      kOneSecondArgs + " --set camera.mode=side");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  check_gltf_round_trip(dir / "side.glb", expected_export(overrides, 60, 0, 60), 60);
  for (const char* mode : {"orbit", "static"}) {
    std::vector<std::string> o = kOneSecond;
    o.push_back(std::string("camera.mode=") + mode);
    const std::string file = (dir / (std::string(mode) + ".glb")).string();
    ASSERT_EQ(run_papilio("export --out " + file + kOneSecondArgs + " --set camera.mode=" + mode)
                  .exit_code,
              0);
    check_gltf_round_trip(file, expected_export(o, 60, 0, 60), 60);
  }
  std::filesystem::remove_all(dir);
}

TEST(ExportChan, CameraAndBodyFilesParseBackToTheTrack) {
  const auto dir = fresh_folder("chan");
  const CommandResult r =
      run_papilio("export --format chan --out " + (dir / "flight.chan").string() + kOneSecondArgs);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(folder_listing(dir),
            (std::vector<std::string>{"flight_body.chan", "flight_camera.chan"}));
  const ExpectedExport e = expected_export(kOneSecond, 60, 0, 60);
  const auto body = io::parse_chan(read_text(dir / "flight_body.chan"));
  const auto camera = io::parse_chan(read_text(dir / "flight_camera.chan"));
  ASSERT_EQ(body.size(), 61u);
  ASSERT_EQ(camera.size(), 61u);
  for (std::size_t k = 0; k < body.size(); ++k) {
    const std::int64_t frame = static_cast<std::int64_t>(k);
    const anim::Pose& pose = e.pose(frame);
    EXPECT_EQ(body[k].frame, frame);
    EXPECT_FALSE(body[k].vertical_fov_deg);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(body[k].translation_m[i], pose.body_position_m[i], kTol);
    // The default body has no rest rotation: the only angle is the pitch, rx = -φ.
    EXPECT_NEAR(body[k].rotation_deg.x, -glm::degrees(pose.body_pitch_rad), 1e-4);
    EXPECT_NEAR(body[k].rotation_deg.y, 0.0, 1e-4);
    EXPECT_NEAR(body[k].rotation_deg.z, 0.0, 1e-4);
    const glm::dmat4 body_world = e.node_world(e.binding.body, frame);
    const glm::dmat3 body_r = io::rotation_from_euler_zxy_deg(body[k].rotation_deg);
    for (int c = 0; c < 3; ++c)
      for (int rr = 0; rr < 3; ++rr) EXPECT_NEAR(body_r[c][rr], body_world[c][rr], 1e-6);

    const glm::dmat4 cam_world = e.camera_world(frame);
    EXPECT_EQ(camera[k].frame, frame);
    ASSERT_TRUE(camera[k].vertical_fov_deg);
    EXPECT_NEAR(*camera[k].vertical_fov_deg, e.scene.frame.camera.vertical_fov_deg, 1e-9);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(camera[k].translation_m[i], cam_world[3][i], kTol);
    const glm::dmat3 cam_r = io::rotation_from_euler_zxy_deg(camera[k].rotation_deg);
    for (int c = 0; c < 3; ++c)
      for (int rr = 0; rr < 3; ++rr) EXPECT_NEAR(cam_r[c][rr], cam_world[c][rr], 1e-5);
  }
  std::filesystem::remove_all(dir);
}

// Bad input: exit 2, a message that says what is wrong, and nothing on disk.
struct BadCase {
  std::string args;
  std::string message;
};

TEST(ExportBadInput, ExitsTwoWithAMessageAndLeavesNoFile) {
  const auto dir = fresh_folder("bad");
  const std::string out = (dir / "x.glb").string();
  const std::vector<BadCase> cases = {
      {"export --format obj --out " + (dir / "x.obj").string(), "unknown export format"},
      {"export --format glb --frames 30-10 --out " + out, "empty"},
      {"export --format glb --frames 0-10:2 --out " + out, "no list, no step"},
      {"export --format glb --frames 0,5 --out " + out, "no list, no step"},
      {"export --format glb --frames '' --out " + out, "it is empty"},
      {"export --format chan --set camera.mode=fixed --set camera.fixed_position_m=[0,5,0] --out " +
           (dir / "x.chan").string(),
       "cannot be aimed"},
      {"export --format glb --fps 1e-300 --set render.time_scale=1e300 --out " + out,
       "render.time_scale"},
      {"export --format glb --fps 1e-300 --out " + out, "--fps 1e-300: key 'render.fps'"},
      {"export --format glb --fps 10000 --set render.time_scale=25 --out " + out,
       "at most 200000 keys"},
      {"export --format glb --frames 0-100000 --out " + out, "outside the clip"},
      {"export --format glb --fps 0 --out " + out, "--fps"},
      {"export --format glb --fps -24 --out " + out, "--fps"},
      {"export --format glb --out " + (dir / "x.gltf").string(),
       "must be written to a file ending in .glb"},
      {"export --format glb", "--out"},
      {"export --format glb --set camera.mode=fixed --set camera.hold_screen_fraction=0.3 --out " +
           out,
       "export it with camera.hold_screen_fraction = 0"},
  };
  for (const BadCase& c : cases) {
    const CommandResult r = run_papilio(c.args + kOneSecondArgs);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(folder_listing(dir).empty()) << c.args;
  }
  std::filesystem::remove_all(dir);
}

TEST(ExportBadInput, UnwritableFolderExitsTwo) {
  if (::geteuid() == 0) {
    // root writes anywhere; a folder that is a file stands in for "cannot write here".
    const auto dir = fresh_folder("unwritable");
    std::ofstream(dir / "file") << "x";
    const CommandResult r =
        run_papilio("export --format glb --out " + (dir / "file" / "x.glb").string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    std::filesystem::remove_all(dir);
    return;
  }
  const auto dir = fresh_folder("readonly");
  std::filesystem::permissions(
      dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  const CommandResult r =
      run_papilio("export --format chan --out " + (dir / "x.chan").string() + kOneSecondArgs);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not writable"), std::string::npos) << r.err;
  std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
  EXPECT_TRUE(folder_listing(dir).empty());
  std::filesystem::remove_all(dir);
}

TEST(ExportFbx, WithoutBlenderExitsTwoNamingTheDebianPackage) {
  const auto dir = fresh_folder("noblender");
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path ? old_path : "";
  ::setenv("PATH", (dir / "empty_bin").c_str(), 1);  // no blender there
  const CommandResult r =
      run_papilio("export --format fbx --out " + (dir / "x.fbx").string() + kOneSecondArgs);
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("apt-get install blender"), std::string::npos) << r.err;
  EXPECT_TRUE(folder_listing(dir).empty());
  std::filesystem::remove_all(dir);
}

TEST(ExportBadInput, AnOutputThatIsAnExistingFolderIsExitTwoAndLeavesNothing) {
  const auto dir = fresh_folder("out_is_folder");
  for (const char* name : {"x.glb", "x.gltf", "x.chan"}) {
    std::filesystem::create_directory(dir / name);
    const CommandResult r = run_papilio("export --out " + (dir / name).string() + kOneSecondArgs);
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << r.err;
    EXPECT_NE(r.err.find("is an existing folder"), std::string::npos) << r.err;
    std::filesystem::remove(dir / name);
    EXPECT_TRUE(folder_listing(dir).empty()) << name;  // no x.bin beside it
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace papilio::testing
