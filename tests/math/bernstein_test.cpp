#include "takt/math/bernstein.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "takt/math/integer_power.hpp"
#include "takt/math/polynomial.hpp"

namespace takt {
namespace {

constexpr double kTight = 1e-13;

// The same function in the power basis about w = ½ (an independent expansion), evaluated at w.
struct PowerForm {
  Polynomial p;
  double operator()(double w) const { return p(w - 0.5); }
  [[nodiscard]] PowerForm derivative() const { return {p.derivative()}; }
};
PowerForm power_form(const BernsteinPolynomial& b) {
  const auto c = b.coefficients();
  return {Polynomial::from_bernstein(std::vector<double>(c.begin(), c.end()), 0.5)};
}

BernsteinPolynomial random_polynomial(std::mt19937_64& rng, int degree) {
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0);
  std::vector<double> c(size_t(degree) + 1);
  for (double& x : c) x = coefficient(rng);
  return BernsteinPolynomial(c);
}

TEST(BernsteinPolynomial, EvaluatesAsItsPowerForm) {
  std::mt19937_64 rng(3);
  const BernsteinPolynomial b = random_polynomial(rng, 9);
  const PowerForm p = power_form(b);
  for (double w = 0.0; w <= 1.0; w += 0.0625) EXPECT_NEAR(b(w), p(w), kTight);
}

TEST(BernsteinPolynomial, RestrictionIsTheSameFunctionOnTheSubinterval) {
  std::mt19937_64 rng(4);
  const BernsteinPolynomial b = random_polynomial(rng, 11);
  for (const auto& [lo, hi] :
       std::array<std::array<double, 2>, 4>{{{0.0, 0.5}, {0.3, 1.0}, {0.21, 0.37}, {0.0, 1.0}}}) {
    const BernsteinPolynomial r = b.restricted(lo, hi);
    for (double w = 0.0; w <= 1.0; w += 0.125)
      EXPECT_NEAR(r(w), b(lo + (hi - lo) * w), kTight) << lo << " " << hi;
  }
}

TEST(BernsteinPolynomial, ProductDerivativeAndElevationAgreeWithThePowerBasis) {
  std::mt19937_64 rng(5);
  const BernsteinPolynomial a = random_polynomial(rng, 7), b = random_polynomial(rng, 4);
  const PowerForm pa = power_form(a), pb = power_form(b);
  const BernsteinPolynomial product = a * b, difference = a - b, raised = b.elevated(13);
  const PowerForm slope = pa.derivative();
  EXPECT_EQ(product.degree(), 11);
  EXPECT_EQ(raised.degree(), 13);
  for (double w = 0.0; w <= 1.0; w += 0.0625) {
    EXPECT_NEAR(product(w), pa(w) * pb(w), kTight);
    EXPECT_NEAR(difference(w), pa(w) - pb(w), kTight);
    EXPECT_NEAR(raised(w), pb(w), kTight);
    EXPECT_NEAR(a.derivative()(w), slope(w), 1e-12);
    EXPECT_NEAR((a + 0.25)(w), pa(w) + 0.25, kTight);
    EXPECT_NEAR((3.0 * a)(w), 3.0 * pa(w), kTight);
  }
}

TEST(BernsteinPolynomial, CoefficientsBoundTheFunction) {
  std::mt19937_64 rng(6);
  for (int trial = 0; trial < 20; ++trial) {
    const BernsteinPolynomial b = random_polynomial(rng, 1 + trial % 12);
    for (double w = 0.0; w <= 1.0; w += 1.0 / 256.0) {
      EXPECT_LE(std::abs(b(w)), b.max_abs_coefficient() + kTight);
      EXPECT_GE(b(w), b.min_coefficient() - kTight);
    }
  }
  // And the bound is attained where the coefficients are all equal.
  EXPECT_EQ(BernsteinPolynomial(std::vector<double>(6, -1.5)).max_abs_coefficient(), 1.5);
}

TEST(BernsteinPolynomial, RefusesDegreesBeyondItsCapacity) {
  const BernsteinPolynomial a(std::vector<double>(101, 1.0));
  EXPECT_THROW((void)(a * a), std::length_error);
}

}  // namespace
// The fast evaluations against de Casteljau's algorithm on the polynomial and its derivatives (an
// independent, quadratic-cost evaluation), at degrees up to those of the compiled ramps' N₁₁, on both
// sides of ½.
TEST(BernsteinPolynomial, HornerAndJetEvaluationsAgreeWithDeCasteljau) {
  std::mt19937_64 rng(7);
  for (const int degree : {2, 3, 5, 12, 28, 44, 144}) {
    const BernsteinPolynomial b = random_polynomial(rng, degree);
    const BernsteinPolynomial slope_polynomial = b.derivative(),
                              curvature_polynomial = slope_polynomial.derivative();
    auto p = [&](double w) { return b(w); };
    auto slope = [&](double w) { return slope_polynomial(w); };
    auto curvature = [&](double w) { return curvature_polynomial(w); };
    const BernsteinJet jet(b, 3);
    const double scale = b.max_abs_coefficient();
    for (double w = 0.0; w <= 1.0; w += 1.0 / 64.0) {
      const BernsteinJet::Values v = jet.at(w);
      SCOPED_TRACE("degree " + std::to_string(degree) + ", w " + std::to_string(w));
      EXPECT_NEAR(b.value_by_horner(w), p(w), 1e-12 * scale);
      EXPECT_NEAR(v[0], p(w), 1e-12 * scale);
      EXPECT_NEAR(jet.value(w), p(w), 1e-12 * scale);
      EXPECT_NEAR(v[1], slope(w), 1e-11 * scale * degree);
      EXPECT_NEAR(v[2], curvature(w), 1e-10 * scale * degree * degree);
      EXPECT_EQ(v[3], 0.0);  // not prepared
    }
  }
}

// A jet's derivative bounds against the largest coefficient of the polynomial differentiated order
// by order (one past the prepared orders too), and against the derivative's value at sampled points.
TEST(BernsteinJet, DerivativeBoundsAreTheDerivativesLargestCoefficients) {
  std::mt19937_64 rng(11);
  for (const int degree : {3, 12, 34}) {
    const BernsteinPolynomial b = random_polynomial(rng, degree);
    constexpr int kOrders = 4;
    const BernsteinJet jet(b, kOrders);
    BernsteinPolynomial derivative = b;
    for (int k = 0; k <= kOrders; ++k, derivative = derivative.derivative()) {
      const double largest = derivative.max_abs_coefficient();
      SCOPED_TRACE("degree " + std::to_string(degree) + ", order " + std::to_string(k));
      EXPECT_NEAR(jet.derivative_bound(k), largest, 1e-12 * largest);
      for (double w = 0.0; w <= 1.0; w += 1.0 / 64.0)
        EXPECT_LE(std::abs(derivative(w)), jet.derivative_bound(k) * (1.0 + 1e-12));
    }
  }
}

TEST(IntegerPower, IsTheRepeatedProduct) {
  for (const double x : {0.0, 0.37, 1.0, 1.9, -2.5}) {
    double product = 1.0;
    for (int n = 0; n <= 40; ++n) {
      EXPECT_NEAR(integer_power(x, n), product, 1e-14 * std::abs(product)) << x << "^" << n;
      product *= x;
    }
  }
}

}  // namespace takt
