#pragma once

// The hot path of Bezier ramp evaluation, specialised on the degree so that every polynomial has a
// compile-time length: solving t(u) = τ and evaluating the state at u. Internal to BezierRamp.

#include <cmath>
#include <type_traits>
#include <utility>

#include "takt/profile/state.hpp"

namespace takt::detail {

/// The inverse-table cell of the last in-order evaluation on a ramp: the next one most often falls
/// in the same cell, which then needs no search.
struct RampCursor {
  int cell = -1;            ///< -1: none yet
  double cell_start = 0.0;  ///< [s]
  double cell_end = -1.0;   ///< [s]
};

/// Where each polynomial of a degree-N ramp sits in its flat coefficient block (power basis in
/// s = u − ½, lowest power first): t, t′, t″, v, v′, v″t′ − v′t″ (the jerk numerator), its
/// derivative, and the position.
template <int N>
struct RampLayout {
  static constexpr int kT = 0;
  static constexpr int kDt = kT + N + 1;
  static constexpr int kDdt = kDt + N;
  static constexpr int kV = kDdt + N - 1;
  static constexpr int kDv = kV + N + 1;
  static constexpr int kJerkNum = kDv + N;
  static constexpr int kJerkNum1 = kJerkNum + 2 * N - 2;
  static constexpr int kPosition = kJerkNum1 + 2 * N - 3;
  static constexpr int kSize = kPosition + 2 * N + 1;
};

/// a·b + c, fused where the target has FMA (std::fma is a slow library call elsewhere).
inline double madd(double a, double b, double c) {
#if defined(__FMA__)
  return std::fma(a, b, c);
#else
  return a * b + c;
#endif
}

template <int D>
inline double horner(const double* c, double x) {
  double y = c[D];
  for (int k = D - 1; k >= 0; --k) y = madd(y, x, c[k]);
  return y;
}

// Even and odd halves by Horner in x² side by side: half the dependency chain of plain Horner.
template <int D>
inline double horner_split(const double* c, double x, double x2) {
  if constexpr (D < 3) {
    return horner<D>(c, x);
  } else {
    constexpr int kTop = D % 2 == 0 ? D : D - 1;  // highest even power
    double even = c[kTop];
    for (int k = kTop - 2; k >= 0; k -= 2) even = madd(even, x2, c[k]);
    constexpr int kTopOdd = D % 2 == 1 ? D : D - 1;
    double odd = c[kTopOdd];
    for (int k = kTopOdd - 2; k >= 1; k -= 2) odd = madd(odd, x2, c[k]);
    return madd(x, odd, even);
  }
}

constexpr double kCenter = 0.5;
constexpr int kMaxSolveIterations = 100;
// Bisection stops once the bracket is this narrow (a few ulps of u).
constexpr double kBracketWidth = 4e-16;

template <int N>
struct RampKernel {
  using L = RampLayout<N>;

  /// u with t(u) = τ: Newton from `guess` kept in [lo, hi], bisection when it leaves. Only a Newton
  /// step below `tolerance` means convergence; a bisection step never does.
  static double solve(const double* c, double tau, double guess, double lo, double hi, double tolerance) {
    double u = (guess >= lo && guess <= hi) ? guess : 0.5 * (lo + hi);
    for (int i = 0; i < kMaxSolveIterations; ++i) {
      const double s = u - kCenter;
      const double residual = horner<N>(c + L::kT, s) - tau;
      if (residual == 0.0) return u;
      // Branch-free: the side of the root is a coin toss for random τ.
      const bool below = residual < 0.0;
      lo = below ? u : lo;
      hi = below ? hi : u;
      const double next = u - residual / horner<N - 1>(c + L::kDt, s);
      if (next >= lo && next <= hi) {
        const double step = next - u;
        u = next;
        if (std::abs(step) <= tolerance) break;
      } else {
        u = 0.5 * (lo + hi);
      }
      if (hi - lo <= kBracketWidth) break;
    }
    return u;
  }

  static State state(const double* c, double u) {
    const double s = u - kCenter;
    const double s2 = s * s;
    const double inv_dt = 1.0 / horner<N - 1>(c + L::kDt, s);
    return {horner_split<2 * N>(c + L::kPosition, s, s2), horner<N>(c + L::kV, s),
            horner<N - 1>(c + L::kDv, s) * inv_dt,
            horner_split<2 * N - 3>(c + L::kJerkNum, s, s2) * inv_dt * inv_dt * inv_dt};
  }

  /// The state at time τ from a start `guess` within `tolerance` of the root, in one pass: every
  /// polynomial is evaluated at the guess at once (independent chains the CPU runs side by side),
  /// the Newton step δ = (τ − t)/t′ taken, and the state carried to u = guess + δ by its Taylor
  /// terms (error O(δ²), below rounding when |δ| ≤ tolerance). Returns false, leaving `out` alone,
  /// when the step is larger than that.
  static bool state_near(const double* c, double tau, double guess, double tolerance, State& out) {
    const double s = guess - kCenter;
    const double s2 = s * s;
    const double t = horner_split<N>(c + L::kT, s, s2);
    const double dt = horner_split<N - 1>(c + L::kDt, s, s2);
    const double ddt = horner<N - 2>(c + L::kDdt, s);
    const double v = horner_split<N>(c + L::kV, s, s2);
    const double dv = horner<N - 1>(c + L::kDv, s);
    const double num = horner_split<2 * N - 3>(c + L::kJerkNum, s, s2);
    const double num1 = horner_split<2 * N - 4>(c + L::kJerkNum1, s, s2);
    const double p = horner_split<2 * N>(c + L::kPosition, s, s2);
    const double inv = 1.0 / dt;
    const double delta = (tau - t) * inv;
    if (!(std::abs(delta) <= tolerance)) return false;
    const double inv2 = inv * inv;
    const double inv3 = inv2 * inv;
    // dP/du = v·t′, d²P/du² = v′t′ + v·t″; da/du = num/t′²; dj/du = (num′·t′ − 3·num·t″)/t′⁴.
    out.position = p + delta * (v * dt + 0.5 * delta * (dv * dt + v * ddt));
    out.velocity = v + delta * dv;
    out.acceleration = dv * inv + delta * num * inv2;
    out.jerk = num * inv3 + delta * (num1 * dt - 3.0 * num * ddt) * inv3 * inv;
    return true;
  }
};

/// Calls f(std::integral_constant<int, n>) for an odd ramp degree n from 3 to 15.
template <class F>
decltype(auto) with_degree(int n, F&& f) {
  switch (n) {
    case 3:
      return f(std::integral_constant<int, 3>{});
    case 5:
      return f(std::integral_constant<int, 5>{});
    case 7:
      return f(std::integral_constant<int, 7>{});
    case 9:
      return f(std::integral_constant<int, 9>{});
    case 11:
      return f(std::integral_constant<int, 11>{});
    case 13:
      return f(std::integral_constant<int, 13>{});
    default:
      return f(std::integral_constant<int, 15>{});
  }
}

}  // namespace takt::detail
