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

// w·f where f2 is at most `ceiling`; beyond it, or infeasible, penalised by how far (no ceiling:
// infinity).
SearchProblem penalised_sum(const DesignProblem& problem, ObjectiveWeights w, double ceiling,
                            Repair repair = Repair::kInfeasible) {
  const auto [lo, hi] = problem.bounds();
  return {.objective =
              [&problem, w, ceiling, repair](const std::vector<double>& x) {
                // A feasible candidate needs no repair (it would come back unchanged).
                DesignEvaluation e = problem.evaluate(x);
                if (!e.feasible() && repair == Repair::kInfeasible) e = problem.evaluate(problem.repaired(x));
                const double f2 = e.objectives[1];
                const double over = f2 > ceiling ? (f2 - ceiling) / std::abs(ceiling) : 0.0;
                return e.feasible() && over == 0.0 ? w.of(e.objectives)
                                                   : kSearchPenalty * (1.0 + e.violation + over);
              },
          .lower = lo,
          .upper = hi};
}

constexpr double kNoCeiling = std::numeric_limits<double>::infinity();
constexpr ObjectiveWeights kFirstObjective{1.0, 0.0};

OptimizerOptions single_objective(const OptimizerOptions& options) {
  return {.population = kBestSearchPopulation,
          .generations = kBestSearchLength * options.generations,
          .seed = options.seed,
          .threads = options.threads};
}

// The front's designs best by w, best first, as many as a search population takes.
std::vector<std::vector<double>> best_by(const std::vector<DesignPoint>& front, ObjectiveWeights w) {
  std::vector<const DesignPoint*> order;
  for (const DesignPoint& p : front) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(), [&](const DesignPoint* a, const DesignPoint* b) {
    return w.of(a->objectives) < w.of(b->objectives);
  });
  order.resize(std::min<std::size_t>(order.size(), kBestSearchPopulation));
  std::vector<std::vector<double>> seeds;
  for (const DesignPoint* p : order) seeds.push_back(p->x);
  return seeds;
}

// A search of the problem's designs (each candidate repaired first, so the design found is too).
SearchResult searched(const DesignProblem& problem, const SearchProblem& search,
                      const OptimizerOptions& options, const std::vector<std::vector<double>>& seeds,
                      const SearchProblem* polish = nullptr) {
  SearchResult found =
      population_search(search, single_objective(options), seeds, kPolishEvaluations, polish);
  found.x = problem.repaired(found.x);
  return found;
}

}  // namespace

SearchResult least_weighted_sum(const DesignProblem& problem, const OptimizerOptions& options,
                                const std::vector<DesignPoint>& front, ObjectiveWeights w) {
  return searched(problem, penalised_sum(problem, w, kNoCeiling), options, best_by(front, w));
}

ObjectiveWeights slope_weights(const std::vector<DesignPoint>& front, double slope) {
  return {1.0 / front.front().objectives[0], slope / front.back().objectives[1]};
}

DesignResult joined(const DesignProblem& problem, DesignResult result,
                    const std::vector<std::vector<double>>& found, long long evaluations,
                    std::chrono::steady_clock::time_point started) {
  std::vector<DesignPoint> points = std::move(result.front);
  for (const auto& x : found) points.push_back({x, {}});
  DesignResult out = front_result(problem, std::move(points));
  out.evaluations = result.evaluations + evaluations;
  out.wall_time =
      result.wall_time + std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

SearchProblem first_objective(const DesignProblem& problem, Repair repair) {
  return penalised_sum(problem, kFirstObjective, kNoCeiling, repair);
}

DesignResult with_polished_best(const DesignProblem& problem, const OptimizerOptions& options,
                                DesignResult result, std::vector<std::vector<double>> seeds,
                                const std::vector<std::vector<double>>& starts) {
  const auto started = std::chrono::steady_clock::now();
  const DesignPoint& best = result.front.front();  // the front is sorted by f1
  // The populations explore, their infeasible candidates penalised (a repaired one would cost a
  // whole evaluation, a move-and-settle design's settling included); the polishes repair them and
  // so follow a limit instead of stopping where it cuts across the variables' axes.
  const SearchProblem search = first_objective(problem, Repair::kNone);
  const SearchProblem polish = first_objective(problem);
  seeds.insert(seeds.begin(), best.x);
  seeds.resize(std::min<std::size_t>(seeds.size(), kBestSearchPopulation));
  SearchResult found = searched(problem, search, options, seeds, &polish);
  // The starts, each polished on its own as well: a population's search can leave a valley.
  for (const SearchResult& r : polished_each(polish, starts, kPolishEvaluations, options.threads)) {
    const long long evaluations = found.evaluations + r.evaluations;
    if (r.value < found.value) found = r;
    found.evaluations = evaluations;
  }
  found.x = problem.repaired(found.x);
  if (found.x == best.x) return result;
  return joined(problem, std::move(result), {found.x}, found.evaluations, started);
}

DesignResult with_polished_knee(const DesignProblem& problem, const OptimizerOptions& options,
                                DesignResult nsga2) {
  // The least f1, which NSGA-II leaves short of the front: what the ends' slopes are relative to.
  DesignResult result = with_polished_best(problem, options, std::move(nsga2));
  const auto started = std::chrono::steady_clock::now();
  // The two ends of the knee rule's line, where the front's slope (each objective relative to its
  // least) reaches kEndSlope and 1/kEndSlope: beyond them the front runs along an asymptote, and an
  // end taken there would hang on how far a search pressed into it.
  const SearchResult fast_end =
      least_weighted_sum(problem, options, result.front, slope_weights(result.front, kEndSlope));
  const SearchResult slow_end =
      least_weighted_sum(problem, options, result.front, slope_weights(result.front, 1.0 / kEndSlope));
  const Objectives a = problem.evaluate(fast_end.x).objectives;
  const Objectives b = problem.evaluate(slow_end.x).objectives;
  if (!(b[0] > a[0] && a[1] > b[1])) return result;  // no line: the front is a point
  // The knee rule's point, the farthest below the line from a to b, is the least of the scaled sum
  // (f1 − a1)/(b1 − a1) + (f2 − b2)/(a2 − b2): a search of its own, not a pick among NSGA-II's points.
  const SearchResult line_knee =
      least_weighted_sum(problem, options, result.front, {1.0 / (b[0] - a[0]), 1.0 / (a[1] - b[1])});
  // A point the weighted sum finds is on the front, so the least f1 at its f2 (the ε-constraint
  // problem) starts there: a compass polish settles what the sum's flat floor left.
  const Objectives k = problem.evaluate(line_knee.x).objectives;
  SearchResult knee =
      polished(penalised_sum(problem, kFirstObjective, k[1]), {line_knee.x, k[0], 0}, kPolishEvaluations);
  knee.x = problem.repaired(knee.x);
  for (const SearchResult* end : {&fast_end, &slow_end, &line_knee}) knee.evaluations += end->evaluations;
  DesignResult out =
      joined(problem, std::move(result), {fast_end.x, slow_end.x, knee.x}, knee.evaluations, started);
  const auto at =
      std::find_if(out.front.begin(), out.front.end(), [&](const DesignPoint& p) { return p.x == knee.x; });
  if (at != out.front.end()) out.knee = std::size_t(at - out.front.begin());
  return out;
}

}  // namespace takt
