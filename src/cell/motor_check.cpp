#include "takt/cell/motor_check.hpp"

#include <algorithm>
#include <cmath>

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
    out.time_scale = std::max({out.time_scale, p.velocity / l.velocity,
                               std::sqrt(p.acceleration / l.acceleration), std::cbrt(p.jerk / l.jerk)});
  }
  return out;
}

}  // namespace

bool MotorCheck::limits_ok() const {
  return worst_ratio() <= 1.0 + kMotorPeakTolerance;
}

double motor_time_scale(const Path& path, const Cell& cell) {
  if (cell.kinematics.polar()) return 0.0;
  MotorRateLimits limits{};
  for (std::size_t m = 0; m < kMotors; ++m) {
    const MotionLimits& l = cell.motor_limits[m];
    limits[m] = {l.velocity, l.acceleration, l.jerk};
  }
  return motor_time_scale(path, cell.kinematics, limits);
}

std::optional<MotorCheck> check_motors(const Path& path, const Cell& cell) {
  return checked(path, cell);
}

std::optional<MotorCheck> check_motors(const Move& move, const Cell& cell) {
  return checked(move, cell);
}

}  // namespace takt
