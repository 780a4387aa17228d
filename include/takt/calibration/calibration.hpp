#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "takt/calibration/calibration_data.hpp"
#include "takt/calibration/robot_parameter.hpp"
#include "takt/sim/robot_model.hpp"

namespace takt {

/// How the fit searches (docs/calibration.md).
struct CalibrationOptions {
  int starts = 8;     ///< multi-start: the fit is multimodal in the mode's frequency
  unsigned seed = 1;  ///< of the starts after the first
  int threads = 1;    ///< starts fitted at once; the result does not depend on it
};

/// A fitted parameter with its Wald interval (from the Jacobian and the estimated noise).
struct FittedParameter {
  std::string name;
  double start = 0.0;  ///< the value the chosen start began from
  double value = 0.0;
  std::optional<double> std_error;                ///< none when not identifiable
  std::optional<std::pair<double, double>> ci95;  ///< value ± t(0.975, N − p)·std_error
  bool identifiable = true;
};

/// How one run agrees with the fitted model. Channels the run did not log are empty.
struct RunFit {
  std::string name;
  std::optional<double> encoder_rms, laser_rms, accelerometer_rms;  ///< rms residuals
  std::optional<double> encoder_r2, laser_r2, accelerometer_r2;     ///< 1 − SSR/SST
  std::optional<double> measured_settling;                          ///< [s], from the laser log or as given
  std::optional<double> predicted_settling;  ///< [s], noise-free; none when not settled
};

/// The residual noise of each channel, estimated as √(SSR/(N − p·N/N_total)); empty when not logged.
struct ChannelNoise {
  std::optional<double> encoder, laser, accelerometer, impact;
};

struct CalibrationResult {
  RobotModel robot;  ///< the starting robot with the fitted values and the estimated laser noise
  std::vector<FittedParameter> parameters;
  ChannelNoise noise;
  std::vector<RunFit> runs;
  double cost = 0.0;   ///< ½ Σ r² of the noise-weighted residuals
  int iterations = 0;  ///< solver iterations of the chosen start and its reweighted refits
  bool converged = false;
  bool identifiable = true;
  std::vector<std::string> unidentifiable_parameters;
  double reciprocal_condition = 0.0;  ///< of the column-scaled JᵀJ
  int residuals = 0;                  ///< N
  int chosen_start = 0;
  std::vector<double> start_costs;  ///< each start's cost under the first weights
};

/// Fits the `free` parameters of `robot` to `data` by nonlinear least squares (Ceres'
/// Levenberg–Marquardt on the simulator's own discretisation), from `options.starts` starts, with
/// each channel weighted by its noise estimated from the residuals. Throws InputError on a free
/// parameter the robot has not, a repeated one, or data that cannot inform the fit.
[[nodiscard]] CalibrationResult calibrate(const RobotModel& robot, const std::vector<RobotParameter>& free,
                                          const CalibrationData& data,
                                          const CalibrationOptions& options = {});

}  // namespace takt
