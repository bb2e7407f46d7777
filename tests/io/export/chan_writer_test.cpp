#include "io/export/chan_writer.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "base/input_error.h"

namespace papilio::io {
namespace {

TEST(ChanEuler, ZxyAnglesRebuildTheRotation) {
  // Nuke's default order ZXY: R = Ry * Rx * Rz.
  for (const glm::dvec3 deg :
       {glm::dvec3(10, 20, 30), glm::dvec3(-80, 170, -5), glm::dvec3(-12.77, 0, 0),
        glm::dvec3(0, -135, 0), glm::dvec3(45, 0, 90)}) {
    const glm::dmat3 r = rotation_from_euler_zxy_deg(deg);
    const glm::dvec3 back = euler_zxy_deg(r);
    EXPECT_NEAR(back.x, deg.x, 1e-9);
    EXPECT_NEAR(back.y, deg.y, 1e-9);
    EXPECT_NEAR(back.z, deg.z, 1e-9);
  }
  const glm::dmat3 by_hand =
      glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(20.0), glm::dvec3(0, 1, 0))) *
      glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(10.0), glm::dvec3(1, 0, 0))) *
      glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(0, 0, 1)));
  const glm::dvec3 e = euler_zxy_deg(by_hand);
  EXPECT_NEAR(e.x, 10, 1e-9);
  EXPECT_NEAR(e.y, 20, 1e-9);
  EXPECT_NEAR(e.z, 30, 1e-9);
}

TEST(ChanEuler, GimbalLockStillRebuildsTheRotation) {
  const glm::dmat3 r = rotation_from_euler_zxy_deg({90, 30, 0});
  const glm::dmat3 back = rotation_from_euler_zxy_deg(euler_zxy_deg(r));
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[c][k], r[c][k], 1e-9);
}

TEST(ChanFile, FormatsAndParsesBack) {
  std::vector<ChanRow> rows = {{0, {0, 0, 0}, {-12.77, 0, 0}, 35.0},
                               {1, {0.1, -0.018561, 2.5}, {1, 2, 3}, 35.0}};
  const std::string text = format_chan(rows);
  EXPECT_EQ(text.substr(0, text.find('\n')), "0 0 0 0 -12.77 0 0 35");
  const auto back = parse_chan(text);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].frame, 1);
  EXPECT_DOUBLE_EQ(back[1].translation_m.y, -0.018561);
  EXPECT_DOUBLE_EQ(back[1].rotation_deg.z, 3);
  ASSERT_TRUE(back[1].vertical_fov_deg);
  EXPECT_DOUBLE_EQ(*back[1].vertical_fov_deg, 35);
  EXPECT_FALSE(parse_chan("5 1 2 3 4 5 6\n")[0].vertical_fov_deg);
  EXPECT_THROW(parse_chan("1 2 3\n"), InputError);
  EXPECT_THROW(parse_chan("1 2 3 4 5 6 x\n"), InputError);
}

TEST(ChanFile, PathsForOut) {
  EXPECT_EQ(chan_paths_for("out/flight.chan").camera,
            std::filesystem::path("out/flight_camera.chan"));
  EXPECT_EQ(chan_paths_for("out/flight.chan").body, std::filesystem::path("out/flight_body.chan"));
  EXPECT_EQ(chan_paths_for("flight").body, std::filesystem::path("flight_body.chan"));
}

}  // namespace
}  // namespace papilio::io
