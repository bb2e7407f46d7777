// Times the default 20 s run (240,000 RK4 steps); target: under 100 ns per step.
// Run: build/tests/bench/papilio_physics_bench --benchmark_repetitions=5
#include <algorithm>
#include <cmath>

#include <benchmark/benchmark.h>

#include "physics/flock.h"
#include "physics/simulation.h"
#include "physics/trim.h"
#include "plan/plan_report.h"
#include "plan/planner.h"

namespace {

using namespace papilio::physics;

void BM_DefaultRun(benchmark::State& state) {
  const FlightModel m = make_flight_model(paper_defaults());
  const auto steps = step_count(m.params.simulation);
  for (auto _ : state) {
    const State end = run_flight(m, [](std::int64_t, double, const State&) {});
    benchmark::DoNotOptimize(end);
  }
  // Seconds per RK4 step, printed with an SI prefix (e.g. 85n = 85 ns).
  state.counters["time_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(BM_DefaultRun)->Unit(benchmark::kMillisecond);

void BM_Trim(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(trim_phi_up(paper_defaults()));
}
BENCHMARK(BM_Trim)->Unit(benchmark::kMillisecond)->Iterations(3);

// Issue 9's target: a 20 s flight through 10 waypoints planned in under 2 s.
// A zigzag climb and descent in 3D, flown at 2 m/s, with a hover on the way and at the end.
void BM_Plan20sThroughTenWaypoints(benchmark::State& state) {
  papilio::plan::PathSpec path;
  for (int k = 1; k <= 10; ++k) {
    papilio::plan::Waypoint w;
    w.position_m = {k % 2 == 0 ? 0.6 : -0.6, 0.3 * (k % 3), 3.5 * k};
    if (k == 5) w.hover_s = 1.0;
    if (k == 10) w.hover_s = 2.0;
    path.waypoints.push_back(w);
  }
  papilio::plan::Plan plan;
  for (auto _ : state) {
    plan = papilio::plan::plan_flight(paper_defaults(), path);
    benchmark::DoNotOptimize(plan.schedule.half_strokes.data());
  }
  // How well it flies, so a faster planner cannot hide a worse flight.
  const auto replay = papilio::physics::make_flight_model(paper_defaults(), plan.schedule);
  const auto report = papilio::plan::evaluate_plan(replay, path, plan.reference);
  double worst_miss = 0;
  for (const auto& w : report.waypoints) worst_miss = std::max(worst_miss, w.miss_m);
  state.counters["flight_s"] = plan.schedule.end_s;
  state.counters["mean_dev_cm"] = 100 * report.mean_deviation_m;
  state.counters["worst_miss_cm"] = 100 * worst_miss;
}
BENCHMARK(BM_Plan20sThroughTenWaypoints)->Unit(benchmark::kMillisecond)->Iterations(1);

// Timed waypoints every 0.3 m along a gentle weave at 1 m/s: the reference's
// timing and the search are linear in their number (a dense timed path is a
// guide in all but name). Compare the time per waypoint across the sizes.
void BM_PlanManyTimedWaypoints(benchmark::State& state) {
  papilio::plan::PathSpec path;
  for (int k = 10; k < 10 + state.range(0); ++k) {
    papilio::plan::Waypoint w;
    const double z = 0.3 * k;
    w.position_m = {0.5 * std::sin(z / 5), 0.0, z};
    w.time_s = 3 + (z - 3) / 1.0;
    path.waypoints.push_back(w);
  }
  for (auto _ : state) {
    const auto plan = papilio::plan::plan_flight(paper_defaults(), path);
    benchmark::DoNotOptimize(plan.schedule.half_strokes.data());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PlanManyTimedWaypoints)
    ->Arg(100)
    ->Arg(400)
    ->Arg(1600)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Complexity(benchmark::oN);

// Issue 12's target: physics alone for 1000 butterflies over 20 s in under
// 20 s, on the machine's cores (the flock's default variation: sizes 0.9-1.1,
// 9.5-10.5 Hz, phases spread, each trimmed for level flight on a 3 x 3 grid).
void BM_Flock(benchmark::State& state) {
  FlockParams f;
  f.count = static_cast<int>(state.range(0));
  double worst_climb = 0;
  for (auto _ : state) {
    std::vector<FlockMember> members = make_flock(paper_defaults(), f);
    trim_flock(members, f);
    const std::vector<FlightSummary> runs = summarize_flock(members);
    for (const FlightSummary& r : runs)
      worst_climb = std::max(worst_climb, std::abs(r.mean_climb_rate_m_s));
    benchmark::DoNotOptimize(runs.data());
  }
  state.counters["butterflies"] = static_cast<double>(f.count);
  state.counters["worst_climb_cm_s"] = 100 * worst_climb;
}
BENCHMARK(BM_Flock)->Arg(200)->Arg(1000)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
