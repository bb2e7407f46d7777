// The trim search on other parameters: another mass or frequency gives
// another angle, or a clear message that none in range gives level flight.
#include "physics/trim.h"

#include <cmath>

#include <gtest/gtest.h>

#include "physics/simulation.h"

namespace papilio::physics {
namespace {

TEST(Trim, HeavierButterflyNeedsAnotherAngleAndFliesLevelThere) {
  FlightParams p = paper_defaults();
  p.butterfly.mass_kg = 0.36e-3;
  const TrimResult r = trim_phi_up(p);
  ASSERT_TRUE(r.found) << r.message;
  EXPECT_GT(std::abs(r.phi_up_deg - 12.77), 0.1);
  p.stroke.phi_up_rad = deg_to_rad(r.phi_up_deg);
  EXPECT_NEAR(summarize_flight(make_flight_model(p)).mean_climb_rate_m_s, 0.0, 1e-3);
}

TEST(Trim, HigherFrequencyGivesAnotherAngle) {
  FlightParams p = paper_defaults();
  p.stroke.frequency_hz = 12.0;
  const TrimResult r = trim_phi_up(p);
  ASSERT_TRUE(r.found) << r.message;
  EXPECT_GT(std::abs(r.phi_up_deg - 12.77), 0.1);
  EXPECT_NEAR(r.residual_climb_rate_m_s, 0.0, 1e-3);
}

TEST(Trim, ReportsWhenNoAngleInRangeLevelsTheFlight) {
  FlightParams p = paper_defaults();
  p.butterfly.mass_kg = 5e-3;  // far too heavy for these wings
  const TrimResult r = trim_phi_up(p);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.message.find("no phi_up"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("descending"), std::string::npos) << r.message;
}

TEST(NonFiniteRun, StopsWithTheStepWhereItHappened) {
  FlightParams p = paper_defaults();
  p.butterfly.mass_kg = 1e-300;  // accelerations overflow within a few steps
  try {
    summarize_flight(make_flight_model(p));
    FAIL() << "expected NonFiniteStateError";
  } catch (const NonFiniteStateError& e) {
    EXPECT_GT(e.step_index, 0);
    EXPECT_NE(std::string(e.what()).find("step " + std::to_string(e.step_index)),
              std::string::npos);
  }
}

}  // namespace
}  // namespace papilio::physics
