#pragma once
// Classical 4th-order Runge-Kutta for any state that supports +, and * by a scalar.

namespace papilio::physics {

// One RK4 step given the derivative at the step's start (f_start), midpoint
// (f_mid, used by stages 2 and 3) and end (f_end), each a callable of the state.
// Splitting by stage time lets a caller compute time-only terms once per time.
template <typename State, typename FStart, typename FMid, typename FEnd>
State rk4_step_staged(const FStart& f_start, const FMid& f_mid, const FEnd& f_end, double h,
                      const State& x) {
  const State k1 = f_start(x);
  const State k2 = f_mid(x + k1 * (0.5 * h));
  const State k3 = f_mid(x + k2 * (0.5 * h));
  const State k4 = f_end(x + k3 * h);
  return x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
}

template <typename State, typename Derivative>
State rk4_step(const Derivative& f, double t, double h, const State& x) {
  return rk4_step_staged([&](const State& s) { return f(t, s); },
                         [&](const State& s) { return f(t + 0.5 * h, s); },
                         [&](const State& s) { return f(t + h, s); }, h, x);
}

}  // namespace papilio::physics
