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

// The scan at a 10x coarser step only finds the bracket, which runs at the
// scene's own step confirm: the trim is the all-fine search's to the bit,
// for the paper's butterfly and a flock's corners, in fewer runs' worth of
// steps. (A coarse run is a tenth of a fine one.)
TEST(Trim, TheCoarseScanGivesTheFineSearchsAngleToTheBit) {
  struct Case {
    double mass_factor, frequency_hz;
  };
  for (const Case c : {Case{1.0, 10.0}, Case{0.9 * 0.9 * 0.9, 9.5}, Case{1.1 * 1.1 * 1.1, 10.5},
                       Case{1.3, 10.0}}) {
    FlightParams p = paper_defaults();
    p.butterfly.mass_kg *= c.mass_factor;
    p.stroke.frequency_hz = c.frequency_hz;
    TrimOptions fine;
    fine.coarse_scan = false;
    const TrimResult all_fine = trim_phi_up(p, fine);
    const TrimResult scanned = trim_phi_up(p);
    ASSERT_TRUE(all_fine.found) << all_fine.message;
    ASSERT_TRUE(scanned.found) << scanned.message;
    EXPECT_EQ(scanned.phi_up_deg, all_fine.phi_up_deg) << c.mass_factor << ", " << c.frequency_hz;
    EXPECT_EQ(scanned.residual_climb_rate_m_s, all_fine.residual_climb_rate_m_s);
    EXPECT_EQ(scanned.mean_forward_speed_m_s, all_fine.mean_forward_speed_m_s);
    // Each scan point but the bracket's two is a tenth of a run.
    const int scan_points = static_cast<int>(std::floor(all_fine.phi_up_deg)) + 2;
    const double fine_runs_worth = 0.1 * scan_points + (scanned.simulations - scan_points);
    EXPECT_LT(fine_runs_worth, 0.6 * all_fine.simulations)
        << scanned.simulations << " runs against " << all_fine.simulations;
  }
}

TEST(Trim, AScanThatFindsNoLevelFlightSaysSoWithTheFineRunsNumbers) {
  FlightParams p = paper_defaults();
  p.butterfly.mass_kg = 5e-3;  // far too heavy: no φ_up in [0, 45] levels it
  TrimOptions fine;
  fine.coarse_scan = false;
  const TrimResult all_fine = trim_phi_up(p, fine);
  const TrimResult scanned = trim_phi_up(p);
  ASSERT_FALSE(all_fine.found);
  EXPECT_FALSE(scanned.found);
  EXPECT_EQ(scanned.message, all_fine.message);
  EXPECT_EQ(scanned.phi_up_deg, all_fine.phi_up_deg);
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
