#pragma once

// The degree-9 Hermite piece of a compiled ramp: its sizes, the inverse of its end conditions and
// bounds on its basis, all at compile time (docs/method.md §16). Internal to the profile module.

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>

#include "takt/profile/compiled_ramp.hpp"

namespace takt::detail {

inline constexpr int kD = CompiledRamp::kPieceDegree;
// Derivatives 0 … 4 are matched at each end of a piece.
inline constexpr int kEnds = (kD + 1) / 2;
inline constexpr int kBoundedOrders = 4;  // position, velocity, acceleration, jerk
inline constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
// Rounding allowances are this many unit roundoffs per operation in the longest chain involved:
// generous against the worst case of the standard bounds, negligible against the tolerances.
inline constexpr double kRoundingPerOperation = 8.0;
// Two doubles side by side (SSE2 on x86-64, NEON on AArch64).
using Lanes = double __attribute__((vector_size(16)));

inline double rounding(double operations) {
  return kRoundingPerOperation * kEpsilon * operations;
}

using Residuals = std::array<double, kEnds>;
using Matrix = std::array<Residuals, kEnds>;

// The end conditions of a piece fix c₀ … c₄ from its start; c₅ … c₉ then solve
// Σᵢ M[k][i]·c₅₊ᵢ = rₖ with M[k][i] = dᵏ/dxᵏ x⁵⁺ⁱ at x = 1. Its inverse, by Gauss–Jordan at compile time.
constexpr Matrix hermite_inverse() {
  Matrix m{}, inv{};
  for (int k = 0; k < kEnds; ++k) {
    for (int i = 0; i < kEnds; ++i) {
      double falling = 1.0;
      for (int f = 0; f < k; ++f) falling *= double(kEnds + i - f);
      m[size_t(k)][size_t(i)] = falling;
    }
    inv[size_t(k)][size_t(k)] = 1.0;
  }
  for (size_t col = 0; col < size_t(kEnds); ++col) {
    const double pivot = m[col][col];
    for (size_t j = 0; j < size_t(kEnds); ++j) {
      m[col][j] /= pivot;
      inv[col][j] /= pivot;
    }
    for (size_t row = 0; row < size_t(kEnds); ++row) {
      if (row == col) continue;
      const double f = m[row][col];
      for (size_t j = 0; j < size_t(kEnds); ++j) {
        m[row][j] -= f * m[col][j];
        inv[row][j] -= f * inv[col][j];
      }
    }
  }
  return inv;
}
inline constexpr Matrix kHermiteInverse = hermite_inverse();

// The Hermite basis, bounded: kBasisBounds[e][k][j] ≥ sup over [0, 1] of the j-th derivative of
// the degree-9 polynomial whose k-th derivative is 1 at end e (0: x = 0, 1: x = 1) and whose other
// nine end derivatives vanish. A piece whose end data are off by δ in x-units is off by
// Σ δ·(these)/h^j in the j-th time derivative (docs/method.md §16).
using BasisBounds = std::array<std::array<std::array<double, kBoundedOrders>, kEnds>, 2>;

constexpr double factorial(int k) {
  return k <= 1 ? 1.0 : double(k) * factorial(k - 1);
}
constexpr double binomial(int n, int k) {
  return factorial(n) / (factorial(k) * factorial(n - k));
}
constexpr double magnitude_of(double x) {
  return x < 0.0 ? -x : x;
}

// The power-basis coefficients of the `order`-th derivative of Σ cᵢxⁱ.
template <size_t N>
constexpr std::array<double, N> power_derivative(const std::array<double, N>& c, int order) {
  std::array<double, N> d{};
  for (int i = 0; i + order < int(N); ++i)
    d[size_t(i)] = c[size_t(i + order)] * factorial(i + order) / factorial(i);
  return d;
}

// Largest Bernstein coefficient magnitude of Σ dᵢxⁱ written in degree n (≥ its degree): a bound on
// it over [0, 1], the tighter the higher n.
template <size_t N>
constexpr double power_form_bound(const std::array<double, N>& d, int n) {
  double bound = 0.0;
  for (int i = 0; i <= n; ++i) {
    double b = 0.0;
    for (int m = 0; m <= std::min(i, int(N) - 1); ++m) b += binomial(i, m) / binomial(n, m) * d[size_t(m)];
    bound = std::max(bound, magnitude_of(b));
  }
  return bound;
}

constexpr BasisBounds hermite_basis_bounds() {
  BasisBounds out{};
  for (size_t end = 0; end < 2; ++end) {
    for (int k = 0; k < kEnds; ++k) {
      std::array<double, kD + 1> c{};
      Residuals r{};
      if (end == 0) {
        c[size_t(k)] = 1.0 / factorial(k);
        for (int i = 0; i <= k; ++i) r[size_t(i)] = -1.0 / factorial(k - i);
      } else {
        r[size_t(k)] = 1.0;
      }
      for (size_t i = 0; i < size_t(kEnds); ++i) {
        for (size_t m = 0; m < size_t(kEnds); ++m) c[size_t(kEnds) + i] += kHermiteInverse[i][m] * r[m];
      }
      for (int j = 0; j < kBoundedOrders; ++j)
        out[end][size_t(k)][size_t(j)] = power_form_bound(power_derivative(c, j), kD - j);
    }
  }
  return out;
}
inline constexpr BasisBounds kBasisBounds = hermite_basis_bounds();

// kFalling[k][i] = i!/(i − k)!, the factor of cᵢ in the k-th derivative of Σ cᵢxⁱ at x = 1 (0 for i < k).
constexpr std::array<std::array<double, kD + 1>, kEnds> falling_factorials() {
  std::array<std::array<double, kD + 1>, kEnds> out{};
  for (int k = 0; k < kEnds; ++k) {
    for (int i = k; i <= kD; ++i) out[size_t(k)][size_t(i)] = factorial(i) / factorial(i - k);
  }
  return out;
}
inline constexpr auto kFalling = falling_factorials();

}  // namespace takt::detail
