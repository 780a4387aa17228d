// Speed of coordinated moves: Move::at(t) for three time-optimal axes, and the exact peak wafer
// acceleration and least slip margin of such a move. Run: build/bench/takt_bench --benchmark_filter=Move
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "random_times.hpp"
#include "takt/coordinated/move.hpp"
#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/profile/time_optimal.hpp"

namespace {

takt::AxisSpec time_optimal_axis(double distance, const takt::MotionLimits& limits) {
  return {takt::Profile(takt::ProfileKind::kTimeOptimal, takt::time_optimal_profile(distance, limits)),
          limits, 0.0};
}

// examples/move.toml: 660 → 350 mm, a quarter turn, 8 mm up, every axis ending with the slowest.
takt::Move three_axis_move() {
  takt::MoveSpec spec;
  spec.start[takt::Axis::kR] = 660.0;
  spec.target[takt::Axis::kR] = 350.0;
  spec.target[takt::Axis::kTheta] = 1.5707963267948966;
  spec.target[takt::Axis::kZ] = 8.0;
  spec.axes[takt::Axis::kR] = time_optimal_axis(310.0, {800.0, 3000.0, 3000.0, 30000.0, 30000.0});
  spec.axes[takt::Axis::kTheta] = time_optimal_axis(1.5707963267948966, {3.0, 8.0, 8.0, 80.0, 80.0});
  spec.axes[takt::Axis::kZ] = time_optimal_axis(8.0, {100.0, 1000.0, 1000.0, 20000.0, 20000.0});
  return takt::Move(spec);
}

using takt::bench::random_times;

// One Move::at(t) per iteration at random times over the move.
void BM_MoveAt(benchmark::State& state) {
  const takt::Move move = three_axis_move();
  const std::vector<double> times = random_times(move.duration());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(move.at(times[k]));
    k = (k + 1) & (times.size() - 1);
  }
}
BENCHMARK(BM_MoveAt);

void BM_MoveWaferExtremes(benchmark::State& state) {
  const takt::Move move = three_axis_move();
  for (auto _ : state) benchmark::DoNotOptimize(takt::wafer_extremes(move));
}
BENCHMARK(BM_MoveWaferExtremes)->Unit(benchmark::kMicrosecond);

// One time-optimal axis alone, at random times (what Move::at does three times).
void BM_TimeOptimalRandomAt(benchmark::State& state) {
  const takt::Profile p(takt::ProfileKind::kTimeOptimal,
                        takt::time_optimal_profile(310.0, {800.0, 3000.0, 3000.0, 30000.0, 30000.0}));
  const std::vector<double> times = random_times(p.duration());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.at(times[k]));
    k = (k + 1) & (times.size() - 1);
  }
}
BENCHMARK(BM_TimeOptimalRandomAt);
}  // namespace
