#pragma once

#include <vector>

#include "takt/design/nsga2_design.hpp"
#include "takt/design/population_search.hpp"

namespace takt {

/// A polish's budget: at most this many evaluations of the compass search (docs/design-spec.md,
/// "Convergence").
inline constexpr unsigned kPolishEvaluations = 2000;

/// A design problem's first objective alone, as a single-objective search over its box: every
/// feasible design beats every infeasible one, less violation beats more (as NSGA-II ranks them).
[[nodiscard]] SearchProblem first_objective(const DesignProblem& problem);

/// The front's least-f1 design searched further on f1 alone (what a move-and-settle design
/// recommends; NSGA-II spreads its effort over the front and ends near the front's end, not on it):
/// SaDE populations seeded with it and `seeds`, as many generations as `options` gives NSGA-II, each
/// population's best then polished by a compass search. The design found joins the front, the designs it
/// dominates leave it, and the knee and hypervolume follow. Deterministic for a seed, whatever the threads.
[[nodiscard]] DesignResult with_polished_best(const DesignProblem& problem, const OptimizerOptions& options,
                                              DesignResult result,
                                              std::vector<std::vector<double>> seeds = {});

/// The knee searched further. First the front's fast end, by with_polished_best() (the knee rule's
/// line runs from it); then, at the knee of that front, the least f1 among designs whose f2 is at
/// most the knee's (an ε-constraint search), by SaDE seeded with the knee and the front's designs
/// within the constraint, each population's best polished. The design found is the knee; it joins
/// the front, the designs it dominates leave it, and the hypervolume follows. Deterministic for a
/// seed, whatever the threads.
[[nodiscard]] DesignResult with_polished_knee(const DesignProblem& problem, const OptimizerOptions& options,
                                              DesignResult nsga2);

}  // namespace takt
