#include "takt/profile/time_optimal_batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

#include "takt/error.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

// Cases a thread takes at a time: large enough that handing them out costs nothing beside solving.
constexpr std::size_t kCasesPerGrab = 256;

SolveOutcome solved(const SolveCase& c) {
  try {
    return {time_optimal_profile(c.start, c.target, c.limits, c.min_duration), ""};
  } catch (const std::exception& e) {
    return {JerkTrajectory{}, e.what()};
  }
}

}  // namespace

std::vector<SolveOutcome> solve_time_optimal(std::span<const SolveCase> cases, int threads) {
  std::vector<SolveOutcome> out(cases.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (;;) {
      const std::size_t first = next.fetch_add(kCasesPerGrab);
      if (first >= cases.size()) return;
      const std::size_t last = std::min(cases.size(), first + kCasesPerGrab);
      for (std::size_t i = first; i < last; ++i) out[i] = solved(cases[i]);
    }
  };
  const std::size_t helpers =
      std::min<std::size_t>(std::size_t(std::max(threads, 1)) - 1, cases.size() / kCasesPerGrab);
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < helpers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return out;
}

}  // namespace takt
