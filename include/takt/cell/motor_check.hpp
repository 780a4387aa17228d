#pragma once

#include <array>
#include <optional>

#include "takt/cell/cell.hpp"
#include "takt/coordinated/motor_extremes.hpp"

namespace takt {

/// A motion held against a frog-leg or SCARA cell's motors (docs/cell-spec.md, "Kinematics").
struct MotorCheck {
  MotorExtremes extremes;
  /// Per motor, the largest of its peak velocity, acceleration and jerk over its limit.
  std::array<double, kMotors> limit_ratio{};
  [[nodiscard]] double worst_ratio() const { return std::max(limit_ratio[0], limit_ratio[1]); }
  /// Every ratio ≤ 1 (to the peaks' stated tolerance).
  [[nodiscard]] bool limits_ok() const;
};

/// The motors' exact peaks of the motion and their ratios to the cell's motor limits; none for a
/// polar cell (its drives are its axes). Throws InputError "motion: …" naming the first instant out
/// of the arm's reach.
[[nodiscard]] std::optional<MotorCheck> check_motors(const Path& path, const Cell& cell);
[[nodiscard]] std::optional<MotorCheck> check_motors(const Move& move, const Cell& cell);

}  // namespace takt
