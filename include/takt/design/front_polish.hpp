#pragma once

#include <chrono>
#include <vector>

#include "takt/design/nsga2_design.hpp"
#include "takt/design/population_search.hpp"

namespace takt {

/// A polish's budget: at most this many evaluations of the compass search (docs/design-spec.md,
/// "Convergence").
inline constexpr unsigned kPolishEvaluations = 2000;

/// The ends of the knee rule's line: the points where the front's slope, each objective relative
/// to its least value, is kEndSlope (the fast end) and 1/kEndSlope (the slow end)
/// (docs/method.md §3).
inline constexpr double kEndSlope = 1e-3;

/// Weights of the two objectives: a point of the front picked by the least weighted sum.
struct ObjectiveWeights {
  double f1 = 0.0;
  double f2 = 0.0;
  /// A zero weight drops its objective (an objective may be infinite: a design without a jerk).
  [[nodiscard]] double of(const Objectives& f) const {
    return (f1 == 0.0 ? 0.0 : f1 * f[0]) + (f2 == 0.0 ? 0.0 : f2 * f[1]);
  }
};

/// The weights whose least sum is the point of the front where its slope, each objective relative
/// to the front's least value, is −1/`slope`: f1/least f1 + slope · f2/least f2.
[[nodiscard]] ObjectiveWeights slope_weights(const std::vector<DesignPoint>& front, double slope);

/// The design least by w·f (feasible designs first), each candidate repaired first
/// (DesignProblem::repaired): SaDE populations seeded with the front's designs best by it, each
/// population's best polished. Deterministic for a seed, whatever the threads.
[[nodiscard]] SearchResult least_weighted_sum(const DesignProblem& problem, const OptimizerOptions& options,
                                              const std::vector<DesignPoint>& front, ObjectiveWeights w);

/// The front with designs `found` joined to it (the designs they dominate leave; knee and
/// hypervolume follow), `evaluations` and the time since `started` added to the run's.
[[nodiscard]] DesignResult joined(const DesignProblem& problem, DesignResult result,
                                  const std::vector<std::vector<double>>& found, long long evaluations,
                                  std::chrono::steady_clock::time_point started);

/// Whether a search's infeasible candidates are scored at DesignProblem::repaired() (then
/// penalised only when that is infeasible too) or penalised as they are.
enum class Repair { kInfeasible, kNone };

/// A design problem's first objective alone, as a single-objective search over its box: every
/// feasible design beats every infeasible one, less violation beats more (as NSGA-II ranks them).
[[nodiscard]] SearchProblem first_objective(const DesignProblem& problem,
                                            Repair repair = Repair::kInfeasible);

/// The front's least-f1 design searched further on f1 alone (what a move-and-settle design
/// recommends; NSGA-II spreads its effort over the front and ends near the front's end, not on it):
/// SaDE populations seeded with it and `seeds`, as many generations as `options` gives NSGA-II, each
/// population's best then polished by a compass search; then each of `starts` polished on its own (a
/// multi-start, polished_each()), the best of all kept. The populations penalise infeasible
/// candidates, the polishes repair them (Repair). The design found joins the front, the designs
/// it dominates leave it, and the knee and hypervolume follow. Deterministic for a seed, whatever the
/// threads.
[[nodiscard]] DesignResult with_polished_best(const DesignProblem& problem, const OptimizerOptions& options,
                                              DesignResult result,
                                              std::vector<std::vector<double>> seeds = {},
                                              const std::vector<std::vector<double>>& starts = {});

/// The knee searched further. First the front's fast end, by with_polished_best(); then the ends
/// of the knee rule's line (kEndSlope) and the knee rule's point between them, each a weighted-sum
/// search (least_weighted_sum()), then the knee polished as the least f1 at its f2 (an
/// ε-constraint compass search). The designs found join the front, the designs they dominate leave
/// it, and the hypervolume follows; the knee is the one found. Deterministic for a seed, whatever
/// the threads.
[[nodiscard]] DesignResult with_polished_knee(const DesignProblem& problem, const OptimizerOptions& options,
                                              DesignResult nsga2);

}  // namespace takt
