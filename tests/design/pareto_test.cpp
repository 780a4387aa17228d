#include "takt/design/pareto.hpp"

#include <gtest/gtest.h>

namespace takt {
namespace {

TEST(Pareto, StrictFrontDropsDominatedWeaklyDominatedAndDuplicates) {
  const std::vector<Objectives> points = {{3, 1},   {1, 3},   {2, 2}, {2, 2},
                                          {2, 2.5}, {1.5, 3}, {4, 1}, {2.5, 2.5}};
  const auto front = strict_pareto_front(points);
  ASSERT_EQ(front.size(), 3u);
  EXPECT_EQ(points[front[0]], (Objectives{1, 3}));
  EXPECT_EQ(points[front[1]], (Objectives{2, 2}));
  EXPECT_EQ(points[front[2]], (Objectives{3, 1}));
}

TEST(Pareto, KneeIsTheCornerOfAnLShapedFront) {
  // Steep, then flat: the corner at (2, 2) is farthest from the line through (1, 10) and (10, 1).
  const std::vector<Objectives> front = {{1, 10}, {1.5, 5}, {2, 2}, {5, 1.5}, {10, 1}};
  EXPECT_EQ(knee_index(front), 2u);
  // Independent of units: scaling one objective by 1000 keeps the knee.
  std::vector<Objectives> scaled = front;
  for (auto& p : scaled) p[1] *= 1000.0;
  EXPECT_EQ(knee_index(scaled), 2u);
}

TEST(Pareto, HypervolumeOfAStaircase) {
  // Rectangles from each point to the reference (4, 4): 3·1 + 2·1 + 1·1 = 6.
  EXPECT_DOUBLE_EQ(hypervolume({{1, 3}, {2, 2}, {3, 1}}, {4, 4}), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({{5, 5}}, {4, 4}), 0.0);  // beyond the reference: nothing
}

}  // namespace
}  // namespace takt
