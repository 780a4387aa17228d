#include "takt/math/polynomial.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "support/bezier_reference.hpp"
#include "support/tolerances.hpp"

namespace takt {
namespace {

using test::kRoundoff;

TEST(Polynomial, BernsteinFormAgreesWithDeCasteljau) {
  const std::vector<double> control = {0.3, -1.2, 2.5, 0.0, 4.0, -0.7, 1.1};
  const Polynomial p = Polynomial::from_bernstein(control);
  EXPECT_EQ(p.degree(), 6);
  for (double u = 0.0; u <= 1.0; u += 0.0625) {
    EXPECT_NEAR(p(u), test::de_casteljau(control, u), kRoundoff * 10) << "u = " << u;
  }
}

TEST(Polynomial, CenteredBernsteinFormAgreesWithDeCasteljau) {
  const std::vector<double> control = {0.0, 0.1, 0.7, 0.2, 0.9, 1.0, 0.4, 0.3, 1.2, 0.8};
  const Polynomial p = Polynomial::from_bernstein(control, 0.5);
  for (double u = 0.0; u <= 1.0; u += 0.0625) {
    EXPECT_NEAR(p(u - 0.5), test::de_casteljau(control, u), kRoundoff) << "u = " << u;
  }
}

TEST(Polynomial, DerivativeAndIntegralOfKnownCubic) {
  const std::vector<double> c = {1.0, -2.0, 0.0, 4.0};  // 1 − 2x + 4x³
  const Polynomial p(c);
  EXPECT_DOUBLE_EQ(p.derivative()(0.5), -2.0 + 12.0 * 0.25);
  EXPECT_DOUBLE_EQ(p.integral()(2.0), 2.0 - 4.0 + 16.0);  // x − x² + x⁴
  EXPECT_DOUBLE_EQ(p.integral()(0.0), 0.0);
}

TEST(Polynomial, ProductEvaluatesToProductOfValues) {
  const std::vector<double> a = {1.0, 2.0, -1.0};
  const std::vector<double> b = {0.5, 0.0, 0.0, 3.0};
  const Polynomial pa(a), pb(b);
  const Polynomial prod = pa * pb;
  EXPECT_EQ(prod.degree(), 5);
  for (double x : {-1.0, 0.0, 0.3, 2.0}) EXPECT_NEAR(prod(x), pa(x) * pb(x), kRoundoff * 100);
  EXPECT_NEAR((pa - pb)(0.7), pa(0.7) - pb(0.7), kRoundoff);
}

}  // namespace
}  // namespace takt
