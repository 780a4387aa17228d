#pragma once

#include <optional>
#include <span>
#include <vector>

#include "takt/profile/profile.hpp"
#include "takt/sim/discrete_lti.hpp"
#include "takt/sim/robot_model.hpp"

namespace takt {

/// One row of a simulated run (the noise-free tip).
struct SimulationSample {
  double t = 0.0;               ///< [s]
  double command = 0.0;         ///< commanded position [unit]
  double encoder = 0.0;         ///< axis position [unit]
  double tracking_error = 0.0;  ///< command − encoder [unit]
  double tip = 0.0;             ///< vertical tip displacement z [mm]
  double wafer_slip = 0.0;      ///< wafer displacement relative to the end effector [unit]
};

/// What a profile does on a robot (docs/method.md §5).
struct SimulationResult {
  double travel_time = 0.0;  ///< [s]
  /// Mean over the noisy repeats of the time from the end of the commanded motion until the measured
  /// tip stays within the band; empty when a repeat does not settle within the window.
  std::optional<double> settling_time;
  std::vector<std::optional<double>> repeat_settling_times;
  double residual_peak = 0.0;            ///< max |z| after the end of the move, noise-free [mm]
  double max_tracking_error = 0.0;       ///< max |command − encoder| [unit]
  double wafer_slip = 0.0;               ///< |wafer displacement on the end effector| at the end [unit]
  double peak_wafer_acceleration = 0.0;  ///< [unit/s²]
  int repeats = 0;
  std::vector<SimulationSample> timeseries;  ///< filled on request

  [[nodiscard]] std::optional<double> move_and_settle() const {
    if (!settling_time) return std::nullopt;
    return travel_time + *settling_time;
  }
};

/// Runs the move and the observation window after it at the robot's rate. The linear parts (servo
/// loop, arm modes) advance by their exact zero-order-hold discretisation (Eigen's matrix
/// exponential); the wafer's stick-slip, which is not linear, by semi-implicit steps.
[[nodiscard]] SimulationResult simulate(const Profile& profile, const RobotModel& robot,
                                        bool keep_timeseries = false);

/// Number of servo steps simulate() takes for a move of `duration` [s]: the move and the window.
[[nodiscard]] long long simulation_steps(double duration, const RobotModel& robot);

/// The same simulation for a sampled position command (t = k/rate, k = 0 … simulation_steps, the
/// move ending at `duration`): the input an iterative learning controller hands the robot.
/// Velocity, acceleration and jerk come from finite differences. Throws InputError on a wrong length.
[[nodiscard]] SimulationResult simulate_command(std::span<const double> command, double duration,
                                                const RobotModel& robot, bool keep_timeseries = false);

/// The noise-free encoder reading [unit] and tip displacement [mm] at t = k/rate for a command sampled
/// at the same ticks (k = 0 … command.size() − 1): simulate()'s servo and modes, without the laser,
/// the wafer and settling (what fitting the model to a machine's logs compares, docs/calibration.md).
struct ResponseTrace {
  std::vector<double> encoder;
  std::vector<double> tip;
};
[[nodiscard]] ResponseTrace trace_response(std::span<const State> command, const RobotModel& robot);

/// The tip's vertical acceleration [mm/s²] from its samples at `rate`: central second differences,
/// the first and last taken from their neighbours (what an accelerometer on the end effector reads).
[[nodiscard]] std::vector<double> tip_acceleration(std::span<const double> tip, double rate);

/// The state of a command sampled at `rate` at tick k: its position, and velocity, acceleration and
/// jerk by central differences with the ends held (how simulate_command() reads a sampled command).
[[nodiscard]] State differenced_state(std::span<const double> command, long long k, double rate);

/// The standard normal number the simulated laser adds (times RobotModel::sensor_noise) to servo
/// sample k of noisy repeat r: a pure function of its arguments, the same on every platform.
[[nodiscard]] double laser_noise(unsigned seed, int repeat, long long k);

/// Exact discretisation of the arm modes driven by an axis acceleration that changes linearly over
/// each step (a + j·τ): exact for constant-jerk profiles. A building block of simulate(), exposed
/// for tests.
class ModeChain {
 public:
  ModeChain(const std::vector<ArmMode>& modes, double dt);
  /// Advances one step with acceleration a and jerk j at the step's start; returns the tip z [mm].
  double step(double a, double j);
  [[nodiscard]] double tip() const;

 private:
  DiscreteLti system_;
};

}  // namespace takt
