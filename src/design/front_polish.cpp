#include "takt/design/front_polish.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace takt {
namespace {

// The search for the least f1: SaDE populations of this size, as many generations as NSGA-II's.
constexpr int kBestSearchPopulation = 32;
constexpr int kBestSearchLength = 2;
// Penalised like NSGA-II's ranking: every feasible design beats every infeasible one.
constexpr double kSearchPenalty = 1e30;

// f1 where f2 is at most `ceiling`; beyond it, infeasible by how far (no ceiling: infinity).
SearchProblem first_objective_below(const DesignProblem& problem, double ceiling) {
  const auto [lo, hi] = problem.bounds();
  return {.objective =
              [&problem, ceiling](const std::vector<double>& x) {
                const DesignEvaluation e = problem.evaluate(x);
                const double f2 = e.objectives[1];
                const double over = f2 > ceiling ? (f2 - ceiling) / std::abs(ceiling) : 0.0;
                return e.feasible() && over == 0.0 ? e.objectives[0]
                                                   : kSearchPenalty * (1.0 + e.violation + over);
              },
          .lower = lo,
          .upper = hi};
}

OptimizerOptions single_objective(const OptimizerOptions& options) {
  return {.population = kBestSearchPopulation,
          .generations = kBestSearchLength * options.generations,
          .seed = options.seed,
          .threads = options.threads};
}

// The front with `found` joined to it (the designs it dominates leave; knee and hypervolume follow),
// its evaluations and time added to the run's.
DesignResult joined(const DesignProblem& problem, DesignResult result, const SearchResult& found,
                    std::chrono::steady_clock::time_point started) {
  std::vector<DesignPoint> points = std::move(result.front);
  points.push_back({found.x, {}});
  DesignResult out = front_result(problem, std::move(points));
  out.evaluations = result.evaluations + found.evaluations;
  out.wall_time =
      result.wall_time + std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace

SearchProblem first_objective(const DesignProblem& problem) {
  return first_objective_below(problem, std::numeric_limits<double>::infinity());
}

DesignResult with_polished_best(const DesignProblem& problem, const OptimizerOptions& options,
                                DesignResult result, std::vector<std::vector<double>> seeds) {
  const auto started = std::chrono::steady_clock::now();
  const DesignPoint& best = result.front.front();  // the front is sorted by f1
  const SearchProblem search = first_objective(problem);
  seeds.insert(seeds.begin(), best.x);
  seeds.resize(std::min<std::size_t>(seeds.size(), kBestSearchPopulation));
  const SearchResult found = population_search(search, single_objective(options), seeds, kPolishEvaluations);
  if (found.x == best.x) return result;
  return joined(problem, std::move(result), found, started);
}

DesignResult with_polished_knee(const DesignProblem& problem, const OptimizerOptions& options,
                                DesignResult nsga2) {
  // The knee rule's line runs from the front's fast end, which NSGA-II leaves short of the front.
  DesignResult result = with_polished_best(problem, options, std::move(nsga2));
  const auto started = std::chrono::steady_clock::now();
  const DesignPoint knee = result.front[result.knee];
  const SearchProblem search = first_objective_below(problem, knee.objectives[1]);
  // The knee, then the front's designs beyond it (f1 rising, f2 falling: all within the ceiling).
  std::vector<std::vector<double>> seeds;
  for (std::size_t i = result.knee; i < result.front.size() && seeds.size() < kBestSearchPopulation; ++i)
    seeds.push_back(result.front[i].x);
  const SearchResult found = population_search(search, single_objective(options), seeds, kPolishEvaluations);
  if (found.value >= knee.objectives[0]) return result;
  DesignResult out = joined(problem, std::move(result), found, started);
  const auto at =
      std::find_if(out.front.begin(), out.front.end(), [&](const DesignPoint& p) { return p.x == found.x; });
  if (at != out.front.end()) out.knee = std::size_t(at - out.front.begin());
  return out;
}

}  // namespace takt
