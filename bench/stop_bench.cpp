// Speed of the path-following stop on examples/move.toml (its text below): a stop requested at each of a
// fixed set of random instants (seed 1), ticking at a controller's 1 kHz and at the command's default 10 kHz;
// the mean over the instants, and each timed alone for the median and the worst. Run: build/bench/takt_bench
// --benchmark_filter=PathStop
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "takt/coordinated/path_stop.hpp"
#include "takt/spec/move_file.hpp"

namespace {

constexpr int kInstants = 100;

void BM_PathStop(benchmark::State& state) {
  const double rate = double(state.range(0));
  const takt::MoveSpec spec = takt::parse_move_spec(
      R"(kind = "move"
sync = "time"
[start]
r = 660.0
[target]
r = 350.0
theta = 1.5707963267948966
z = 8.0
[axis.r]
kind = "time-optimal"
[axis.r.limits]
velocity = 800.0
acceleration = 3000.0
jerk = 30000.0
[axis.theta]
kind = "time-optimal"
[axis.theta.limits]
velocity = 3.0
acceleration = 8.0
jerk = 80.0
[axis.z]
kind = "time-optimal"
[axis.z.limits]
velocity = 100.0
acceleration = 1000.0
jerk = 20000.0
)",
      "move.toml");
  const takt::Path path{takt::Move(spec)};
  takt::StopLimits limits;
  for (const takt::Axis a : takt::kAllAxes) limits[a] = spec.axes[a]->limits;
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> instant(0.0, path.duration());
  std::vector<double> at(kInstants);
  for (double& t : at) t = instant(random);
  for (auto _ : state) {
    for (const double t : at) benchmark::DoNotOptimize(takt::fastest_stop(path, t, limits, rate));
  }
  state.SetItemsProcessed(state.iterations() * kInstants);
  std::vector<double> each;
  for (const double t : at) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(takt::fastest_stop(path, t, limits, rate));
    each.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(each.begin(), each.end());
  state.counters["median_us"] = each[each.size() / 2];
  state.counters["worst_us"] = each.back();
}
BENCHMARK(BM_PathStop)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
