#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "takt/design/nsga2_design.hpp"

namespace takt {

/// Independent populations, each its own seed: spread over the threads, they give the same result
/// whatever the thread count, and restarts guard against a population stuck in a local optimum.
inline constexpr int kSearchPopulations = 4;

/// A single-objective search over a box: the objective of a variable vector, and the box.
struct SearchProblem {
  std::function<double(const std::vector<double>&)> objective;
  std::vector<double> lower;
  std::vector<double> upper;
};

/// The best point a search met.
struct SearchResult {
  std::vector<double> x;
  double value = 0.0;
  long long evaluations = 0;
};

/// Self-adaptive differential evolution (pagmo's SaDE with jDE adaptation) over independent
/// populations, each with its own seed (options.seed, seed + 1, …) and each seeded with `seeds`;
/// the populations are spread over options.threads, so the result never depends on the thread
/// count. With `polish_evaluations`, each population's best is polished (as polished() does) before
/// the best is picked: populations that end in different valleys each reach their valley's floor.
/// The polish minimises `polish_problem` when given (the same function wherever the populations'
/// candidates are valid, e.g. one that repairs the rest), else `problem`. Returns the best point
/// (the first of equals, in population order). The objectives must be safe to call from several
/// threads at once.
[[nodiscard]] SearchResult population_search(const SearchProblem& problem, const OptimizerOptions& options,
                                             const std::vector<std::vector<double>>& seeds,
                                             unsigned polish_evaluations = 0,
                                             const SearchProblem* polish_problem = nullptr);

/// What population_search() picks from: each population's best (polished when asked), in population
/// order, each with its own evaluations. For a caller that judges them on a finer model than the
/// search's.
[[nodiscard]] std::vector<SearchResult> population_bests(const SearchProblem& problem,
                                                         const OptimizerOptions& options,
                                                         const std::vector<std::vector<double>>& seeds,
                                                         unsigned polish_evaluations = 0,
                                                         const SearchProblem* polish_problem = nullptr);

/// A local polish of a found point: pagmo's compass search from `start`, steps from 5 % of each
/// variable's range down to 1e-7 of it, at most `evaluations` objective calls; the better of the two
/// (start on a tie). Deterministic.
[[nodiscard]] SearchResult polished(const SearchProblem& problem, const SearchResult& start,
                                    unsigned evaluations);

/// Each start polished on its own (as polished() does, from its objective's value there): a
/// multi-start that reaches the floor of every valley a start lies in. The starts are spread over
/// `threads`; the results, in the starts' order, never depend on the thread count.
[[nodiscard]] std::vector<SearchResult> polished_each(const SearchProblem& problem,
                                                      const std::vector<std::vector<double>>& starts,
                                                      unsigned evaluations, int threads);

}  // namespace takt
