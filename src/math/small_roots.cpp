#include "takt/math/small_roots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace takt {
namespace {

constexpr int kMaxDegree = 4;
constexpr int kMaxPolishSteps = 100;
// A leading coefficient this small beside the largest one changes p by rounding only on the scales
// the callers use; dropping it keeps the derivative chain well conditioned.
constexpr double kNegligibleLeading = 1e-14;
// |p| at a turning point below this share of the terms' magnitude is a double root.
constexpr double kTouchingShare = 1e-12;
constexpr double kUlps = 4.0 * std::numeric_limits<double>::epsilon();
// |p(x)| below this share of the terms' magnitude is rounding: x is a root as far as p can tell.
constexpr double kNoise = 4.0 * std::numeric_limits<double>::epsilon();

struct Poly {
  std::array<double, kMaxDegree + 1> c{};
  int degree = 0;

  [[nodiscard]] double operator()(double x) const {
    double y = c[size_t(degree)];
    for (int k = degree - 1; k >= 0; --k) y = y * x + c[size_t(k)];
    return y;
  }
  // Σ |c_k|·|x|^k: the size of the terms whose sum is p(x), for rounding-aware zero tests.
  [[nodiscard]] double magnitude(double x) const {
    const double ax = std::abs(x);
    double y = std::abs(c[size_t(degree)]);
    for (int k = degree - 1; k >= 0; --k) y = y * ax + std::abs(c[size_t(k)]);
    return y;
  }
  [[nodiscard]] Poly derivative() const {
    Poly d;
    d.degree = std::max(0, degree - 1);
    for (int k = 1; k <= degree; ++k) d.c[size_t(k - 1)] = k * c[size_t(k)];
    return d;
  }
};

// Terms are compared at the interval's farthest point from 0, where a high power weighs most.
Poly trimmed(const std::array<double, 5>& c, double reach) {
  Poly p;
  p.c = c;
  std::array<double, kMaxDegree + 1> term{};
  double power = 1.0, largest = 0.0;
  for (int k = 0; k <= kMaxDegree; ++k, power *= reach) {
    term[size_t(k)] = std::abs(c[size_t(k)]) * power;
    largest = std::max(largest, term[size_t(k)]);
  }
  p.degree = kMaxDegree;
  while (p.degree > 0 && term[size_t(p.degree)] <= kNegligibleLeading * largest) --p.degree;
  return p;
}

void push(SmallRoots& roots, double x) {
  if (roots.count > 0 && roots.values[size_t(roots.count - 1)] == x) return;
  if (roots.count < int(roots.values.size())) roots.values[size_t(roots.count++)] = x;
}

// The one root of a monotone piece whose ends' values differ in sign: Newton's method while its
// step stays inside the bracket, else the Illinois variant of false position, which keeps the
// bracket and does not stall at a flat end as plain halving or false position would.
double refine(const Poly& p, const Poly& dp, double lo, double hi, double f_lo, double f_hi) {
  double x = lo - f_lo * (hi - lo) / (f_hi - f_lo);
  int kept_side = 0;  // −1: lo was kept last time, +1: hi was
  for (int i = 0; i < kMaxPolishSteps; ++i) {
    const double f = p(x);
    if (std::abs(f) <= kNoise * p.magnitude(x)) return x;  // zero to the rounding of p itself
    if ((f < 0.0) == (f_lo < 0.0)) {
      lo = x;
      f_lo = f;
      if (kept_side == 1) f_hi *= 0.5;
      kept_side = 1;
    } else {
      hi = x;
      f_hi = f;
      if (kept_side == -1) f_lo *= 0.5;
      kept_side = -1;
    }
    const double tolerance = kUlps * std::max(std::abs(x), hi - lo);
    if (hi - lo <= tolerance) return x;
    const double slope = dp(x);
    const double next = slope != 0.0 ? x - f / slope : lo;
    if (next > lo && next < hi) {
      const double step = std::abs(next - x);
      x = next;
      if (step <= tolerance) return x;
    } else {
      x = lo - f_lo * (hi - lo) / (f_hi - f_lo);
      if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    }
  }
  return x;
}

// Roots of p in [lo, hi], given the ascending turning points of p inside it.
SmallRoots roots_between(const Poly& p, const SmallRoots& turning, double lo, double hi) {
  const Poly dp = p.derivative();
  SmallRoots roots;
  double a = lo;
  double fa = p(a);
  if (fa == 0.0) push(roots, a);
  for (int i = 0; i <= turning.count; ++i) {
    const double b = i < turning.count ? turning.values[size_t(i)] : hi;
    const double fb = p(b);
    if (fa != 0.0 && fb != 0.0 && (fa < 0.0) != (fb < 0.0)) {
      push(roots, refine(p, dp, a, b, fa, fb));
    } else if (fb == 0.0 || (i < turning.count && std::abs(fb) <= kTouchingShare * p.magnitude(b))) {
      push(roots, b);
    }
    a = b;
    fa = fb;
  }
  return roots;
}

// The real roots of a quadratic in closed form, the smaller-magnitude one from the product of the
// roots so that it keeps its digits.
SmallRoots quadratic_roots(const Poly& p, double lo, double hi) {
  SmallRoots roots;
  const double a = p.c[2], b = p.c[1], c = p.c[0];
  const double discriminant = b * b - 4 * a * c;
  if (discriminant < 0.0) return roots;
  const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  double x1 = q / a, x2 = q != 0.0 ? c / q : x1;
  if (x1 > x2) std::swap(x1, x2);
  if (x1 >= lo && x1 <= hi) push(roots, x1);
  if (x2 >= lo && x2 <= hi) push(roots, x2);
  return roots;
}

SmallRoots roots_of(const Poly& p, double lo, double hi) {
  SmallRoots roots;
  if (p.degree == 0) return roots;  // a constant: no isolated roots
  if (p.degree == 1) {
    const double x = -p.c[0] / p.c[1];
    if (x >= lo && x <= hi) push(roots, x);
    return roots;
  }
  if (p.degree == 2) return quadratic_roots(p, lo, hi);
  SmallRoots turning;
  for (const double x : roots_of(p.derivative(), lo, hi)) {
    if (x > lo && x < hi) push(turning, x);
  }
  return roots_between(p, turning, lo, hi);
}

}  // namespace

SmallRoots real_roots_in(const std::array<double, 5>& c, double lo, double hi) {
  if (!(lo <= hi)) return {};
  const double reach = std::max(std::abs(lo), std::abs(hi));
  return roots_of(trimmed(c, reach > 0.0 ? reach : 1.0), lo, hi);
}

}  // namespace takt
