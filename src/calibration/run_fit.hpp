#pragma once

#include "takt/calibration/calibration.hpp"

namespace takt::calibration {

/// How `run` agrees with `robot`: rms residual and R² per logged channel, and the measured and
/// predicted settling times (from the laser log and the model's noise-free tip over the log, or for
/// a settling-time run the measured value and the settling model's).
[[nodiscard]] RunFit run_fit(const CalibrationRun& run, const RobotModel& robot);

/// When a tip trace sampled at `rate` from the command's start stays within `band` after
/// `end_of_move` [s, from the end of the move]; none when its last sample is outside.
[[nodiscard]] std::optional<double> trace_settling_time(const std::vector<double>& tip, double rate,
                                                        double end_of_move, double band);

}  // namespace takt::calibration
