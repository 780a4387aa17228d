#include "takt/math/interval_roots.hpp"

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/Polynomials>

namespace takt {
namespace {

// A coefficient this small beside the largest one changes p by less than rounding on [0, 1].
constexpr double kNegligibleCoefficient = 1e-14;
// Eigenvalues whose imaginary part is below this are near-real: a double root split by rounding.
constexpr double kNearRealImaginary = 1e-5;
// How far outside [lo, hi] (relative to its width) a root may fall and still be taken as an end root.
constexpr double kEndSlack = 1e-7;
constexpr int kPolishIterations = 6;

double polish(const Polynomial& p, const Polynomial& dp, double x, double lo, double hi) {
  for (int i = 0; i < kPolishIterations; ++i) {
    const double slope = dp(x);
    if (slope == 0.0) break;
    const double next = std::clamp(x - p(x) / slope, lo, hi);
    if (next == x) break;
    x = next;
  }
  return x;
}

}  // namespace

std::vector<double> interval_roots(const Polynomial& p, double lo, double hi) {
  const auto c = p.coefficients();
  double scale = 0.0;
  for (const double ck : c) scale = std::max(scale, std::abs(ck));
  std::vector<double> roots;
  if (scale == 0.0) return roots;
  int degree = p.degree();
  while (degree > 0 && std::abs(c[degree]) <= kNegligibleCoefficient * scale) --degree;
  if (degree == 0) return roots;

  const Polynomial dp = p.derivative();
  if (degree == 1) {
    roots.push_back(-c[0] / c[1]);
  } else {
    Eigen::VectorXd coefficients(degree + 1);
    for (int k = 0; k <= degree; ++k) coefficients[k] = c[k] / scale;
    Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(coefficients);
    for (const auto& z : solver.roots()) {
      if (std::abs(z.imag()) <= kNearRealImaginary) roots.push_back(z.real());
    }
  }
  const double slack = kEndSlack * (hi - lo);
  std::erase_if(roots, [&](double x) { return !(x >= lo - slack && x <= hi + slack); });
  for (double& x : roots) x = polish(p, dp, std::clamp(x, lo, hi), lo, hi);
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  return roots;
}

}  // namespace takt
