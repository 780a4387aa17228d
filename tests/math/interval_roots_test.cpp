#include "takt/math/interval_roots.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace takt {
namespace {

constexpr double kRootTolerance = 1e-12;
// A double root is found only to about the square root of rounding.
constexpr double kDoubleRootTolerance = 1e-7;

std::vector<double> roots01(const Polynomial& p) { return interval_roots(p, 0.0, 1.0); }

Polynomial from_roots(const std::vector<double>& roots, double lead = 1.0) {
  std::vector<double> c = {lead};
  Polynomial p(c);
  for (const double r : roots) {
    const std::vector<double> factor = {-r, 1.0};
    p = p * Polynomial(factor);
  }
  return p;
}

TEST(IntervalRoots, RecoversRootsInsideAndIgnoresRootsOutside) {
  const Polynomial p = from_roots({-0.2, 0.1, 0.5, 0.9, 1.3}, 3.0);
  const auto roots = roots01(p);
  ASSERT_EQ(roots.size(), 3u);
  EXPECT_NEAR(roots[0], 0.1, kRootTolerance);
  EXPECT_NEAR(roots[1], 0.5, kRootTolerance);
  EXPECT_NEAR(roots[2], 0.9, kRootTolerance);
}

TEST(IntervalRoots, FindsRootsAtTheEnds) {
  const auto roots = roots01(from_roots({0.0, 1.0, 0.25}));
  ASSERT_EQ(roots.size(), 3u);
  EXPECT_NEAR(roots[0], 0.0, kRootTolerance);
  EXPECT_NEAR(roots[1], 0.25, kRootTolerance);
  EXPECT_NEAR(roots[2], 1.0, kRootTolerance);
}

TEST(IntervalRoots, KeepsADoubleRootAsACandidate) {
  const auto roots = roots01(from_roots({0.3, 0.3, 2.0}));
  ASSERT_FALSE(roots.empty());
  for (const double r : roots) EXPECT_NEAR(r, 0.3, kDoubleRootTolerance);
}

TEST(IntervalRoots, IgnoresNegligibleLeadingCoefficients) {
  std::vector<double> c = {-0.5, 1.0, 0.0, 1e-18};
  const auto roots = roots01(Polynomial(c));
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_NEAR(roots[0], 0.5, kRootTolerance);
}

TEST(IntervalRoots, ZeroAndConstantPolynomialsHaveNoRoots) {
  std::vector<double> zero = {0.0, 0.0, 0.0};
  std::vector<double> constant = {2.0};
  EXPECT_TRUE(roots01(Polynomial(zero)).empty());
  EXPECT_TRUE(roots01(Polynomial(constant)).empty());
}

TEST(IntervalRoots, HighDegreeWithManyRoots) {
  std::vector<double> expected;
  for (int k = 0; k < 12; ++k) expected.push_back(0.04 + 0.08 * k);
  const auto roots = roots01(from_roots(expected));
  ASSERT_EQ(roots.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(roots[i], expected[i], 1e-9);
}

TEST(IntervalRoots, WorksOnAnyInterval) {
  const auto roots = interval_roots(from_roots({-0.45, -0.1, 0.3, 0.6}), -0.5, 0.5);
  ASSERT_EQ(roots.size(), 3u);
  EXPECT_NEAR(roots[0], -0.45, kRootTolerance);
  EXPECT_NEAR(roots[1], -0.1, kRootTolerance);
  EXPECT_NEAR(roots[2], 0.3, kRootTolerance);
}

}  // namespace
}  // namespace takt
