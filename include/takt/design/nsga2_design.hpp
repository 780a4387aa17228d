#pragma once

#include <functional>
#include <vector>

#include "takt/design/bezier_design.hpp"
#include "takt/design/pareto.hpp"

namespace takt {

/// NSGA-II settings.
struct OptimizerOptions {
  int population = 100;  ///< a multiple of 4, at least 8 (NSGA-II's tournament pairs)
  int generations = 250;
  unsigned seed = 1;
  int threads = 1;  ///< fitness evaluations in parallel; results do not depend on it
  static constexpr int kMaxThreads = 256;

  /// Throws InputError naming the option at fault.
  void validate() const;
};

/// One design on the front: its variables and objectives.
struct DesignPoint {
  std::vector<double> x;
  Objectives objectives;  ///< travel time [s], peak jerk [unit/s³]
};

/// The hypervolume's reference point, per objective: this multiple of the front's worst value.
inline constexpr double kHypervolumeReferenceScale = 1.1;

/// What a design run found.
struct DesignResult {
  std::vector<DesignPoint> front;  ///< the strict Pareto front of every feasible design met, by travel time
  std::size_t knee = 0;            ///< index into front
  Objectives reference{};          ///< hypervolume reference: 1.1 × the front's worst value per objective
  double hypervolume = 0.0;
  long long evaluations = 0;
  double wall_time = 0.0;  ///< [s]
};

/// Called after every generation with (generation, generations, front size).
using DesignProgress = std::function<void(int, int, std::size_t)>;

/// The result of a set of designs: each re-evaluated from its variables, the feasible ones' strict
/// Pareto front sorted by the first objective, its knee, hypervolume reference and hypervolume (the
/// evaluations and wall time are the caller's). Throws InputError when none is feasible.
[[nodiscard]] DesignResult front_result(const DesignProblem& problem, std::vector<DesignPoint> points);

/// Minimises (travel time, peak jerk) with pagmo's NSGA-II. Constraints become a feasibility-first
/// ranking: an infeasible candidate scores (P·(1 + v), P·(1 + v)) with v its violation and P far
/// above any feasible objective, so every feasible design dominates every infeasible one and less
/// violation dominates more. Only feasible designs reach the front. Same seed, same result, whatever
/// the thread count. `seeds` (at most the population; each within the bounds) replace the first
/// random members of the initial population. Throws InputError when no feasible design is found.
[[nodiscard]] DesignResult design_nsga2(const DesignProblem& problem, const OptimizerOptions& options,
                                        const DesignProgress& progress = {},
                                        const std::vector<std::vector<double>>& seeds = {});

}  // namespace takt
