#include "takt/design/population_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace takt {
namespace {

// Two valleys, floors at (−1, 0) and (1, 0), the left one the deeper, split by a ridge at x0 = 0.
SearchProblem two_valleys() {
  return {.objective =
              [](const std::vector<double>& x) {
                const double well = x[0] * x[0] - 1.0;
                return well * well + 10.0 * x[1] * x[1] + 0.1 * x[0];
              },
          .lower = {-2.0, -1.0},
          .upper = {2.0, 1.0}};
}

// Where a valley's floor lies: d/dx0 of (x0² − 1)² + 0.1·x0 vanishes, 4x0(x0² − 1) + 0.1 = 0, by
// Newton from the floor without the tilt.
double floor_of_valley(double x0) {
  for (int i = 0; i < 50; ++i) x0 -= (4 * x0 * (x0 * x0 - 1) + 0.1) / (12 * x0 * x0 - 4);
  return x0;
}

TEST(PolishedEach, TakesEachStartToItsOwnValleysFloorInTheStartsOrder) {
  const SearchProblem problem = two_valleys();
  const std::vector<std::vector<double>> starts = {{1.4, 0.3}, {-0.6, -0.2}};
  const std::vector<SearchResult> one = polished_each(problem, starts, 2000, 1);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_NEAR(one[0].x[0], floor_of_valley(1.0), 1e-5);
  EXPECT_NEAR(one[1].x[0], floor_of_valley(-1.0), 1e-5);
  for (const SearchResult& r : one) {
    EXPECT_NEAR(r.x[1], 0.0, 1e-5);
    EXPECT_NEAR(r.value, problem.objective(r.x), 0.0);
    EXPECT_GT(r.evaluations, 1);
  }
  const std::vector<SearchResult> two = polished_each(problem, starts, 2000, 2);
  for (std::size_t i = 0; i < starts.size(); ++i) EXPECT_EQ(one[i].x, two[i].x);
}

TEST(PopulationSearch, FindsTheDeeperValleyTheSameWhateverTheThreads) {
  const SearchProblem problem = two_valleys();
  // Seeded in the shallower valley: the populations must still cross the ridge.
  const std::vector<std::vector<double>> seeds = {{1.0, 0.0}};
  OptimizerOptions o{.population = 20, .generations = 100, .seed = 3, .threads = 1};
  const SearchResult one = population_search(problem, o, seeds, 2000);
  o.threads = 2;
  const SearchResult two = population_search(problem, o, seeds, 2000);
  EXPECT_NEAR(one.x[0], floor_of_valley(-1.0), 1e-5);
  EXPECT_EQ(one.x, two.x);
  EXPECT_EQ(one.evaluations, two.evaluations);
}

TEST(PopulationBests, GivesEachPopulationsPolishedBestOfWhichTheSearchPicksTheLeast) {
  const SearchProblem problem = two_valleys();
  const std::vector<std::vector<double>> seeds = {{1.0, 0.0}};
  const OptimizerOptions o{.population = 12, .generations = 10, .seed = 5, .threads = 2};
  const std::vector<SearchResult> bests = population_bests(problem, o, seeds, 2000);
  ASSERT_EQ(bests.size(), std::size_t(kSearchPopulations));
  long long evaluations = 0;
  double least = INFINITY;
  for (const SearchResult& b : bests) {
    // Each polished to a valley's floor, whichever valley its population ended in.
    EXPECT_NEAR(std::abs(b.x[0]), std::abs(floor_of_valley(b.x[0] < 0.0 ? -1.0 : 1.0)), 1e-5);
    EXPECT_NEAR(b.value, problem.objective(b.x), 0.0);
    evaluations += b.evaluations;
    least = std::min(least, b.value);
  }
  const SearchResult picked = population_search(problem, o, seeds, 2000);
  EXPECT_EQ(picked.value, least);
  EXPECT_EQ(picked.evaluations, evaluations);
}

}  // namespace
}  // namespace takt
