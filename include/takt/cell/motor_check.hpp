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
  /// The least k at which the motion, run k times slower, keeps every motor limit (below 1: it could
  /// run faster): the motors' velocities fall as 1/k, their accelerations as 1/k² (the Jacobian's
  /// rate term with them), their jerks as 1/k³, so k = max over the motors of (v/V, √(a/A), ∛(j/J));
  /// the fold does not change.
  double time_scale = 0.0;
  /// Every ratio ≤ 1 (to the peaks' stated tolerance).
  [[nodiscard]] bool limits_ok() const;
};

/// The motors' exact peaks of the motion and their ratios to the cell's motor limits; none for a
/// polar cell (its drives are its axes). Throws InputError "motion: …" naming the first instant out
/// of the arm's reach.
[[nodiscard]] std::optional<MotorCheck> check_motors(const Path& path, const Cell& cell);
[[nodiscard]] std::optional<MotorCheck> check_motors(const Move& move, const Cell& cell);

/// MotorCheck::time_scale of the motion alone, found without resolving every peak (what a search
/// needs of each candidate); 0 on a polar cell.
[[nodiscard]] double motor_time_scale(const Path& path, const Cell& cell);

}  // namespace takt
