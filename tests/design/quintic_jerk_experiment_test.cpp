#include "takt/design/quintic_jerk_experiment.hpp"

#include <gtest/gtest.h>

#include <map>

namespace takt {
namespace {

// The paper's Table 1 (rows 4–6 relabelled, docs/method.md §4), keyed by the coded point: an independent
// computation of the quintic ramp's jerk on the grid u = 0, 0.01, …, 1.
const std::map<std::vector<double>, double> kTable1 = {
    {{1, -1, -1}, 5281.4},  {{1, 1, 1}, 17454.2},  {{0, 0, 0}, 3588.0},    {{1.4, 0, 0}, 9714.3},
    {{0, 0, -1.4}, 4646.3}, {{-1, -1, 1}, 5272.8}, {{0, -1.4, 0}, 4089.1}, {{-1, 1, 1}, 5200.0},
    {{-1, 1, -1}, 4298.4},  {{1, -1, 1}, 4156.7},  {{0, 1.4, 0}, 10922.3}, {{-1, -1, -1}, 3786.4},
    {{0, 0, 1.4}, 2787.4},  {{1, 1, -1}, 23117.3}, {{-1.4, 0, 0}, 6093.8}};
// Table 1 prints one decimal.
constexpr double kPrinted = 0.05 + 1e-9;

TEST(QuinticJerkExperiment, GridResponsesReproduceTable1) {
  const auto runs = quintic_jerk_experiment();
  ASSERT_EQ(runs.size(), 20u);
  for (const auto& run : runs) {
    const auto it = kTable1.find(run.coded);
    ASSERT_NE(it, kTable1.end());
    EXPECT_NEAR(run.grid_peak_jerk, it->second, kPrinted)
        << run.coded[0] << "," << run.coded[1] << "," << run.coded[2];
    // The grid can only miss the peak, never exceed it.
    EXPECT_GE(run.exact_peak_jerk, run.grid_peak_jerk * (1 - 1e-12));
  }
}

TEST(QuinticJerkExperiment, Table5ShapeIsTheBoxCorner) {
  // docs/method.md §4: (0.16, 0.24, 0.44) is z = (−1.4, −1.4, +1.4).
  const std::array<double, 3> corner = {-1.4, -1.4, 1.4};
  const std::array<double, 3> table5 = {0.16, 0.24, 0.44};
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(kPaperQuinticFactors[i].real(corner[i]), table5[i], 1e-12);
}

}  // namespace
}  // namespace takt
