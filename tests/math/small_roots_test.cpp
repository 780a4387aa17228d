#include "takt/math/small_roots.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <unsupported/Eigen/Polynomials>
#include <vector>

namespace takt {
namespace {

constexpr double kSmallRootTolerance = 1e-12;
// A double root is found only to about the square root of rounding.
constexpr double kTouchingRootTolerance = 1e-7;

// c[0] + c[1]x + … of lead·Π(x − rᵢ).
std::array<double, 5> coefficients_from_roots(const std::vector<double>& roots, double lead = 1.0) {
  std::array<double, 5> c{lead, 0, 0, 0, 0};
  int degree = 0;
  for (const double r : roots) {
    for (int k = degree + 1; k >= 0; --k) c[size_t(k)] = (k > 0 ? c[size_t(k - 1)] : 0.0) - r * c[size_t(k)];
    ++degree;
  }
  return c;
}

TEST(SmallRoots, RecoversTheRootsOfAQuarticInsideTheInterval) {
  const SmallRoots roots = real_roots_in(coefficients_from_roots({-0.7, 0.1, 0.5, 1.3}, 3.0), 0.0, 1.0);
  ASSERT_EQ(roots.count, 2);
  EXPECT_NEAR(roots.values[0], 0.1, kSmallRootTolerance);
  EXPECT_NEAR(roots.values[1], 0.5, kSmallRootTolerance);
}

TEST(SmallRoots, FindsADoubleRootOnce) {
  const SmallRoots roots = real_roots_in(coefficients_from_roots({0.3, 0.3, 2.0}), 0.0, 1.0);
  ASSERT_EQ(roots.count, 1);
  EXPECT_NEAR(roots.values[0], 0.3, kTouchingRootTolerance);
}

TEST(SmallRoots, HandlesLowerDegreesAndConstants) {
  EXPECT_EQ(real_roots_in({1.0, 0, 0, 0, 0}, -5, 5).count, 0);
  const SmallRoots linear = real_roots_in({-2.0, 4.0, 0, 0, 0}, -5, 5);
  ASSERT_EQ(linear.count, 1);
  EXPECT_DOUBLE_EQ(linear.values[0], 0.5);
  const SmallRoots quadratic =
      real_roots_in(coefficients_from_roots({-1e-9, 3.0}), -1, 4);  // cancellation-prone pair
  ASSERT_EQ(quadratic.count, 2);
  EXPECT_NEAR(quadratic.values[0], -1e-9, 1e-22);
  EXPECT_NEAR(quadratic.values[1], 3.0, kSmallRootTolerance);
}

TEST(SmallRoots, AnEmptyIntervalHasNoRoots) {
  EXPECT_EQ(real_roots_in(coefficients_from_roots({0.5}), 1.0, 0.0).count, 0);
}

// Against Eigen's companion-matrix solver on random quartics: the same real roots in the interval.
TEST(SmallRoots, AgreesWithEigensSolverOnRandomQuartics) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coefficient(-10.0, 10.0);
  constexpr double kImaginaryShare = 1e-9;
  constexpr double kMargin = 1e-6;  // roots this near an end may fall either side of it
  for (int trial = 0; trial < 2000; ++trial) {
    std::array<double, 5> c{};
    for (double& x : c) x = coefficient(random);
    Eigen::PolynomialSolver<double, 4> solver(Eigen::Matrix<double, 5, 1>(c.data()));
    std::vector<double> expected;
    for (const auto& z : solver.roots()) {
      if (std::abs(z.imag()) <= kImaginaryShare * std::max(1.0, std::abs(z))) expected.push_back(z.real());
    }
    const double lo = -1.5, hi = 2.5;
    std::sort(expected.begin(), expected.end());
    const bool near_end = std::any_of(expected.begin(), expected.end(), [&](double x) {
      return std::abs(x - lo) < kMargin || std::abs(x - hi) < kMargin;
    });
    if (near_end) continue;
    std::erase_if(expected, [&](double x) { return x < lo || x > hi; });
    const SmallRoots found = real_roots_in(c, lo, hi);
    ASSERT_EQ(found.count, int(expected.size())) << "trial " << trial;
    for (int i = 0; i < found.count; ++i) EXPECT_NEAR(found.values[size_t(i)], expected[size_t(i)], 1e-9);
  }
}

}  // namespace
}  // namespace takt
