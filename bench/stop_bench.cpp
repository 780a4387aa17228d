// Speed of the path-following stop on examples/move.toml: a stop requested at each of a
// fixed set of random instants (seed 1; 10⁴ at a controller's 1 kHz, 10³ at the command's default
// 10 kHz);
// the mean over the instants, and each timed alone for the median and the worst. Run: build/bench/takt_bench
// --benchmark_filter=PathStop
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include "random_times.hpp"
#include "takt/coordinated/path_stop.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/spec/move_file.hpp"

namespace {

void BM_PathStop(benchmark::State& state) {
  const double rate = double(state.range(0));
  const auto instants = std::size_t(state.range(1));
  const std::string file = TAKT_BENCH_EXAMPLES "/move.toml";
  const takt::MoveSpec spec = takt::parse_move_spec(takt::read_text_file(file), file);
  const takt::Path path{takt::Move(spec)};
  takt::StopLimits limits;
  for (const takt::Axis a : takt::kAllAxes) limits[a] = spec.axes[a]->limits;
  const std::vector<double> at = takt::bench::random_times(path.duration(), instants);
  for (auto _ : state) {
    for (const double t : at) benchmark::DoNotOptimize(takt::fastest_stop(path, t, limits, rate));
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(instants));
  takt::bench::count_median_and_worst(
      state, at, [&](double t) { benchmark::DoNotOptimize(takt::fastest_stop(path, t, limits, rate)); });
}
BENCHMARK(BM_PathStop)
    ->Args({1000, 10000})
    ->Args({10000, 1000})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
