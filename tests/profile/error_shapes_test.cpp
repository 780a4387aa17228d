#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "profile/interpolation_bound.hpp"

namespace takt::detail {
namespace {

// sup over x ∈ [0, 1] of |α·w⁽ʲ⁾(x) + β·(x·w)⁽ʲ⁾(x)|, w = x⁵(x − 1)⁵/10!, on a dense grid in long double,
// from the power coefficients of x⁵(x − 1)⁵ and x⁶(x − 1)⁵ expanded here.
long double dense_sup(long double alpha, long double beta, int j) {
  constexpr int kDegree = 11;
  constexpr int kPoints = 20000;
  long double c[kDegree + 1] = {};
  long double binomial = 1.0L, factorial10 = 1.0L;
  for (int k = 2; k <= 10; ++k) factorial10 *= k;
  for (int i = 0; i <= 5; ++i) {
    const long double term = binomial * (((5 - i) % 2 == 0) ? 1.0L : -1.0L) / factorial10;
    c[5 + i] += alpha * term;
    c[6 + i] += beta * term;
    binomial = binomial * (5 - i) / (i + 1);
  }
  for (int order = 0; order < j; ++order) {
    for (int i = 0; i < kDegree; ++i) c[i] = c[i + 1] * (i + 1);
    c[kDegree] = 0.0L;
  }
  long double sup = 0.0L;
  for (int k = 0; k <= kPoints; ++k) {
    const long double x = (long double)k / kPoints;
    long double y = 0.0L;
    for (int i = kDegree; i >= 0; --i) y = y * x + c[i];
    sup = std::max(sup, std::fabs(y));
  }
  return sup;
}

// The bound on_piece takes from the corners for the same weights.
double corner_bound(double alpha, double beta, int j) {
  const double a = std::abs(alpha + 0.5 * beta), b = std::abs(beta);
  const ShapeCorners& c = kShapes[size_t(j)];
  return (c.largest(a, b) + a * c.symmetric_allowance + b * c.antisymmetric_allowance) *
         (1.0 + kCornerMargin);
}

// The corners bound the error shapes over the whole piece, whatever the weights' signs and sizes, and
// within the grid's allowance (at most 8 %, in the jerk) of the true supremum.
TEST(ErrorShapes, CornersBoundTheShapesAndStayCloseToTheirSupremum) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> weight(-1.0, 1.0), scale(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    double alpha = weight(rng) * std::pow(10.0, scale(rng)), beta = weight(rng) * std::pow(10.0, scale(rng));
    if (trial == 0) beta = 0.0;           // the symmetric shape alone
    if (trial == 1) alpha = -beta / 2.0;  // the antisymmetric one alone
    for (int j = 0; j < kBoundedOrders; ++j) {
      const long double sup = dense_sup(alpha, beta, j);
      const double bound = corner_bound(alpha, beta, j);
      SCOPED_TRACE("alpha " + std::to_string(alpha) + ", beta " + std::to_string(beta) + ", order " +
                   std::to_string(j));
      EXPECT_GE((long double)bound, sup);
      EXPECT_LE((long double)bound, 1.08L * sup);
    }
  }
}

}  // namespace
}  // namespace takt::detail
