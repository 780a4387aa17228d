#pragma once
// The wafer's horizontal acceleration on a polar arm written out from its formulas, for the tests
// to check the library's against: a_r = r̈ − r·θ̇², a_θ = r·θ̈ + 2·ṙ·θ̇, margin μ(g + z̈)/|a|.
#include <cmath>

#include "takt/coordinated/move.hpp"

namespace takt::test {

inline double horizontal_acceleration(double r, double dr, double ddr, double dth, double ddth) {
  return std::hypot(ddr - r * dth * dth, r * ddth + 2.0 * dr * dth);
}

/// From the axes' states alone.
inline double wafer_from_axes(const MoveState& s) {
  const State& r = s.axes[Axis::kR];
  const State& th = s.axes[Axis::kTheta];
  return horizontal_acceleration(r.position, r.velocity, r.acceleration, th.velocity, th.acceleration);
}

/// μ(g + z̈)/|a|: +∞ when the wafer does not accelerate, 0 once it would lift off.
inline double margin_from_axes(const MoveState& s, double mu, double gravity) {
  const double a = wafer_from_axes(s);
  const double normal = gravity + s.axes[Axis::kZ].acceleration;
  if (normal <= 0.0) return 0.0;
  return a == 0.0 ? INFINITY : mu * normal / a;
}

}  // namespace takt::test
