// A group keeps apart (MODEL.md §8 "group flight"): every figure is measured on
// the replay of each member's own flight, at every step, not the planner's samples.
#include "plan/group_planner.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "physics/simulation.h"
#include "physics/trim.h"
#include "plan/body_position.h"
#include "support/input_error_of.h"
#include "test_paths.h"

namespace papilio::plan {
namespace {

using test_paths::at;
using testing::input_error_of;

constexpr double kPassM = 0.05;  // the planner's tolerance for passing a waypoint

GroupMember member(const std::string& name, glm::dvec3 start, double heading_deg,
                   std::vector<Waypoint> waypoints) {
  GroupMember m;
  m.name = name;
  m.params = physics::paper_defaults();
  m.start.x_m = start.x;
  m.start.y_m = start.y;
  m.start.z_m = start.z;
  m.start.heading_rad = physics::deg_to_rad(heading_deg);
  PathSpec path;
  path.waypoints = std::move(waypoints);
  m.path = path;
  return m;
}

// Two paths that cross at their middles at the same time: A along +z through
// (0, 0, 4), B along -x through it.
std::vector<GroupMember> crossing() {
  return {member("a", {0, 0, 0}, 0, {at(0, 0, 4), at(0, 0, 8)}),
          member("b", {4, 0, 4}, -90, {at(0, 0, 4), at(-4, 0, 4)})};
}

struct Replayed {
  std::vector<std::vector<glm::dvec3>> positions;  // member, step
};

Replayed replay(const std::vector<GroupMember>& members, const GroupPlan& g) {
  Replayed r;
  for (std::size_t k = 0; k < members.size(); ++k) {
    std::vector<glm::dvec3> p;
    physics::run_flight(
        g.flights[k],
        [&](std::int64_t, double, const physics::State& x) { p.push_back(body_position_m(x)); },
        members[k].start);
    r.positions.push_back(std::move(p));
  }
  return r;
}

double closest_at_any_step(const Replayed& r) {
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < r.positions.size(); ++a)
    for (std::size_t b = a + 1; b < r.positions.size(); ++b) {
      const std::size_t n = std::min(r.positions[a].size(), r.positions[b].size());
      for (std::size_t i = 0; i < n; ++i)
        closest = std::min(closest, glm::length(r.positions[a][i] - r.positions[b][i]));
    }
  return closest;
}

double closest_to(const std::vector<glm::dvec3>& flown, const glm::dvec3& point) {
  double d = std::numeric_limits<double>::infinity();
  for (const glm::dvec3& p : flown) d = std::min(d, glm::length(p - point));
  return d;
}

TEST(GroupPlanner, WithoutSeparationCrossingPathsCollide) {
  const auto members = crossing();
  const GroupPlan g = plan_group(members, {});
  EXPECT_TRUE(std::isnan(g.closest_m));
  EXPECT_LT(closest_at_any_step(replay(members, g)), 0.05);  // the test below can fail
}

TEST(GroupPlanner, KeepsCrossingPathsApartAtEveryStepAndEachStillFollowsItsPath) {
  const auto members = crossing();
  GroupPlanOptions options;
  options.separation_m = 0.2;
  const GroupPlan g = plan_group(members, options);
  EXPECT_EQ(g.bent, 1);  // b gives way to a, which keeps its own plan
  const Replayed r = replay(members, g);
  const double closest = closest_at_any_step(r);
  EXPECT_GE(closest, 0.2);
  EXPECT_NEAR(g.closest_m, closest, 0.005);  // the planner's 1 ms samples saw the same
  // Both still reach their last waypoints within the planner's tolerance.
  EXPECT_LT(closest_to(r.positions[0], {0, 0, 8}), kPassM);
  EXPECT_LT(closest_to(r.positions[1], {-4, 0, 4}), kPassM);
  // a flew exactly as it would alone.
  PlanOptions own_end;
  own_end.end_s = g.end_s;
  const Plan alone = plan_flight(members[0].params, *members[0].path, own_end, members[0].start);
  const auto own = physics::make_flight_model(members[0].params, alone.schedule).controls;
  ASSERT_EQ(g.flights[0].controls.size(), own.size());
  for (std::size_t i = 0; i < own.size(); ++i) {
    ASSERT_EQ(g.flights[0].controls[i].phi_rad, own[i].phi_rad) << i;
    ASSERT_EQ(g.flights[0].controls[i].bank_rad, own[i].bank_rad) << i;
  }
}

TEST(GroupPlanner, LineAbreastOnOneShiftedPathNeedsNoBend) {
  std::vector<GroupMember> members;
  for (int k = 0; k < 4; ++k) {
    const double x = 0.35 * k;
    std::string name = "m";  // (not "m" + ...: GCC 12's false -Wrestrict)
    name += std::to_string(k);
    members.push_back(member(name, {x, 0, 0}, 0, {at(x, 0.3, 4), at(x + 1, 0.3, 8)}));
  }
  GroupPlanOptions options;
  options.separation_m = 0.2;
  const GroupPlan g = plan_group(members, options);
  EXPECT_EQ(g.bent, 0);
  EXPECT_GE(closest_at_any_step(replay(members, g)), 0.2);
}

TEST(GroupPlanner, IsTheSameOnOneThreadAsOnTwo) {
  auto members = crossing();
  members[1].params.stroke.phase_rad = 2.0;  // and with a stroke phase
  GroupPlanOptions one;
  one.separation_m = 0.2;
  one.threads = 1;
  GroupPlanOptions two = one;
  two.threads = 2;
  const GroupPlan a = plan_group(members, one), b = plan_group(members, two);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(a.flights[k].controls.size(), b.flights[k].controls.size());
    for (std::size_t i = 0; i < a.flights[k].controls.size(); ++i)
      ASSERT_EQ(a.flights[k].controls[i].phi_rad, b.flights[k].controls[i].phi_rad);
  }
  EXPECT_GE(closest_at_any_step(replay(members, a)), 0.2);
}

TEST(GroupPlanner, RefusesStartsCloserThanTheSeparationNamingBoth) {
  auto members = crossing();
  members[1].start.x_m = 0.1;
  members[1].start.z_m = 0.0;
  GroupPlanOptions options;
  options.separation_m = 0.2;
  const std::string e = input_error_of([&] { plan_group(members, options); });
  EXPECT_NE(e.find("'a' and 'b'"), std::string::npos) << e;
  EXPECT_NE(e.find("start"), std::string::npos) << e;
  EXPECT_NE(e.find("flock.separation_m"), std::string::npos) << e;
}

TEST(GroupPlanner, RefusesTwoCruisersThatMeet) {
  // Both fly the paper's trimmed cruise from rest, the same flight along two
  // tracks that cross 3 m from each start: they reach the crossing together.
  std::vector<GroupMember> members(2);
  physics::FlightParams p = physics::paper_defaults();
  p.stroke.phi_up_rad = physics::deg_to_rad(physics::trim_phi_up(p).phi_up_deg);
  for (auto& m : members) m.params = p;
  members[0].name = "along";
  members[0].start.z_m = 2.0;  // along +z through (0, 0, 5)
  members[1].name = "across";
  members[1].start.x_m = -3.0;  // along +x through it
  members[1].start.z_m = 5.0;
  members[1].start.heading_rad = physics::deg_to_rad(90);
  GroupPlanOptions options;
  options.separation_m = 0.5;
  const std::string e = input_error_of([&] { plan_group(members, options); });
  EXPECT_NE(e.find("'along' and 'across'"), std::string::npos) << e;
  EXPECT_NE(e.find("neither flies a path"), std::string::npos) << e;
}

TEST(Planner, FliesAPathWithAStrokePhase) {
  // Among them phases whose first downstroke is shorter than a time step
  // (0.7499) or whose first upstroke is (0.2499).
  for (double share : {0.37, 0.2499, 0.7499, 0.74999}) {
    physics::FlightParams p = physics::paper_defaults();
    p.stroke.phase_rad = share * 2 * 3.141592653589793;
    PathSpec path;
    path.waypoints = {at(0.5, 0.5, 4), at(0.5, 0.5, 8)};  // not planar: the bank steers too
    const Plan plan = plan_flight(p, path);
    const auto samples = physics::record_flight(physics::make_flight_model(p, plan.schedule), 12);
    std::vector<glm::dvec3> flown;
    for (const auto& s : samples) flown.push_back(body_position_m(s.state));
    EXPECT_LT(closest_to(flown, {0.5, 0.5, 4}), kPassM) << share;
    EXPECT_LT(closest_to(flown, {0.5, 0.5, 8}), kPassM) << share;
  }
}

TEST(GroupPlanner, AMemberWhosePathEndsFirstFliesOnAlongIt) {
  // a's path ends at z = 2 while b's goes on to z = 12: past its path (and
  // the second it flies through its end) a flies on level along its heading
  // until the group's end, not towards a frozen point.
  std::vector<GroupMember> members = {member("a", {0, 0, 0}, 0, {at(0, 0.5, 2)}),
                                      member("b", {1, 0, 0}, 0, {at(1, 0, 12)})};
  const GroupPlan g = plan_group(members, {});
  const Replayed r = replay(members, g);
  ASSERT_GT(g.end_s, 5.0);
  const std::size_t steps_2s = static_cast<std::size_t>(2.0 * 12000);
  const glm::dvec3 end = r.positions[0].back();
  const glm::dvec3 before = r.positions[0][r.positions[0].size() - 1 - steps_2s];
  EXPECT_LT(std::abs(end.y - before.y), 0.05);  // level
  EXPECT_GT(end.z - before.z, 2.0);             // and moving on, about its speed
  EXPECT_LT(std::abs(end.x), 0.05);
}

}  // namespace
}  // namespace papilio::plan
