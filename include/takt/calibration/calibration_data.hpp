#pragma once

#include <optional>
#include <string>
#include <vector>

#include "takt/profile/profile.hpp"
#include "takt/profile/state.hpp"
#include "takt/sim/modal.hpp"

namespace takt {

/// What a machine logged while it ran one commanded move (docs/calibration.md): the command and,
/// on the robot's rate grid from the command's start, any of the motor encoder, the laser on the
/// end effector and an accelerometer there; or only the move's measured settling time.
struct CalibrationRun {
  std::string name;                     ///< where it came from, for messages and fit.json
  std::optional<Profile> profile;       ///< the commanded profile, when the run names one
  std::vector<State> command;           ///< the command at t = k/rate over the log (time-series runs)
  double end_of_move = 0.0;             ///< when the command comes to rest [s]
  std::vector<double> encoder;          ///< [unit]; empty when not logged
  std::vector<double> laser;            ///< tip deflection [mm]; empty when not logged
  std::vector<double> accelerometer;    ///< tip's vertical acceleration [mm/s²]; empty when not logged
  std::optional<double> settling_time;  ///< measured [s] (runs without a log)
  double settling_time_std = 0.0;       ///< its standard uncertainty [s]

  [[nodiscard]] bool has_log() const { return !command.empty(); }
};

/// One impact test of the arm: its free decay pins the first mode's frequency and damping.
struct ImpactTest {
  std::string name;
  ImpactRecord record;
};

/// Everything a calibration fits the model to.
struct CalibrationData {
  std::vector<CalibrationRun> runs;
  std::vector<ImpactTest> impacts;
};

}  // namespace takt
