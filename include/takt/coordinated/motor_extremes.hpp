#pragma once

#include <array>

#include "takt/coordinated/move.hpp"
#include "takt/coordinated/path.hpp"
#include "takt/kinematics/arm_kinematics.hpp"

namespace takt {

/// A motor's peaks over a motion: the largest |rate|, |acceleration| and |jerk| of its angle.
struct MotorPeaks {
  double velocity = 0.0;      ///< [rad/s]
  double acceleration = 0.0;  ///< [rad/s²]
  double jerk = 0.0;          ///< [rad/s³]
};

/// What a motion asks of a frog-leg or SCARA arm's two motors (docs/method.md §19).
struct MotorExtremes {
  std::array<MotorPeaks, 2> motors{};
  double min_fold = 0.0;  ///< the least fold β over the motion (the straightest the arm gets) [rad]
};

/// Each peak is a value the motion reaches, and no value of the motion exceeds it by more than this
/// share (on constant-jerk stretches; docs/method.md §19).
inline constexpr double kMotorPeakTolerance = 1e-6;

/// The motors' exact peaks: on every stretch where the axes are cubics in t, a branch and bound over
/// interval enclosures of the motors' rates (Boost.Interval) until no part of the stretch can exceed
/// a value found by more than kMotorPeakTolerance; stretches where a Bezier axis moves are scanned
/// and each local peak refined by Brent's method. Throws InputError "motion: …" naming the first
/// instant at which r leaves the arm's workspace. A polar kinematics' "motors" are r and θ.
[[nodiscard]] MotorExtremes motor_extremes(const Path& path, const Kinematics& kinematics);
[[nodiscard]] MotorExtremes motor_extremes(const Move& move, const Kinematics& kinematics);

/// Each motor's velocity, acceleration and jerk limits [rad/s, rad/s², rad/s³]: [motor][rate].
using MotorRateLimits = std::array<std::array<double, 3>, 2>;

/// The least k at which the motion, run k times slower, keeps the limits: max over the motors of
/// (v/V, √(a/A), ∛(j/J)) at their peaks, to kMotorPeakTolerance, by the same search as
/// motor_extremes() pruned against the scale alone (only the rate that sets it is resolved); with the
/// same reach check and error.
[[nodiscard]] double motor_time_scale(const Path& path, const Kinematics& kinematics,
                                      const MotorRateLimits& limits);
[[nodiscard]] double motor_time_scale(const Move& move, const Kinematics& kinematics,
                                      const MotorRateLimits& limits);

/// The least fold over the motion alone (MotorExtremes::min_fold, without the peaks), with the same
/// reach check and error; 0 on a polar kinematics.
[[nodiscard]] double least_fold(const Path& path, const Kinematics& kinematics);
[[nodiscard]] double least_fold(const Move& move, const Kinematics& kinematics);

/// The hand's r and θ jets (position to jerk) of a motion's state: what Kinematics::motor_jets takes.
[[nodiscard]] JointJets polar_jets(const MoveState& s);

}  // namespace takt
