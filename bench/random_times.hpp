#pragma once
// The table of random times the random-access benches cycle through.
#include <random>
#include <vector>

namespace takt::bench {

// 4096 random times over [0, duration], the same for every run (a power of two: the loops wrap
// with a mask).
inline std::vector<double> random_times(double duration) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> time(0.0, duration);
  std::vector<double> times(4096);
  for (double& t : times) t = time(rng);
  return times;
}

}  // namespace takt::bench
