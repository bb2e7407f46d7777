// Times the default 20 s run (240,000 RK4 steps); target: under 100 ns per step.
// Run: build/tests/bench/papilio_physics_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include "physics/simulation.h"
#include "physics/trim.h"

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
  state.counters["time_per_step"] = benchmark::Counter(
      static_cast<double>(steps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DefaultRun)->Unit(benchmark::kMillisecond);

void BM_Trim(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(trim_phi_up(paper_defaults()));
}
BENCHMARK(BM_Trim)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
