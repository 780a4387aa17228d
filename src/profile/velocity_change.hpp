#pragma once

// The pieces the motions of a given duration are built from (docs/method.md, "Motions of a given
// duration"): one velocity change of jerk ±j with an optional hold at its peak, integrated either
// in doubles or symbolically as a surd p + q·√α over polynomials in one unknown, so that a
// distance condition can be squared out into a polynomial whose roots locate every solution.

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>

#include "takt/math/small_polynomial.hpp"
#include "takt/profile/state_limits.hpp"

namespace takt::detail {

/// What the motions of a given duration solve for (a cruise velocity, a junction) is located to
/// this many bits, in at most this many steps.
inline constexpr int kSolvedBits = 50;
inline constexpr std::uintmax_t kMaxSolveSteps = 200;
/// Durations this close, relative, are one.
inline constexpr double kDurationRoundoff = 1e-12;

[[nodiscard]] inline double squared_value(double x) {
  return x * x;
}

/// p + q·√α, p, q and α polynomials in one unknown.
struct Surd {
  SmallPolynomial p;
  SmallPolynomial q;
  const SmallPolynomial* alpha = nullptr;
};

[[nodiscard]] inline Surd operator+(const Surd& a, const Surd& b) {
  return {a.p + b.p, a.q + b.q, a.alpha};
}
[[nodiscard]] inline Surd operator*(double s, const Surd& a) {
  return {s * a.p, s * a.q, a.alpha};
}
[[nodiscard]] inline Surd operator-(const Surd& a, const Surd& b) {
  return a + (-1.0) * b;
}
[[nodiscard]] inline Surd operator*(const Surd& a, const Surd& b) {
  return {a.p * b.p + a.q * b.q * *a.alpha, a.p * b.q + a.q * b.p, a.alpha};
}

/// The polynomial whose roots include every root of s = p + q·√α: (p² − q²·α).
[[nodiscard]] inline SmallPolynomial squared_out(const Surd& s) {
  if (s.q.vanishes()) return s.p;
  return s.p * s.p - s.q * s.q * *s.alpha;
}

/// One velocity change: jerk sign·j from acceleration `from` up to the peak, a hold there, jerk
/// −sign·j down to `to`.
struct ChangeShape {
  double sign = 1.0;   ///< +1: the acceleration rises to a peak; −1: it falls to a trough
  bool held = false;   ///< the peak is the acceleration limit, held
  double limit = 0.0;  ///< a_max rising, a_min falling
};

/// The fastest change by dv between accelerations `from` and `to`, one of them 0: it rises when
/// the peak it needs lies above both ends' accelerations.
[[nodiscard]] inline ChangeShape shape_of(double dv, double from, double to, const StateLimits& l) {
  const double ends = 0.5 * (squared_value(from) + squared_value(to));
  const double top = std::max(from, to);
  if (l.j_max * dv + ends >= top * top) return {1.0, l.j_max * dv + ends > squared_value(l.a_max), l.a_max};
  return {-1.0, -l.j_max * dv + ends > squared_value(l.a_min), l.a_min};
}

/// A change's three phase durations, its distance and its velocity at the end.
template <class Number>
struct ChangeForm {
  Number rise, hold, fall;
  Number distance;
  Number end_velocity;
};

/// The change's phases integrated from velocity vs, for doubles or surds alike.
template <class Number>
[[nodiscard]] ChangeForm<Number> integrated(const Number& vs, const Number& from, const Number& to,
                                            double sign, double j, const Number& peak, const Number& hold) {
  const double jerk = sign * j;
  const Number rise = (sign / j) * (peak - from);
  const Number fall = (sign / j) * (peak - to);
  Number distance = vs * rise + 0.5 * (from * rise * rise) + (jerk / 6.0) * (rise * rise * rise);
  const Number v1 = vs + from * rise + (0.5 * jerk) * (rise * rise);
  distance = distance + v1 * hold + 0.5 * (peak * hold * hold);
  const Number v2 = v1 + peak * hold;
  distance = distance + v2 * fall + 0.5 * (peak * fall * fall) - (jerk / 6.0) * (fall * fall * fall);
  const Number v3 = v2 + peak * fall - (0.5 * jerk) * (fall * fall);
  return {rise, hold, fall, distance, v3};
}

}  // namespace takt::detail
