// Design wall time at the default budget (population 100 × 250 generations) for the paper's 680 mm
// linear move: symmetric cubic and symmetric quintic. Counter "evaluations/s".
#include <benchmark/benchmark.h>

#include "takt/design/nsga2_design.hpp"

namespace {

void BM_Design(benchmark::State& state) {
  const int degree = int(state.range(0));
  const int threads = int(state.range(1));
  const takt::DesignLimits limits{680.0, 800.0, 0.42, 1709.14, 1709.14};
  const takt::BezierDesignProblem problem(limits, takt::default_ramp_bounds(degree), std::nullopt);
  long long evaluations = 0;
  for (auto _ : state) {
    const auto result =
        takt::design_nsga2(problem, {.population = 100, .generations = 250, .seed = 1, .threads = threads});
    evaluations += result.evaluations;
    benchmark::DoNotOptimize(result.hypervolume);
  }
  state.counters["evaluations/s"] = benchmark::Counter(double(evaluations), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Design)
    ->Args({3, 1})
    ->Args({3, 2})
    ->Args({5, 1})
    ->Args({5, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

}  // namespace
