#include "takt/design/front_polish.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/tolerances.hpp"
#include "takt/design/bezier_design.hpp"
#include "takt/metrics/profile_metrics.hpp"

namespace takt {
namespace {

using test::kRoundoff;

const DesignLimits kLinearMove{680.0, 800.0, 0.42, 1709.14, 1709.14};
const OptimizerOptions kSmall{.population = 100, .generations = 100, .seed = 2, .threads = 2};
// The grid search that checks the knee: this many values of each of the cubic design's three
// variables over the box, then zoomed kZooms times around its best, each time to kZoomCells of the
// previous spacing on either side.
constexpr int kGridPoints = 40;
constexpr int kZooms = 4;
constexpr double kZoomCells = 2.0;

// The least travel time among feasible cubic designs whose peak jerk is at most `ceiling`, by a
// zooming grid: a search-free second method the knee's search must meet.
double grid_least_travel_time(const BezierDesignProblem& problem, double ceiling) {
  auto [lo, hi] = problem.bounds();
  const auto [box_lo, box_hi] = problem.bounds();
  double least = INFINITY;
  std::vector<double> x(3), best;
  for (int zoom = 0; zoom <= kZooms; ++zoom) {
    for (int i = 0; i < kGridPoints; ++i) {
      for (int j = 0; j < kGridPoints; ++j) {
        for (int k = 0; k < kGridPoints; ++k) {
          const int index[3] = {i, j, k};
          for (std::size_t d = 0; d < 3; ++d) x[d] = lo[d] + (hi[d] - lo[d]) * index[d] / (kGridPoints - 1);
          const DesignEvaluation e = problem.evaluate(x);
          if (e.feasible() && e.objectives[1] <= ceiling && e.objectives[0] < least) {
            least = e.objectives[0];
            best = x;
          }
        }
      }
    }
    if (best.empty()) return least;
    for (std::size_t d = 0; d < 3; ++d) {
      const double half = kZoomCells * (hi[d] - lo[d]) / (kGridPoints - 1);
      lo[d] = std::max(box_lo[d], best[d] - half);
      hi[d] = std::min(box_hi[d], best[d] + half);
    }
  }
  return least;
}

TEST(PolishedKnee, IsTheLeastTravelTimeAtItsPeakJerkAndJoinsTheFront) {
  const BezierDesignProblem problem(kLinearMove, default_ramp_bounds(3), std::nullopt);
  ASSERT_EQ(problem.dimension(), 3u);
  const DesignResult nsga2 = design_nsga2(problem, kSmall);
  const DesignResult r = with_polished_knee(problem, kSmall, nsga2);
  const DesignPoint& knee = r.front[r.knee];
  // Re-measured from its profile: within the limit, and no slower than the zooming grid's best at
  // its own peak jerk.
  const ProfileMetrics m = compute_metrics(Profile(problem.profile(knee.x)));
  EXPECT_LE(m.peak_acceleration, kLinearMove.acceleration * (1 + kRoundoff));
  const double grid = grid_least_travel_time(problem, m.peak_jerk * (1 + kRoundoff));
  EXPECT_LE(m.travel_time, grid * (1 + kRoundoff));
  // NSGA-II's own designs within that jerk are slower than the grid's best: the check has teeth.
  double nsga2_least = INFINITY;
  for (const DesignPoint& p : nsga2.front) {
    if (p.objectives[1] <= m.peak_jerk) nsga2_least = std::min(nsga2_least, p.objectives[0]);
  }
  EXPECT_GT(nsga2_least, grid * (1 + kRoundoff)) << "NSGA-II is already as fast as the grid: no check";
  // The front stays strict, and nothing on it dominates the knee.
  for (std::size_t i = 1; i < r.front.size(); ++i) {
    EXPECT_LT(r.front[i - 1].objectives[0], r.front[i].objectives[0]);
    EXPECT_GT(r.front[i - 1].objectives[1], r.front[i].objectives[1]);
  }
  EXPECT_GT(r.evaluations, nsga2.evaluations);
}

TEST(PolishedKnee, GivesTheSameKneeWhateverTheSeed) {
  // The ends of the knee rule's line and the knee itself each searched, seeds 1–3 agree on the
  // knee's travel time within 0.5 % (NSGA-II of 100 × 100).
  const BezierDesignProblem problem(kLinearMove, default_ramp_bounds(3), std::nullopt);
  std::vector<double> travel;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    OptimizerOptions o = kSmall;
    o.seed = seed;
    const DesignResult r = with_polished_knee(problem, o, design_nsga2(problem, o));
    travel.push_back(r.front[r.knee].objectives[0]);
  }
  const auto [least, most] = std::minmax_element(travel.begin(), travel.end());
  EXPECT_LT(*most / *least - 1.0, 0.005) << travel[0] << ", " << travel[1] << ", " << travel[2];
}

}  // namespace
}  // namespace takt
