#include "takt/cell/motor_check.hpp"

#include <algorithm>

namespace takt {
namespace {

template <class Motion>
std::optional<MotorCheck> checked(const Motion& motion, const Cell& cell) {
  if (cell.kinematics.polar()) return std::nullopt;
  MotorCheck out;
  out.extremes = motor_extremes(motion, cell.kinematics);
  for (std::size_t m = 0; m < kMotors; ++m) {
    const MotorPeaks& p = out.extremes.motors[m];
    const MotionLimits& l = cell.motor_limits[m];
    out.limit_ratio[m] =
        std::max({p.velocity / l.velocity, p.acceleration / l.acceleration, p.jerk / l.jerk});
  }
  return out;
}

}  // namespace

bool MotorCheck::limits_ok() const {
  return worst_ratio() <= 1.0 + kMotorPeakTolerance;
}

std::optional<MotorCheck> check_motors(const Path& path, const Cell& cell) {
  return checked(path, cell);
}

std::optional<MotorCheck> check_motors(const Move& move, const Cell& cell) {
  return checked(move, cell);
}

}  // namespace takt
