// Cruisers are watched, not steered (clip/cruiser_watch.h): where one's reach
// first touches the set, measured here against the box by hand.
#include "clip/cruiser_watch.h"

#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "clip/cast.h"
#include "io/scene/scene_file.h"
#include "physics/simulation.h"
#include "plan/body_position.h"
#include "support/box_mesh.h"
#include "support/box_set.h"
#include "support/model_test_util.h"

namespace papilio::clip {
namespace {

// A wall across z = 3 m, from the ground at -10 m (far below a cruiser's
// sink from rest) to 0.6 m. `red` cruises into it; `blue`, 3 m to the side,
// passes it; `green` flies a path round it and is the planner's to keep clear.
const glm::dvec3 kWallLo(-1.0, -10.0, 2.9), kWallHi(1.0, 0.6, 3.1);
io::SceneConfig cruisers_and_the_wall(const char* scratch) {
  const auto dir = test::scratch_dir(scratch);
  test::write_box_set(dir / "wall.glb", "wall", kWallLo, kWallHi);
  io::SceneConfig scene = io::parse_scene(
      "[environment]\nground_height_m = -10.0\n[set]\nfile = \"wall.glb\"\n"
      "[simulation]\nduration_s = 4.0\n"
      "[[butterfly_instance]]\nname = \"red\"\n"
      "[[butterfly_instance]]\nname = \"blue\"\nstart_m = [3.0, 0.0, 0.0]\n"
      "[[butterfly_instance]]\nname = \"green\"\nstart_m = [-3.0, 0.0, 0.0]\n"
      "[butterfly_instance.path]\n"
      "[[butterfly_instance.path.waypoint]]\nposition_m = [-3.0, 0.0, 2.0]\n",
      "test.toml");
  scene.source_dir = dir.string();
  return scene;
}

TEST(CruiserWatch, ACruiserIntoTheSetIsReportedAtTheStepItsReachTouches) {
  const io::SceneConfig scene = cruisers_and_the_wall("cruiser_watch");
  std::optional<CastSetup> setup;
  clip_flight(scene, "", nullptr, &setup);
  ASSERT_TRUE(setup);
  const CastFlights flown = fly_cast(scene, setup);
  CruiserWatch watch(*setup);
  EXPECT_FALSE(watch.observer(2)) << "green flies a path: the planner keeps it clear";
  std::optional<double> touch_s;  // red's, measured here
  for (std::size_t k = 0; k < 2; ++k) {
    const physics::StateObserver observe = watch.observer(k);
    ASSERT_TRUE(observe) << flown.members[k].name;
    physics::run_flight(
        flown.flights[k],
        [&](std::int64_t, double t, const physics::State& x) {
          observe(t, x);
          const double gap = test::box_distance(plan::body_position_m(x), kWallLo, kWallHi);
          if (k == 0 && !touch_s && gap < setup->reach_m[0]) touch_s = t;
        },
        flown.members[k].start);
  }
  ASSERT_TRUE(touch_s) << "red should cruise into the wall";
  const std::optional<plan::SurfaceContact>& red = watch.contact(0);
  ASSERT_TRUE(red);
  EXPECT_EQ(red->surface, "wall");
  // The step itself: the world's mesh and this box agree to float precision.
  EXPECT_NEAR(red->t_s, *touch_s, 1.5 * scene.flight.simulation.time_step_s);
  EXPECT_NEAR(red->point_m.z, kWallLo.z, 1e-4);
  EXPECT_FALSE(watch.contact(1)) << "blue passes 2 m from the wall's end";
  EXPECT_NE(watch.text().find("'red' cruises"), std::string::npos) << watch.text();
}

// The bake's own runs carry the watch: a render says it once, and flies on.
TEST(CruiserWatch, TheBakeWarnsOnceOfACruiserThatMeetsTheSet) {
  const io::SceneConfig scene = cruisers_and_the_wall("cruiser_bake");
  std::optional<CastSetup> setup;
  const physics::FlightModel flight = clip_flight(scene, "", nullptr, &setup);
  anim::BakeOptions options;
  options.fps = 10;
  testing::internal::CaptureStderr();
  const scene::Cast cast = bake_cast(scene, flight, options, setup);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(cast.members.size(), 3u);
  const std::size_t warning = err.find("papilio: warning: 'red' cruises");
  EXPECT_NE(warning, std::string::npos) << err;
  EXPECT_NE(err.find("meets 'wall'"), std::string::npos) << err;
  EXPECT_EQ(err.find("papilio: warning:", warning + 1), std::string::npos) << err;
}

}  // namespace
}  // namespace papilio::clip
