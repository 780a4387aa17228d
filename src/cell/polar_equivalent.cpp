#include "takt/cell/polar_equivalent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace takt {
namespace {

// The most of one quantity (velocity, acceleration or jerk) an axis may use when each motor m moves
// `share[m]` times the axis and allows `limit[m]`.
double axis_limit(const std::array<double, kMotors>& share, const std::array<double, kMotors>& limit) {
  double out = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < kMotors; ++m) {
    if (share[m] != 0.0) out = std::min(out, limit[m] / std::abs(share[m]));
  }
  return out;
}

MotionLimits axis_limits(const std::array<double, kMotors>& share,
                         const std::array<MotionLimits, kMotors>& motors) {
  const auto of = [&](double MotionLimits::*field) {
    return axis_limit(share, {motors[0].*field, motors[1].*field});
  };
  const double acceleration = of(&MotionLimits::acceleration);
  const double jerk = of(&MotionLimits::jerk);
  return {of(&MotionLimits::velocity), acceleration, acceleration, jerk, jerk};
}

}  // namespace

Cell polar_equivalent(const Cell& cell) {
  if (cell.kinematics.polar()) return cell;
  const Kinematics& k = cell.kinematics;
  const Matrix2 j = k.jacobian(k.inverse({cell.home_radius, 0.0}));
  // ∂q/∂(r, θ) = J⁻¹: its first column is what each motor turns per mm of r, the second per rad of θ.
  const double det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
  const std::array<double, kMotors> per_r = {j[1][1] / det, -j[1][0] / det};
  const std::array<double, kMotors> per_theta = {-j[0][1] / det, j[0][0] / det};
  Cell out = cell;
  out.kinematics = Kinematics();
  out.limits[Axis::kR] = axis_limits(per_r, cell.motor_limits);
  out.limits[Axis::kTheta] = axis_limits(per_theta, cell.motor_limits);
  return out;
}

}  // namespace takt
