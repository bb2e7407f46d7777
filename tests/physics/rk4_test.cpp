// RK4 is 4th order: halving h cuts the global error about 16 times.
#include "physics/rk4.h"

#include <cmath>

#include <gtest/gtest.h>

#include "physics/flight.h"

namespace papilio::physics {
namespace {

// Harmonic oscillator y'' = -y from y = 1, v = 0: y(t) = cos t. Uses the
// flight State so the operators the model relies on are exercised too.
double error_at_end(double h) {
  const auto f = [](double, const State& s) { return State{s.vy_m_s, 0, -s.y_m, 0}; };
  State x{1.0, 0.0, 0.0, 0.0};
  const int n = static_cast<int>(std::lround(2.0 / h));
  for (int i = 0; i < n; ++i) x = rk4_step(f, i * h, h, x);
  return std::abs(x.y_m - std::cos(2.0));
}

TEST(Rk4, HalvingTheStepCutsTheErrorSixteenfold) {
  for (double h : {0.1, 0.05, 0.025}) {
    const double ratio = error_at_end(h) / error_at_end(h / 2);
    EXPECT_GT(ratio, 14.0) << "h = " << h;
    EXPECT_LT(ratio, 18.0) << "h = " << h;
  }
}

TEST(Rk4, TimeDependentRightHandSideIsFourthOrder) {
  // y' = cos t, y(0) = 0: y = sin t. Exercises the stage times t, t+h/2, t+h.
  auto err = [](double h) {
    const auto f = [](double t, const State&) { return State{std::cos(t), 0, 0, 0}; };
    State x{};
    const int n = static_cast<int>(std::lround(3.0 / h));
    for (int i = 0; i < n; ++i) x = rk4_step(f, i * h, h, x);
    return std::abs(x.y_m - std::sin(3.0));
  };
  const double ratio = err(0.1) / err(0.05);
  EXPECT_GT(ratio, 14.0);
  EXPECT_LT(ratio, 18.0);
}

TEST(FlightStep, StagedStepEqualsGenericRk4OnTheModel) {
  const FlightModel m = make_flight_model(paper_defaults());
  const State x{0.1, 0.2, -0.3, 2.5};
  const double t = 0.0123, h = 1.0 / 12000;
  const State a = step(m, t, h, x);
  const State b =
      rk4_step([&m](double tt, const State& s) { return derivative(m, tt, s); }, t, h, x);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.z_m, b.z_m);
  EXPECT_EQ(a.vy_m_s, b.vy_m_s);
  EXPECT_EQ(a.vz_m_s, b.vz_m_s);
}

}  // namespace
}  // namespace papilio::physics
