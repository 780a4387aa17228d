#pragma once

#include <optional>
#include <string>
#include <vector>

#include "takt/design/design_spec.hpp"
#include "takt/design/nsga2_design.hpp"
#include "takt/design/paper_asymmetric.hpp"
#include "takt/profile/bezier_profile.hpp"
#include "takt/profile/motion_limits.hpp"
#include "takt/profile/profile.hpp"

namespace takt {

/// A Pareto front as a table: the columns of pareto.csv (travel_time, peak_jerk, velocity,
/// accel_time, accel_r1…[, decel_time, decel_r1…]) and one row per design.
struct FrontTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

/// What one design spec gives (`takt design`): the front, its knee as a profile, and for the paper's
/// asymmetric method also the decel front it picked from.
struct DesignRun {
  DesignSpec spec;
  DesignResult result;  ///< the front of pareto.csv (the accel design's for the paper's method)
  std::optional<PaperAsymmetricDesign> paper;
  FrontTable front;
  std::optional<FrontTable> decel_front;  ///< decel_pareto.csv (the paper's method)
  Profile knee;  ///< a Bezier profile, or a time-optimal one (profile = "time-optimal")
  std::optional<MotionLimits> knee_limits;  ///< the time-optimal knee's limits
  std::string jerk_model;                   ///< "exact" or "response-surface"
  std::string method;                       ///< "symmetric", "joint" or "paper"
  std::string objective;                    ///< "jerk" or "move-and-settle"
  /// The knee on the design's robot (the built-in robot for a jerk design), by the settling model.
  SettlingPrediction knee_settling;
  std::optional<SettlingObjective::Score> knee_score;  ///< move-and-settle designs
  std::size_t best = 0;  ///< the front's smallest f1 (its first point: the front is sorted by f1)
  Profile best_profile;  ///< that design
  std::optional<MotionLimits> best_limits;
  /// The knee's settling time against the modes' frequency, 0.5…1.5 × nominal.
  std::vector<SensitivityPoint> sensitivity;
  RobotModel robot;
};

/// Runs the design a spec asks for on `robot` (the spec's robot file read by the caller: the design
/// settles on it, and a jerk design reports the knee's settling on it). Throws InputError (prefixed
/// with `source`) when it cannot.
[[nodiscard]] DesignRun run_design(const DesignSpec& spec, const RobotModel& robot, const std::string& source,
                                   const DesignProgress& progress = {});

}  // namespace takt
