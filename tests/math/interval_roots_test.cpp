#include "takt/math/interval_roots.hpp"

#include <gtest/gtest.h>

#include <random>
#include <unsupported/Eigen/Polynomials>
#include <vector>

namespace takt {
namespace {

constexpr double kRootTolerance = 1e-12;
// A double root is found only to about the square root of rounding.
constexpr double kDoubleRootTolerance = 1e-7;

std::vector<double> roots01(const Polynomial& p) {
  return interval_roots(p, 0.0, 1.0);
}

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

TEST(IntervalRoots, FindsARootAtTheSplitPoint) {
  const auto roots = roots01(from_roots({0.5, 0.25, 3.0}));
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_NEAR(roots[0], 0.25, kRootTolerance);
  EXPECT_NEAR(roots[1], 0.5, kRootTolerance);
}

// Independent check on random polynomials: every real eigenvalue of the companion matrix (Eigen)
// inside the interval where p truly changes sign is found, and every root found is one.
TEST(IntervalRoots, AgreesWithEigensCompanionSolverOnRandomPolynomials) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> coefficient(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const int degree = 1 + trial % 40;
    Eigen::VectorXd c(degree + 1);
    for (int k = 0; k <= degree; ++k) c[k] = coefficient(rng);
    Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(c);
    std::vector<double> coefficients(c.data(), c.data() + degree + 1);
    const auto roots = interval_roots(Polynomial(coefficients), -0.5, 0.5);
    const Polynomial p(coefficients);
    auto changes_sign_at = [&](double x, double h) { return (p(x - h) < 0) != (p(x + h) < 0); };
    for (const double r : roots) EXPECT_TRUE(p(r) == 0.0 || changes_sign_at(r, 1e-9)) << "degree " << degree;
    for (const auto& z : solver.roots()) {
      // At degree 40 the companion matrix also yields spurious near-real eigenvalues.
      if (std::abs(z.imag()) > 1e-9 || std::abs(z.real()) > 0.49 || !changes_sign_at(z.real(), 1e-7))
        continue;
      double nearest = INFINITY;
      for (const double r : roots) nearest = std::min(nearest, std::abs(r - z.real()));
      EXPECT_LT(nearest, 1e-7) << "degree " << degree << " root " << z.real();
    }
  }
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
