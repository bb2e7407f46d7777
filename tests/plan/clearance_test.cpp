// Keeping clear of the world, measured here by brute force: every RK4 step's
// body centre against a plane and a box worked out in the test, not by the
// library under test.
#include "plan/clearance.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "physics/params.h"
#include "physics/simulation.h"
#include "plan/body_position.h"
#include "support/box_mesh.h"

namespace papilio::plan {
namespace {

using test::box_distance;
using test::box_mesh;

// The paper's flight (it sinks about 3 m over 20 s) and every step's body centre.
struct Recorded {
  physics::FlightModel flight = physics::make_flight_model(physics::paper_defaults());
  std::vector<std::pair<double, glm::dvec3>> steps;
  Recorded() {
    physics::run_flight(flight, [&](std::int64_t, double t, const physics::State& x) {
      steps.push_back({t, body_position_m(x)});
    });
  }
};

const Recorded& paper_flight() {
  static const Recorded r;
  return r;
}

constexpr double kReachM = 0.0577, kClearanceM = 0.01;

TEST(Clearance, TheFirstStepNearerTheGroundThanTheClearanceIsTheBruteForceOne) {
  const Recorded& r = paper_flight();
  for (const double ground_m : {-1.0, -2.0, -2.9}) {
    const world::SolidWorld w({}, ground_m);
    const Clearance c{&w, kReachM, kClearanceM};
    double expected_s = -1;
    for (const auto& [t, p] : r.steps)
      if (p.y - ground_m < kReachM + kClearanceM) {
        expected_s = t;
        break;
      }
    ASSERT_GT(expected_s, 0) << ground_m;
    const auto contact = first_contact(r.flight, {}, c);
    ASSERT_TRUE(contact) << ground_m;
    EXPECT_EQ(contact->t_s, expected_s) << ground_m;  // the very step
    EXPECT_EQ(contact->surface, "ground");
    EXPECT_NEAR(contact->point_m.y, ground_m, 1e-12);
    EXPECT_LT(contact->gap_m, kClearanceM);
  }
  const world::SolidWorld below({}, -3.5);  // the flight ends at y = -3.0
  EXPECT_FALSE(first_contact(r.flight, {}, {&below, kReachM, kClearanceM}));
}

TEST(Clearance, TheFirstStepNearerABoxIsTheBruteForceOne) {
  const Recorded& r = paper_flight();
  // A post beside the flight's line (it flies along +z, sinking): the flight
  // passes it at a distance that crosses the clearance part way.
  int met = 0;
  for (const double x_m : {0.05, 0.066, 0.2}) {
    const glm::dvec3 lo(x_m, -5.0, 20.0), hi(x_m + 0.1, 2.0, 20.1);
    const world::SolidWorld w({box_mesh("post", lo, hi)}, -100.0);
    double expected_s = -1;
    for (const auto& [t, p] : r.steps)
      if (box_distance(p, lo, hi) < kReachM + kClearanceM) {
        expected_s = t;
        break;
      }
    const auto contact = first_contact(r.flight, {}, {&w, kReachM, kClearanceM});
    if (expected_s < 0) {
      EXPECT_FALSE(contact) << x_m;
      continue;
    }
    ASSERT_TRUE(contact) << x_m;
    // Embree's float vertices: the step may differ where the distance is
    // within a few µm of the bound.
    EXPECT_NEAR(contact->t_s, expected_s, 2e-4) << x_m;
    EXPECT_EQ(contact->surface, "post");
    ++met;
  }
  EXPECT_EQ(met, 2);  // 5 and 6.6 cm off the line come within 6.77 cm; 20 cm does not
}

TEST(Clearance, AWaypointInsideNearOrBelowIsRefusedNamingTheSurfaceAndAFreePoint) {
  const world::SolidWorld w({box_mesh("box", {-0.5f, 0.0f, 2.0f}, {0.5f, 1.0f, 3.0f})}, -1.0);
  const Clearance c{&w, kReachM, kClearanceM};
  auto message = [&](glm::dvec3 p) {
    PathSpec path;
    path.source = "s.toml [path]";
    path.waypoints = {Waypoint{}};
    path.waypoints[0].position_m = p;
    try {
      check_path_clear(path, c);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string inside = message({0.0, 0.5, 2.5});
  EXPECT_NE(inside.find("waypoint 1 at [0, 0.5, 2.5] m is inside 'box'"), std::string::npos)
      << inside;
  EXPECT_NE(inside.find("the nearest free point is"), std::string::npos) << inside;
  // 5 mm from the box's top, outside it.
  const std::string near = message({0.0, 1.0 + kReachM + 0.005, 2.5});
  EXPECT_NE(near.find("cm from 'box'"), std::string::npos) << near;
  EXPECT_NE(near.find("[0, 1.07, 2.5] m"), std::string::npos) << near;  // reach + clearance + 1 mm
  const std::string below = message({3.0, -1.5, 0.0});
  EXPECT_NE(below.find("below the ground"), std::string::npos) << below;
  EXPECT_NE(below.find("[3, -0.931, 0] m"), std::string::npos) << below;
  EXPECT_EQ(message({3.0, 0.5, 0.0}), "");
  // A guide key is named by its time.
  PathSpec guide;
  guide.source = "g.csv";
  guide.guide = {GuideKey{0.0, {3.0, 0.5, 0.0}}, GuideKey{1.5, {0.0, 0.5, 2.5}}};
  try {
    check_path_clear(guide, c);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the guide at t = 1.5 s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace papilio::plan
