#include "io/model/camera_import.h"

#include <csignal>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "base/stop_request.h"
#include "gltf_test_files.h"
#include "support/input_error_of.h"
#include "support/model_test_util.h"

namespace papilio::io {
namespace {

using papilio::testing::input_error_of;

const test::CameraKeys kDolly = {{0.0f, 0.5f, 1.0f},
                                 {{0, 1, 5}, {1, 1, 5}, {2, 1, 5}},
                                 {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}}};

TEST(CameraImport, AnAnimatedCameraIsReadAtEachKey) {
  const auto file = test::scratch_dir("camera") / "shot.gltf";
  test::write_camera_gltf(file, kDolly, 0.8);
  const std::vector<scene::CameraKey> keys = read_camera_file(file, "Camera");
  ASSERT_EQ(keys.size(), 3u);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EXPECT_NEAR(keys[i].t_s, 0.5 * static_cast<double>(i), 1e-6);
    EXPECT_NEAR(keys[i].camera_to_world[3][0], static_cast<double>(i), 1e-6);
    EXPECT_NEAR(keys[i].camera_to_world[3][2], 5.0, 1e-6);
    EXPECT_NEAR(keys[i].vertical_fov_deg, 0.8 * 180 / 3.141592653589793, 1e-9);
  }
}

TEST(CameraImport, AZeroQuaternionKeyIsRefusedNamingTheFileNodeAndKey) {
  // Issue 22: the zero quaternion became the identity and the shot rendered sky only.
  const auto file = test::scratch_dir("camera") / "zero.gltf";
  test::CameraKeys keys = kDolly;
  keys.rotations_xyzw[1] = {0, 0, 0, 0};
  test::write_camera_gltf(file, keys);
  const std::string message = input_error_of([&] { read_camera_file(file, "Camera"); });
  EXPECT_NE(message.find(file.string() + " node 'Camera' rotation key 2: its quaternion"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("a rotation key is a non-zero, finite quaternion"), std::string::npos)
      << message;
}

TEST(CameraImport, ANanKeyTimeIsRefusedNamingTheFileNodeAndKey) {
  // Issue 22: a NaN time reached the sampler (an out-of-bounds read) before any check.
  const auto file = test::scratch_dir("camera") / "nan.gltf";
  test::CameraKeys keys = kDolly;
  keys.times_s[1] = std::numeric_limits<float>::quiet_NaN();
  test::write_camera_gltf(file, keys);
  const std::string message = input_error_of([&] { read_camera_file(file, "Camera"); });
  EXPECT_NE(message.find(file.string() + " node 'Camera' translation key 2: its time is not a "
                                         "finite number"),
            std::string::npos)
      << message;
}

TEST(CameraImport, KeyTimesOutOfOrderAreRefused) {
  const auto file = test::scratch_dir("camera") / "order.gltf";
  test::CameraKeys keys = kDolly;
  keys.times_s = {0.0f, 1.0f, 0.5f, 2.0f};  // the last the latest: assimp checks only that
  keys.translations.push_back({3, 1, 5});
  keys.rotations_xyzw.push_back({0, 0, 0, 1});
  test::write_camera_gltf(file, keys);
  const std::string message = input_error_of([&] { read_camera_file(file, "Camera"); });
  EXPECT_NE(message.find("node 'Camera' translation key 3"), std::string::npos) << message;
}

TEST(CameraImport, OnlyGltfIsTakenAndAMissingNodeIsNamed) {
  const auto dir = test::scratch_dir("camera");
  EXPECT_NE(input_error_of([&] {
              read_camera_file(dir / "shot.fbx", "Camera");
            }).find("a camera is read from glTF (.glb or .gltf)"),
            std::string::npos);
  test::write_camera_gltf(dir / "shot.gltf", kDolly);
  EXPECT_NE(input_error_of([&] {
              read_camera_file(dir / "shot.gltf", "Crane");
            }).find("node 'Crane': no node of that name"),
            std::string::npos);
}

TEST(CameraImport, AHostileStructureIsRefusedBeforeAssimp) {
  // The camera reader imports through assimp too: the same structure checks guard it.
  const auto file = test::scratch_dir("camera") / "deep.gltf";
  test::write_node_graph_gltf(file, test::node_chain(20'000));
  const std::string message = input_error_of([&] { read_camera_file(file, "Camera"); });
  EXPECT_NE(message.find("camera file " + file.string() + ": nodes nested more than 1000 levels"),
            std::string::npos)
      << message;
}

TEST(CameraImport, AStopRequestIsInterrupted) {
  const auto file = test::scratch_dir("camera") / "shot.gltf";
  test::write_camera_gltf(file, kDolly);
  request_stop(SIGINT);
  EXPECT_THROW(read_camera_file(file, "Camera"), Interrupted);
  request_stop(0);
}

}  // namespace
}  // namespace papilio::io
