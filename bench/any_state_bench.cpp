// Speed of the time-optimal motion from any state on fixed tables of cases (tests/data/time_optimal/
// peer_durations.csv, drawn as a peer online generator's random suite draws them, and
// peer_min_durations.csv, the same with a least duration each): the mean over the table, and each
// case timed alone (the least of kRepeats runs, so that an interrupt does not count) for the median
// and the worst case. Run: build/bench/takt_bench --benchmark_filter=AnyState
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "takt/profile/time_optimal.hpp"

namespace {

constexpr int kRepeats = 200;

struct Case {
  takt::State start, target;
  takt::StateLimits limits;
  double min_duration = 0.0;
};

std::vector<Case> read_cases(const std::string& name) {
  std::vector<Case> out;
  std::ifstream in(TAKT_BENCH_DATA "/time_optimal/" + name);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> x;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) x.push_back(std::stod(f));
    const double min_duration = x.size() > 12 ? x[11] : 0.0;  // a duration column follows it
    out.push_back(
        {{x[0], x[1], x[2], 0.0}, {x[3], x[4], x[5], 0.0}, {x[6], x[7], x[8], x[9], x[10]}, min_duration});
  }
  return out;
}

void run_table(benchmark::State& state, const std::vector<Case>& table) {
  for (auto _ : state) {
    for (const Case& c : table)
      benchmark::DoNotOptimize(takt::time_optimal_profile(c.start, c.target, c.limits, c.min_duration));
  }
  state.SetItemsProcessed(state.iterations() * int64_t(table.size()));
  std::vector<double> each;
  for (const Case& c : table) {
    double least = 1e30;
    for (int i = 0; i < kRepeats; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(takt::time_optimal_profile(c.start, c.target, c.limits, c.min_duration));
      least = std::min(
          least, std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count());
    }
    each.push_back(least);
  }
  std::sort(each.begin(), each.end());
  state.counters["cases"] = double(table.size());
  state.counters["median_ns"] = each[each.size() / 2];
  state.counters["worst_ns"] = each.back();
}

void BM_AnyStateTimeOptimal(benchmark::State& state) {
  static const std::vector<Case> table = read_cases("peer_durations.csv");
  run_table(state, table);
}
BENCHMARK(BM_AnyStateTimeOptimal)->Unit(benchmark::kMicrosecond);

// The same motions asked to take at least a given duration (what synchronizing moving axes needs).
void BM_AnyStateMinDuration(benchmark::State& state) {
  static const std::vector<Case> table = read_cases("peer_min_durations.csv");
  run_table(state, table);
}
BENCHMARK(BM_AnyStateMinDuration)->Unit(benchmark::kMicrosecond);

}  // namespace
