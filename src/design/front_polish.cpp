#include "takt/design/front_polish.hpp"

#include <algorithm>
#include <chrono>

namespace takt {
namespace {

// The search for the least f1: SaDE populations of this size, as many generations as NSGA-II's.
constexpr int kBestSearchPopulation = 32;
constexpr int kBestSearchLength = 2;
// Penalised like NSGA-II's ranking: every feasible design beats every infeasible one.
constexpr double kSearchPenalty = 1e30;

}  // namespace

SearchProblem first_objective(const DesignProblem& problem) {
  const auto [lo, hi] = problem.bounds();
  return {.objective =
              [&problem](const std::vector<double>& x) {
                const DesignEvaluation e = problem.evaluate(x);
                return e.feasible() ? e.objectives[0] : kSearchPenalty * (1.0 + e.violation);
              },
          .lower = lo,
          .upper = hi};
}

DesignResult with_polished_best(const DesignProblem& problem, const OptimizerOptions& options,
                                DesignResult result, std::vector<std::vector<double>> seeds) {
  const auto started = std::chrono::steady_clock::now();
  const DesignPoint& best = result.front.front();  // the front is sorted by f1
  const SearchProblem search = first_objective(problem);
  const OptimizerOptions single{.population = kBestSearchPopulation,
                                .generations = kBestSearchLength * options.generations,
                                .seed = options.seed,
                                .threads = options.threads};
  seeds.insert(seeds.begin(), best.x);
  seeds.resize(std::min<std::size_t>(seeds.size(), kBestSearchPopulation));
  const SearchResult found = polished(search, population_search(search, single, seeds), kPolishEvaluations);
  if (found.x == best.x) return result;
  std::vector<DesignPoint> points = std::move(result.front);
  points.push_back({found.x, {}});
  DesignResult out = front_result(problem, std::move(points));
  out.evaluations = result.evaluations + found.evaluations;
  out.wall_time =
      result.wall_time + std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace takt
