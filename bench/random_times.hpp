#pragma once
// The table of random times the random-access benches cycle through, and each of a few instants
// timed alone for a median and a worst case.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

namespace takt::bench {

// `count` random times over [0, duration], the same for every run (4096 by default, a power of
// two: the loops wrap with a mask); fewer are the first of the same sequence.
inline std::vector<double> random_times(double duration, std::size_t count = 4096) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> time(0.0, duration);
  std::vector<double> times(count);
  for (double& t : times) t = time(rng);
  return times;
}

// call(t) timed alone at each instant, kTimings times, the instant's time the least of them (an
// interruption of the machine falls on one timing, not on all): the median, the 99th percentile and
// the worst [µs] over the instants, as the state's counters.
template <class Call>
void count_median_and_worst(benchmark::State& state, const std::vector<double>& instants, const Call& call) {
  constexpr int kTimings = 3;
  std::vector<double> each;
  for (const double t : instants) {
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kTimings; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      call(t);
      least = std::min(
          least, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    each.push_back(least);
  }
  std::sort(each.begin(), each.end());
  state.counters["median_us"] = each[each.size() / 2];
  state.counters["p99_us"] = each[each.size() * 99 / 100];
  state.counters["worst_us"] = each.back();
}

}  // namespace takt::bench
