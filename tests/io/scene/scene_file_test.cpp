// Scene files: the embedded default equals MODEL.md's table; bad input names the key.
#include "io/scene/scene_file.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "base/input_error.h"

namespace papilio::io {
namespace {

std::string error_of(std::string_view toml) {
  try {
    parse_scene(toml, "test.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string error_of_set(const std::vector<std::string>& sets) {
  try {
    load_scene(std::nullopt, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFile, EmbeddedDefaultEqualsModelTable) {
  const SceneConfig c = load_scene(std::nullopt);
  const physics::FlightParams d = physics::paper_defaults();
  EXPECT_EQ(c.flight.air.density_kg_m3, d.air.density_kg_m3);
  EXPECT_EQ(c.flight.air.drag_coefficient, d.air.drag_coefficient);
  EXPECT_EQ(c.flight.air.gravity_m_s2, d.air.gravity_m_s2);
  EXPECT_EQ(c.flight.butterfly.mass_kg, d.butterfly.mass_kg);
  EXPECT_EQ(c.flight.butterfly.wing_length_m, d.butterfly.wing_length_m);
  EXPECT_EQ(c.flight.butterfly.wing_width_m, d.butterfly.wing_width_m);
  EXPECT_EQ(c.flight.butterfly.wing_shape, d.butterfly.wing_shape);
  EXPECT_EQ(c.flight.butterfly.body_area_m2, d.butterfly.body_area_m2);
  EXPECT_EQ(c.flight.stroke.frequency_hz, d.stroke.frequency_hz);
  EXPECT_EQ(c.flight.stroke.amplitude_rad, d.stroke.amplitude_rad);
  EXPECT_EQ(c.flight.stroke.phi_up_rad, d.stroke.phi_up_rad);
  EXPECT_EQ(c.flight.stroke.phi_down_rad, d.stroke.phi_down_rad);
  EXPECT_EQ(c.flight.simulation.duration_s, d.simulation.duration_s);
  EXPECT_EQ(c.flight.simulation.time_step_s, 1.0 / 12000.0);
}

TEST(SceneFile, FileValuesAndDegreesAreApplied) {
  const SceneConfig c =
      parse_scene("[stroke]\nphi_up_deg = 15\n[butterfly]\nmass_kg = 4e-4\n", "x");
  EXPECT_NEAR(c.flight.stroke.phi_up_rad, 15 * M_PI / 180, 1e-15);
  EXPECT_EQ(c.flight.butterfly.mass_kg, 4e-4);
  EXPECT_EQ(c.flight.butterfly.wing_length_m, 0.055);  // untouched keys keep the default
}

TEST(SceneFile, MalformedTomlGivesFileLineAndColumn) {
  const std::string e = error_of("[air]\ndensity_kg_m3 = 1.28\ngravity_m_s2 = = 3\n");
  EXPECT_NE(e.find("test.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed TOML"), std::string::npos) << e;
}

TEST(SceneFile, UnknownKeyNamesTheNearestValidKey) {
  const std::string e = error_of("[butterfly]\nmas_kg = 1e-3\n");
  EXPECT_NE(e.find("unknown key 'butterfly.mas_kg'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'butterfly.mass_kg'"), std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:2:"), std::string::npos) << e;
  const std::string s = error_of("[strok]\nfrequency_hz = 3\n");
  EXPECT_NE(s.find("'stroke.frequency_hz'"), std::string::npos) << s;
}

TEST(SceneFile, WrongTypeNamesTheKeyAndWhatIsAllowed) {
  const std::string e = error_of("[butterfly]\nmass_kg = \"heavy\"\n");
  EXPECT_NE(e.find("butterfly.mass_kg"), std::string::npos) << e;
  EXPECT_NE(e.find("a finite number > 0"), std::string::npos) << e;
  EXPECT_NE(e.find("\"heavy\""), std::string::npos) << e;
}

TEST(SceneFile, NonFiniteOrNonPositiveValuesAreRejected) {
  for (const char* bad :
       {"[butterfly]\nmass_kg = nan", "[butterfly]\nmass_kg = inf", "[butterfly]\nmass_kg = 0",
        "[butterfly]\nmass_kg = -1e-3", "[butterfly]\nwing_length_m = 0",
        "[butterfly]\nwing_width_m = -0.1", "[stroke]\nfrequency_hz = 0",
        "[stroke]\nfrequency_hz = -inf", "[simulation]\ntime_step_s = 0",
        "[simulation]\ntime_step_s = nan", "[simulation]\nduration_s = -20"}) {
    const std::string e = error_of(bad);
    const std::string key = std::string(bad).substr(std::string(bad).find('\n') + 1);
    EXPECT_NE(e.find(key.substr(0, key.find(' '))), std::string::npos) << bad << " -> " << e;
    EXPECT_NE(e.find("must be"), std::string::npos) << e;
  }
}

TEST(SceneFile, StepMustDivideTheDurationIntoWholeSteps) {
  const std::string e = error_of("[simulation]\nduration_s = 1.0\ntime_step_s = 0.3\n");
  EXPECT_NE(e.find("simulation.time_step_s"), std::string::npos) << e;
  EXPECT_NE(e.find("whole number of steps"), std::string::npos) << e;
  // 1e-9 s of slack: 0.1 s steps over 1 s pass although 10 * 0.1 != 1 exactly.
  EXPECT_EQ(error_of("[simulation]\nduration_s = 1.0\ntime_step_s = 0.1\n"), "");
}

TEST(SceneFile, UnknownShapeListsTheShapes) {
  const std::string e = error_of("[butterfly]\nwing_shape = \"elliptic\"\n");
  EXPECT_NE(e.find("butterfly.wing_shape"), std::string::npos) << e;
  EXPECT_NE(e.find("\"narrowing\", \"widening\", \"rectangle\""), std::string::npos) << e;
}

TEST(SceneOverrides, ValuesAreReadAsTomlAndStringsMayBeBare) {
  SceneConfig c =
      load_scene(std::nullopt, {"stroke.phi_up_deg=15", "butterfly.wing_shape=rectangle"});
  EXPECT_NEAR(c.flight.stroke.phi_up_rad, 15 * M_PI / 180, 1e-15);
  EXPECT_EQ(c.flight.butterfly.wing_shape, physics::WingShape::rectangle);
  c = load_scene(std::nullopt, {"butterfly.wing_shape=\"narrowing\""});
  EXPECT_EQ(c.flight.butterfly.wing_shape, physics::WingShape::narrowing);
}

TEST(SceneOverrides, BadOverridesNameTheKey) {
  EXPECT_NE(error_of_set({"stroke.phi_upp_deg=3"}).find("did you mean 'stroke.phi_up_deg'"),
            std::string::npos);
  EXPECT_NE(error_of_set({"butterfly.mass_kg=-1"}).find("--set butterfly.mass_kg=-1"),
            std::string::npos);
  EXPECT_NE(error_of_set({"nonsense"}).find("expected section.key=value"), std::string::npos);
}

TEST(SceneFile, MissingFileIsNamed) {
  try {
    load_scene(std::filesystem::path("/nonexistent/scene.toml"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.toml"), std::string::npos);
  }
}

TEST(SceneFile, OverridesApplyAfterTheFile) {
  const auto path = std::filesystem::temp_directory_path() / "papilio_scene_test.toml";
  std::ofstream(path) << "[stroke]\nfrequency_hz = 8\n";
  const SceneConfig c = load_scene(path, {"stroke.frequency_hz=9"});
  EXPECT_EQ(c.flight.stroke.frequency_hz, 9.0);
  std::filesystem::remove(path);
}

TEST(SceneFile, NearestKeyFindsCloseMisspellings) {
  EXPECT_EQ(nearest_key("air.densty_kg_m3"), "air.density_kg_m3");
  EXPECT_EQ(nearest_key("simulation.timestep_s"), "simulation.time_step_s");
}

}  // namespace
}  // namespace papilio::io

namespace papilio::io {
namespace {

TEST(SceneFile, CameraKeysFrameTheSubjectWithinTheirRanges) {
  const SceneConfig c = load_scene(
      std::nullopt, {"camera.mode=orbit", "camera.orbit_radius_m=0.5", "camera.orbit_period_s=4",
                     "camera.follow_screen_fraction=0.4", "camera.hold_screen_fraction=0.2",
                     "camera.static_target_m=[1, 2, 3]", "camera.side_elevation_deg=30"});
  EXPECT_EQ(c.frame.camera.mode, scene::CameraMode::orbit);
  EXPECT_EQ(c.frame.camera.orbit_radius_m, 0.5);
  EXPECT_EQ(c.frame.camera.orbit_period_s, 4.0);
  EXPECT_EQ(c.frame.camera.follow_screen_fraction, 0.4);
  EXPECT_EQ(c.frame.camera.hold_screen_fraction, 0.2);
  EXPECT_EQ(c.frame.camera.static_target_m, glm::dvec3(1, 2, 3));
  EXPECT_EQ(c.frame.camera.side_elevation_deg, 30.0);
  EXPECT_EQ(load_scene(std::nullopt, {"camera.mode=static"}).frame.camera.mode,
            scene::CameraMode::static_);
  EXPECT_NE(error_of_set({"camera.mode=crane"})
                .find("one of \"follow\", \"side\", \"fixed\", "
                      "\"static\", \"orbit\""),
            std::string::npos);
  EXPECT_NE(error_of_set({"camera.hold_screen_fraction=2"}).find("a number in [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of_set({"camera.side_elevation_deg=90"}).find("a number in [-80, 80]"),
            std::string::npos);
  EXPECT_NE(error_of_set({"camera.orbit_period_s=0"}).find("camera.orbit_period_s"),
            std::string::npos);
}

TEST(SceneFile, ToneCurveAndExposureKeys) {
  const SceneConfig c =
      load_scene(std::nullopt, {"render.tone_curve=none", "render.exposure_ev=-1.5"});
  EXPECT_FALSE(c.frame.environment.filmic);
  EXPECT_EQ(c.frame.environment.exposure_ev, -1.5f);
  EXPECT_TRUE(load_scene(std::nullopt, {}).frame.environment.filmic);  // the default
  EXPECT_NE(error_of_set({"render.tone_curve=aces"}).find("\"filmic\" (an ACES fit) or \"none\""),
            std::string::npos);
  EXPECT_NE(error_of_set({"render.exposure_ev=11"}).find("a number in [-10, 10]"),
            std::string::npos);
}

}  // namespace
}  // namespace papilio::io

namespace papilio::io {
namespace {

TEST(SceneFile, SetKeysAreReadAndPlacingWithoutAFileIsRefused) {
  const SceneConfig c = parse_scene(
      "[set]\nfile = \"garden.glb\"\nnodes = [\"fence\", \"rose\"]\noffset_m = [1, -4, 2]\n"
      "yaw_deg = 30\nscale = 0.5\n[[path.waypoint]]\nposition_m = [0.0, 0.0, 3.0]\n"
      "[path]\nclearance_m = 0.02\n",
      "test.toml");
  EXPECT_EQ(c.set.file, "garden.glb");
  EXPECT_EQ(c.set.nodes, (std::vector<std::string>{"fence", "rose"}));
  EXPECT_EQ(c.set.offset_m, glm::dvec3(1, -4, 2));
  EXPECT_EQ(c.set.yaw_deg, 30);
  EXPECT_EQ(c.set.scale, 0.5);
  EXPECT_EQ(c.path->clearance_m, 0.02);
  for (const char* key : {"set.scale=2", "set.yaw_deg=10", "set.nodes=[\"a\"]"}) {
    const std::string e = error_of_set({key});
    EXPECT_NE(e.find(std::string(key).substr(0, std::string(key).find('='))), std::string::npos)
        << e;
    EXPECT_NE(e.find("set.file is not given"), std::string::npos) << e;
  }
  EXPECT_NE(error_of("[set]\nnodes = [\"a\", \"a\"]\nfile = \"g.glb\"\n").find("distinct"),
            std::string::npos);
  EXPECT_NE(error_of("[set]\nscale = 0\nfile = \"g.glb\"\n").find("[1e-4, 1e4]"),
            std::string::npos);
  EXPECT_NE(error_of("[[path.waypoint]]\nposition_m = [0.0, 0.0, 3.0]\n[path]\nclearance_m = 2\n")
                .find("path.clearance_m"),
            std::string::npos);
}

}  // namespace
}  // namespace papilio::io
