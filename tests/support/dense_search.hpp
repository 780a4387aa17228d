#pragma once
// An independent way to find the largest value of a function over an interval: a dense scan, then
// golden-section refinement around every sampled local maximum. Used to check the exact searches.
#include <algorithm>
#include <cmath>
#include <vector>

namespace takt::test {

struct DenseMax {
  double value = -INFINITY;
  double at = 0.0;
};

template <class F>
DenseMax golden_max(F&& f, double lo, double hi) {
  constexpr double kInvPhi = 0.6180339887498949;
  constexpr int kSteps = 120;  // (0.618)^120 of the bracket: far below rounding
  double a = lo, b = hi;
  double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < kSteps && b - a > 0.0; ++i) {
    if (f1 < f2) {
      a = x1, x1 = x2, f1 = f2, x2 = a + kInvPhi * (b - a), f2 = f(x2);
    } else {
      b = x2, x2 = x1, f2 = f1, x1 = b - kInvPhi * (b - a), f1 = f(x1);
    }
  }
  return f1 > f2 ? DenseMax{f1, x1} : DenseMax{f2, x2};
}

/// max f over [lo, hi] from `points` samples, each sampled local maximum refined in its bracket.
template <class F>
DenseMax dense_max(F&& f, double lo, double hi, int points) {
  std::vector<double> v(std::size_t(points) + 1);
  for (int i = 0; i <= points; ++i) v[std::size_t(i)] = f(lo + (hi - lo) * i / points);
  DenseMax best;
  for (int i = 0; i <= points; ++i) {
    const double t = lo + (hi - lo) * i / points;
    if (v[std::size_t(i)] > best.value) best = {v[std::size_t(i)], t};
    const bool peak = i > 0 && i < points && v[std::size_t(i)] >= v[std::size_t(i - 1)] &&
                      v[std::size_t(i)] >= v[std::size_t(i + 1)];
    if (!peak) continue;
    const DenseMax refined =
        golden_max(f, lo + (hi - lo) * (i - 1) / points, lo + (hi - lo) * (i + 1) / points);
    if (refined.value > best.value) best = refined;
  }
  return best;
}

}  // namespace takt::test
