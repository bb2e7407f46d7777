// Group flight's physics (physics/flock.h): a seed makes the same flock
// member by member whatever the count; each member is trimmed to level flight
// for its own size and frequency; the runs do not depend on the thread count.
#include "physics/flock.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "base/input_error.h"

namespace papilio::physics {
namespace {

FlockParams varied(int count) {
  FlockParams f;
  f.count = count;
  f.seed = 2026;
  f.size_min = 0.85;
  f.size_max = 1.15;
  f.frequency_min_hz = 9.0;
  f.frequency_max_hz = 11.0;
  return f;
}

TEST(Flock, ASeedMakesTheSameMembersWhateverTheCount) {
  const auto few = make_flock(paper_defaults(), varied(5));
  const auto many = make_flock(paper_defaults(), varied(50));
  ASSERT_EQ(few.size(), 5u);
  ASSERT_EQ(many.size(), 50u);
  for (std::size_t k = 0; k < few.size(); ++k) {
    EXPECT_EQ(few[k].size, many[k].size);
    EXPECT_EQ(few[k].params.stroke.frequency_hz, many[k].params.stroke.frequency_hz);
    EXPECT_EQ(few[k].start.x_m, many[k].start.x_m);
  }
  // Unset, the frequencies spread 5 % about the scene's own.
  FlockParams plain;
  plain.count = 20;
  FlightParams at12 = paper_defaults();
  at12.stroke.frequency_hz = 12.0;
  for (const FlockMember& m : make_flock(at12, plain)) {
    EXPECT_GE(m.params.stroke.frequency_hz, 0.95 * 12.0);
    EXPECT_LT(m.params.stroke.frequency_hz, 1.05 * 12.0);
  }
  FlockParams other = varied(5);
  other.seed = 2027;
  EXPECT_NE(make_flock(paper_defaults(), other)[0].size, few[0].size);
  for (const FlockMember& m : many) {
    EXPECT_GE(m.size, 0.85);
    EXPECT_LT(m.size, 1.15);
    EXPECT_GE(m.params.stroke.frequency_hz, 9.0);
    EXPECT_LT(m.params.stroke.frequency_hz, 11.0);
    EXPECT_LE(std::abs(m.start.x_m), 1.0);
    EXPECT_LE(std::abs(m.start.y_m), 0.3);
    // Scaled geometrically: mass with the cube, body area with the square.
    EXPECT_NEAR(m.params.butterfly.mass_kg / 0.319e-3, m.size * m.size * m.size, 1e-12);
    EXPECT_NEAR(m.params.butterfly.body_area_m2 / 1e-4, m.size * m.size, 1e-12);
  }
  // Not in sync: the phases spread over the stroke.
  double lo = 10, hi = -10;
  for (const FlockMember& m : many) {
    lo = std::min(lo, m.params.stroke.phase_rad);
    hi = std::max(hi, m.params.stroke.phase_rad);
  }
  EXPECT_GT(hi - lo, 4.0);
}

TEST(Flock, WithASeparationEveryStartKeepsItsDistance) {
  FlockParams f = varied(60);
  const auto loose = make_flock(paper_defaults(), f);
  auto closest = [](const std::vector<FlockMember>& m) {
    double d = 1e9;
    for (std::size_t a = 0; a < m.size(); ++a)
      for (std::size_t b = a + 1; b < m.size(); ++b)
        d = std::min(d, std::hypot(m[a].start.x_m - m[b].start.x_m, m[a].start.y_m - m[b].start.y_m,
                                   m[a].start.z_m - m[b].start.z_m));
    return d;
  };
  EXPECT_LT(closest(loose), 0.2);  // scattered at random, some start close
  f.separation_m = 0.2;
  const auto apart = make_flock(paper_defaults(), f);
  EXPECT_GE(closest(apart), 0.2);
  // Still the seed's members, by their own streams: sizes unchanged.
  for (std::size_t k = 0; k < apart.size(); ++k) EXPECT_EQ(apart[k].size, loose[k].size);
  f.separation_m = 2.0;  // 60 members 2 m apart in a 2 x 0.6 x 2 m box: no room
  try {
    make_flock(paper_defaults(), f);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flock.scatter_m"), std::string::npos) << e.what();
  }
}

TEST(Flock, EveryMemberIsTrimmedToLevelFlightForItsOwnSize) {
  std::vector<FlockMember> members = make_flock(paper_defaults(), varied(10));
  const FlockTrim trim = trim_flock(members, varied(10));
  EXPECT_EQ(trim.grid_sizes, 3);
  EXPECT_EQ(trim.grid_frequencies, 3);
  const std::vector<FlightSummary> runs = summarize_flock(members);
  double worst = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    worst = std::max(worst, std::abs(runs[k].mean_climb_rate_m_s));
    std::printf(
        "member %zu: size %.3f, %.2f Hz, phi_up %.2f deg: climb %.2f cm/s, %.1f cm/s "
        "forward\n",
        k, members[k].size, members[k].params.stroke.frequency_hz,
        rad_to_deg(members[k].params.stroke.phi_up_rad), 100 * runs[k].mean_climb_rate_m_s,
        100 * runs[k].mean_forward_speed_m_s);
  }
  // Level (MODEL.md §7: within 1 cm/s over the second half), each at its own
  // size, frequency and phase (measured: within 0.3 cm/s).
  EXPECT_LT(worst, 0.01);
  // Untrimmed, the paper's φ_up does not hold them level.
  const std::vector<FlightSummary> raw = summarize_flock(make_flock(paper_defaults(), varied(10)));
  double raw_worst = 0;
  for (const FlightSummary& s : raw)
    raw_worst = std::max(raw_worst, std::abs(s.mean_climb_rate_m_s));
  EXPECT_GT(raw_worst, 0.1);
}

TEST(Flock, TheTrimsAndRunsAreTheSameOnOneThreadAndOnMany) {
  std::vector<FlockMember> members = make_flock(paper_defaults(), varied(6));
  std::vector<FlockMember> again = members;
  trim_flock(members, varied(6), 1);
  trim_flock(again, varied(6), 3);
  for (std::size_t k = 0; k < members.size(); ++k)
    EXPECT_EQ(members[k].params.stroke.phi_up_rad, again[k].params.stroke.phi_up_rad);
  const auto one = summarize_flock(members, 1);
  const auto three = summarize_flock(members, 3);
  for (std::size_t k = 0; k < members.size(); ++k) {
    EXPECT_EQ(one[k].final_state.y_m, three[k].final_state.y_m);
    EXPECT_EQ(one[k].final_state.z_m, three[k].final_state.z_m);
    EXPECT_EQ(one[k].final_state.x_m, three[k].final_state.x_m);
  }
}

TEST(Flock, AMemberOfSizeOneInPhaseIsThePapersButterfly) {
  FlockParams f;
  f.count = 1;
  f.size_min = f.size_max = 1.0;
  f.frequency_min_hz = f.frequency_max_hz = 10.0;
  f.phase_min = f.phase_max = 0.0;
  f.scatter_x_m = f.scatter_y_m = f.scatter_z_m = 0.0;
  const auto members = make_flock(paper_defaults(), f);
  const FlightSummary a = summarize_flock(members)[0];
  const FlightSummary b = summarize_flight(make_flight_model(paper_defaults()));
  EXPECT_EQ(a.final_state.y_m, b.final_state.y_m);
  EXPECT_EQ(a.final_state.z_m, b.final_state.z_m);
}

}  // namespace
}  // namespace papilio::physics
