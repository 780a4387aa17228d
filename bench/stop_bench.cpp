// Speed of the path-following stop on examples/move.toml: a stop requested at each of a
// fixed set of random instants (seed 1), ticking at a controller's 1 kHz and at the command's default 10 kHz;
// the mean over the instants, and each timed alone for the median and the worst. Run: build/bench/takt_bench
// --benchmark_filter=PathStop
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "takt/coordinated/path_stop.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/spec/move_file.hpp"

namespace {

constexpr int kInstants = 100;

void BM_PathStop(benchmark::State& state) {
  const double rate = double(state.range(0));
  const std::string file = TAKT_BENCH_EXAMPLES "/move.toml";
  const takt::MoveSpec spec = takt::parse_move_spec(takt::read_text_file(file), file);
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
