// [[butterfly_instance]] tables (io/scene/scene_instances.h).
#include <gtest/gtest.h>

#include "base/input_error.h"
#include "io/scene/scene_file.h"

namespace papilio::io {
namespace {

std::string error_of(const std::string& toml) {
  try {
    parse_scene(toml, "s.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneInstances, EachTableIsOneButterflyWithItsOwnKeys) {
  const SceneConfig c = parse_scene(
      "[[butterfly_instance]]\nname = \"lead\"\nstart_m = [1, 2, 3]\nheading_deg = 90\n"
      "phase = 0.25\nmass_kg = 4e-4\nwing_length_m = 0.06\nwing_width_m = 0.03\n"
      "frequency_hz = 9\n[[butterfly_instance]]\n[[butterfly_instance]]\nname = \"b-3\"\n",
      "s.toml");
  ASSERT_EQ(c.instances.size(), 3u);
  const ButterflyInstance& a = c.instances[0];
  EXPECT_EQ(a.name, "lead");
  EXPECT_EQ(a.start_m, glm::dvec3(1, 2, 3));
  EXPECT_EQ(a.heading_deg, 90);
  EXPECT_EQ(a.phase, 0.25);
  EXPECT_EQ(a.mass_kg, 4e-4);
  EXPECT_EQ(a.wing_length_m, 0.06);
  EXPECT_EQ(a.wing_width_m, 0.03);
  EXPECT_EQ(a.frequency_hz, 9);
  // Unset: the scene's butterfly at the origin, named by its place.
  EXPECT_EQ(c.instances[1].name, "butterfly_02");
  EXPECT_EQ(c.instances[1].start_m, glm::dvec3(0.0));
  EXPECT_FALSE(c.instances[1].mass_kg.has_value());
  EXPECT_EQ(c.instances[2].name, "b-3");
}

TEST(SceneInstances, BadTablesNameTheTableKeyAndWhatIsAllowed) {
  EXPECT_NE(error_of("[[butterfly_instance]]\nstart_m = [1, 2]\n")
                .find("s.toml:2:11: key 'butterfly_instance[1].start_m' must be an array of 3"),
            std::string::npos);
  EXPECT_NE(error_of("[[butterfly_instance]]\n[[butterfly_instance]]\nphase = 1.5\n")
                .find("key 'butterfly_instance[2].phase' must be a number in [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of("[[butterfly_instance]]\nmass = 1\n")
                .find("unknown key 'butterfly_instance[1].mass' (an instance has name,"),
            std::string::npos);
  for (const char* bad :
       {"a b", "-x", "camera", "render_camera", "flight", "a_name_of_thirty-three_bytes_xyz1"})
    EXPECT_NE(error_of("[[butterfly_instance]]\nname = \"" + std::string(bad) + "\"\n")
                  .find("must be 1 to 32 letters, digits, '_' or '-', starting with"),
              std::string::npos)
        << bad;
  EXPECT_NE(error_of("[[butterfly_instance]]\nname = \"x\"\n[[butterfly_instance]]\nname = \"x\"\n")
                .find("butterfly_instance[2] is named 'x' as an earlier one"),
            std::string::npos);
  // "a" and "A" would write a_a.chan and a_A.chan: one file on a case-insensitive disk.
  EXPECT_NE(error_of("[[butterfly_instance]]\nname = \"lead\"\n[[butterfly_instance]]\n"
                     "name = \"Lead\"\n")
                .find("butterfly_instance[2] is named 'Lead' as an earlier one ('lead'); names "
                      "are unique, ignoring case"),
            std::string::npos);
  EXPECT_NE(
      error_of("butterfly_instance = 3\n").find("must be tables, written [[butterfly_instance]]"),
      std::string::npos);
  EXPECT_NE(error_of("[[butterfly_instance]]\nstart_m = [0, 1e300, 0]\n").find("[-10000, 10000]"),
            std::string::npos);
  EXPECT_NE(error_of("[[butterfly_instance]]\nfrequency_hz = 0\n").find("[0.1, 1000]"),
            std::string::npos);
}

TEST(SceneInstances, APathIsTheScenesShiftedOrItsOwnWaypoints) {
  const SceneConfig c = parse_scene(
      "[[butterfly_instance]]\npath = \"scene\"\n"
      "[[butterfly_instance]]\nstart_m = [1, 0, 0]\n[butterfly_instance.path]\n"
      "cruise_speed_m_s = 1.5\n"
      "[[butterfly_instance.path.waypoint]]\nposition_m = [1, 0.5, 4]\nhover_s = 1\n"
      "[[butterfly_instance.path.waypoint]]\nposition_m = [2, 0.5, 6]\n"
      "[[butterfly_instance]]\n",
      "s.toml");
  ASSERT_EQ(c.instances.size(), 3u);
  EXPECT_TRUE(c.instances[0].scene_path);
  EXPECT_FALSE(c.instances[0].own_path.has_value());
  ASSERT_TRUE(c.instances[1].own_path.has_value());
  EXPECT_FALSE(c.instances[1].scene_path);
  const plan::PathSpec& own = *c.instances[1].own_path;
  EXPECT_EQ(own.cruise_speed_m_s, 1.5);
  ASSERT_EQ(own.waypoints.size(), 2u);
  EXPECT_EQ(own.waypoints[0].position_m, glm::dvec3(1, 0.5, 4));
  EXPECT_EQ(own.waypoints[0].hover_s, 1.0);
  EXPECT_NE(own.source.find("butterfly_instance[2].path"), std::string::npos);
  EXPECT_FALSE(c.instances[2].scene_path || c.instances[2].own_path);  // it cruises
}

TEST(SceneInstances, AModelFileIsItsOwn) {
  const SceneConfig c =
      parse_scene("[[butterfly_instance]]\nmodel_file = \"models/red.glb\"\n", "s.toml");
  EXPECT_EQ(c.instances[0].model_file, "models/red.glb");
  EXPECT_NE(error_of("[[butterfly_instance]]\nmodel_file = \"\"\n")
                .find("key 'butterfly_instance[1].model_file' must be a non-empty string"),
            std::string::npos);
}

TEST(SceneInstances, BadPathsNameTheKey) {
  EXPECT_NE(error_of("[[butterfly_instance]]\npath = \"mine\"\n")
                .find("key 'butterfly_instance[1].path' must be \"scene\""),
            std::string::npos);
  EXPECT_NE(error_of("[[butterfly_instance]]\n[butterfly_instance.path]\ncruise_speed_m_s = 2\n")
                .find("[butterfly_instance[1].path] needs at least one"),
            std::string::npos);
  EXPECT_NE(error_of("[[butterfly_instance]]\n[butterfly_instance.path]\nfile = \"g.csv\"\n")
                .find("unknown key 'butterfly_instance[1].path.file'"),
            std::string::npos);
  EXPECT_NE(error_of("[[butterfly_instance]]\n[[butterfly_instance.path.waypoint]]\n"
                     "position_m = [0, 0, 1e9]\n")
                .find("key 'butterfly_instance[1].path.waypoint[1].position_m' must be a number"),
            std::string::npos);
  EXPECT_NE(error_of("[flock]\nseparation_m = -1\n").find("flock.separation_m"), std::string::npos);
}

// "Silent nonsense" the probe found: butterflies that start, or are sent, under the ground.
TEST(SceneInstances, NoButterflyStartsOrFliesToAWaypointBelowTheGround) {
  EXPECT_NE(error_of("[[butterfly_instance]]\nname = \"low\"\nstart_m = [0, -100, 0]\n")
                .find("butterfly_instance 'low' starts at y = -100 m, not above the ground "
                      "(environment.ground_height_m = -4)"),
            std::string::npos);
  EXPECT_NE(error_of("[[butterfly_instance]]\n[butterfly_instance.path]\n"
                     "[[butterfly_instance.path.waypoint]]\nposition_m = [0, -5, 3]\n")
                .find("path waypoint 1 at y = -5 m is not above the ground"),
            std::string::npos);
  EXPECT_NE(error_of("[[path.waypoint]]\nposition_m = [0, -4, 3]\n")
                .find("[path] waypoint 1 at y = -4 m is not above the ground"),
            std::string::npos);
  EXPECT_NE(error_of("[environment]\nground_height_m = 1\n")
                .find("environment.ground_height_m = 1 m is not below the butterfly's start"),
            std::string::npos);
  EXPECT_NE(error_of("[flock]\ncount = 3\nscatter_m = [0, 10000, 0]\n")
                .find("flock.scatter_m's y = 10000 m scatters starts down to y = -10000 m"),
            std::string::npos);
  // At and above it is fine, and a lower ground makes room.
  EXPECT_EQ(error_of("[[butterfly_instance]]\nstart_m = [0, -3.9, 0]\n"), "(no error)");
  EXPECT_EQ(error_of("[environment]\nground_height_m = -200\n[[butterfly_instance]]\n"
                     "start_m = [0, -100, 0]\n"),
            "(no error)");
}

}  // namespace
}  // namespace papilio::io
