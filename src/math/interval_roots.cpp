#include "takt/math/interval_roots.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace takt {
namespace {

// Eigen's PolynomialSolver finds every complex root from a companion matrix, ~8 µs at degree 10;
// the design loop needs only the real roots in one interval, so they are isolated here by Bernstein
// subdivision (Descartes' rule of signs on the Bernstein coefficients) and refined by bracketed
// Newton, ~0.5 µs. The tests check this against Eigen's solver.

constexpr int kSize = Polynomial::kMaxDegree + 1;
using Coefficients = std::array<double, kSize>;

// A coefficient this small beside the largest one changes p by less than rounding on the interval.
constexpr double kNegligibleCoefficient = 1e-14;
// A Bernstein coefficient this small beside the largest is zero: its sign is rounding.
constexpr double kZeroCoefficient = 1e-15;
// Below this share of the interval, a cluster of sign changes is one (multiple) root.
constexpr double kMinWidth = 1e-13;
constexpr int kMaxDepth = 64;
constexpr int kMaxRefineIterations = 80;
constexpr double kRefineUlps = 4.0;

struct Binomials {
  std::array<std::array<double, kSize>, kSize> c{};
  Binomials() {
    for (int n = 0; n < kSize; ++n) {
      c[size_t(n)][0] = 1.0;
      for (int k = 1; k <= n; ++k)
        c[size_t(n)][size_t(k)] =
            c[size_t(n - 1)][size_t(k - 1)] + (k < n ? c[size_t(n - 1)][size_t(k)] : 0.0);
    }
  }
};

const Binomials& binomials() {
  static const Binomials table;
  return table;
}

int sign_changes(const double* b, int degree, double zero) {
  int changes = 0;
  int last = 0;
  for (int i = 0; i <= degree; ++i) {
    const int s = b[i] > zero ? 1 : (b[i] < -zero ? -1 : 0);
    if (s != 0) {
      if (last != 0 && s != last) ++changes;
      last = s;
    }
  }
  return changes;
}

class Isolator {
 public:
  Isolator(const Polynomial& p, int degree, double zero, std::vector<double>& roots)
      : p_(p), dp_(p.derivative()), degree_(degree), zero_(zero), roots_(roots) {}

  // b: Bernstein coefficients of p on [a, a + w].
  void isolate(const Coefficients& b, double a, double w, double min_width, int depth) {
    const int changes = sign_changes(b.data(), degree_, zero_);
    if (changes == 0) return;
    if (changes == 1 && refine(a, a + w)) return;
    if (w <= min_width || depth >= kMaxDepth) {
      roots_.push_back(a + 0.5 * w);  // a multiple root, or a cluster below resolution
      return;
    }
    // de Casteljau at the midpoint: the left half's coefficients are the first column, the right's
    // the diagonal.
    Coefficients left, right, work;  // only [0, degree] is used: no need to clear the rest
    std::copy_n(b.begin(), degree_ + 1, work.begin());
    for (int level = 0; level <= degree_; ++level) {
      left[size_t(level)] = work[0];
      right[size_t(degree_ - level)] = work[size_t(degree_ - level)];
      for (int i = 0; i < degree_ - level; ++i)
        work[size_t(i)] = 0.5 * (work[size_t(i)] + work[size_t(i) + 1]);
    }
    // A root right at the split point shows in neither half's sign changes.
    if (std::abs(left[size_t(degree_)]) <= zero_) roots_.push_back(a + 0.5 * w);
    isolate(left, a, 0.5 * w, min_width, depth + 1);
    isolate(right, a + 0.5 * w, 0.5 * w, min_width, depth + 1);
  }

 private:
  // One sign change: the root is bracketed when the ends' values differ in sign. Newton kept in the
  // bracket, bisection when it leaves it.
  bool refine(double lo, double hi) {
    double f_lo = p_(lo);
    const double f_hi = p_(hi);
    if (f_lo == 0.0 || f_hi == 0.0 || (f_lo < 0.0) == (f_hi < 0.0)) return false;
    const double width = hi - lo;
    double x = lo - f_lo * width / (f_hi - f_lo);  // false position: usually closer than the middle
    for (int i = 0; i < kMaxRefineIterations; ++i) {
      const double f = p_(x);
      if (f == 0.0) break;
      if ((f < 0.0) == (f_lo < 0.0)) {
        lo = x;
        f_lo = f;
      } else {
        hi = x;
      }
      // Converged once a step is at rounding level: a few ulps of x (or of the interval near 0).
      const double ulps = kRefineUlps * std::numeric_limits<double>::epsilon() * std::max(std::abs(x), width);
      const double slope = dp_(x);
      const double next = slope != 0.0 ? x - f / slope : lo - 1.0;
      if (next >= lo && next <= hi) {
        const double step = std::abs(next - x);
        x = next;
        if (step <= ulps) break;
      } else {
        x = 0.5 * (lo + hi);  // Newton left the bracket: bisect
        if (hi - lo <= ulps) break;
      }
    }
    roots_.push_back(x);
    return true;
  }

  const Polynomial& p_;
  Polynomial dp_;
  int degree_;
  double zero_;
  std::vector<double>& roots_;
};

}  // namespace

std::vector<double> interval_roots(const Polynomial& p, double lo, double hi) {
  std::vector<double> roots;
  const double w = hi - lo;
  // Power form of q(t) = p(lo + w·t) on t ∈ [0, 1], by Horner on polynomials.
  const auto c = p.coefficients();
  Coefficients q{};
  int degree = 0;
  q[0] = c[size_t(p.degree())];
  for (int k = p.degree() - 1; k >= 0; --k) {
    for (int i = degree + 1; i >= 1; --i) q[size_t(i)] = q[size_t(i)] * lo + q[size_t(i) - 1] * w;
    q[0] = q[0] * lo + c[size_t(k)];
    ++degree;
  }
  double scale = 0.0;
  for (int k = 0; k <= degree; ++k) scale = std::max(scale, std::abs(q[size_t(k)]));
  if (scale == 0.0) return roots;
  while (degree > 0 && std::abs(q[size_t(degree)]) <= kNegligibleCoefficient * scale) --degree;
  if (degree == 0) return roots;

  // Bernstein coefficients on [0, 1]: bᵢ = Σₖ≤ᵢ C(i,k)/C(d,k)·qₖ.
  const auto& binom = binomials().c;
  Coefficients b{};
  double b_scale = 0.0;
  for (int i = 0; i <= degree; ++i) {
    double sum = 0.0;
    for (int k = 0; k <= i; ++k)
      sum += binom[size_t(i)][size_t(k)] / binom[size_t(degree)][size_t(k)] * q[size_t(k)];
    b[size_t(i)] = sum;
    b_scale = std::max(b_scale, std::abs(sum));
  }
  const double zero = kZeroCoefficient * b_scale;
  if (std::abs(b[0]) <= zero) roots.push_back(lo);
  Isolator(p, degree, zero, roots).isolate(b, lo, w, kMinWidth * w, 0);
  if (std::abs(b[size_t(degree)]) <= zero) roots.push_back(hi);
  std::sort(roots.begin(), roots.end());
  // One root reached twice (at a split point and by refinement) is kept once.
  roots.erase(
      std::unique(roots.begin(), roots.end(), [&](double x, double y) { return y - x <= kMinWidth * w; }),
      roots.end());
  return roots;
}

}  // namespace takt
