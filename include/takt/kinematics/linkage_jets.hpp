#pragma once

#include <array>
#include <cmath>

#include "takt/kinematics/arm_kinematics.hpp"

/// The linkage's formulas (docs/method.md §19) over any scalar with +, −, × , ÷ and sqrt found by
/// argument-dependent lookup: double for Kinematics, an interval where a bound over a time
/// span is wanted (coordinated/motor_extremes.hpp).
namespace takt::linkage {

template <class T>
using JetOf = std::array<T, 4>;

/// {r, dr/dβ, d²r/dβ², d³r/dβ³} at the fold β given as its sine and cosine: the forearm's run
/// along the hand's axis is w = √(L2² − s²) with s = L1·sin β − e, and w² + s² = L2²
/// differentiated three times gives w's derivatives.
/// With w known (the inverse kinematics has it: the pin's run less the elbow's).
template <class T>
[[nodiscard]] JetOf<T> radius_of_fold(const ArmGeometry& g, const T& sin_b, const T& cos_b, const T& w) {
  const T s0 = g.upper_arm * sin_b - g.pin_offset;
  const T s1 = g.upper_arm * cos_b;
  const T s2 = -g.upper_arm * sin_b;
  const T s3 = -g.upper_arm * cos_b;
  const T per_w = 1.0 / w;
  const T w1 = -(s0 * s1) * per_w;
  const T w2 = -(s1 * s1 + s0 * s2 + w1 * w1) * per_w;
  const T w3 = -(3.0 * (s1 * s2) + s0 * s3 + 3.0 * (w1 * w2)) * per_w;
  return {g.hand + g.upper_arm * cos_b + w, w1 - g.upper_arm * sin_b, w2 - g.upper_arm * cos_b,
          w3 + g.upper_arm * sin_b};
}

template <class T>
[[nodiscard]] JetOf<T> radius_of_fold(const ArmGeometry& g, const T& sin_b, const T& cos_b) {
  using std::sqrt;
  const T s0 = g.upper_arm * sin_b - g.pin_offset;
  return radius_of_fold(g, sin_b, cos_b, T(sqrt(g.forearm * g.forearm - s0 * s0)));
}

/// The fold's jet {β, β̇, β̈, β⃛} of r's jet, given β and r's derivatives in β there (f): the chain
/// rule ṙ = f₁β̇, r̈ = f₂β̇² + f₁β̈, r⃛ = f₃β̇³ + 3f₂β̇β̈ + f₁β⃛ solved in turn.
template <class T>
[[nodiscard]] JetOf<T> fold_jet(const T& beta, const JetOf<T>& f, const JetOf<T>& r) {
  const T per_f1 = 1.0 / f[1];
  const T b1 = r[1] * per_f1;
  const T b2 = (r[2] - f[2] * (b1 * b1)) * per_f1;
  const T b3 = (r[3] - f[3] * (b1 * b1 * b1) - 3.0 * (f[2] * b1 * b2)) * per_f1;
  return {beta, b1, b2, b3};
}

/// The motors' values of (θ, β) — angles or any of their derivatives, the map being linear:
/// frog-leg (θ + β, θ − β), SCARA (θ − β, 2β).
template <class T>
[[nodiscard]] std::array<T, 2> motors_of(KinematicsKind kind, const T& theta, const T& beta) {
  if (kind == KinematicsKind::kScara) return {theta - beta, 2.0 * beta};
  return {theta + beta, theta - beta};
}

}  // namespace takt::linkage
