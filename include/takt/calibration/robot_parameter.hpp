#pragma once

#include <limits>
#include <string>
#include <string_view>

#include "takt/sim/robot_model.hpp"

namespace takt {

/// A number of the robot model that a calibration can fit, named by its robot-file key
/// (docs/calibration.md): `servo.position_gain`, `servo.motor_time_constant`,
/// `servo.velocity_feedforward`, and per mode `frequency`, `damping`, `gain` as `mode.KEY` (the first
/// mode) or `mode[N].KEY` (modes count from 1).
class RobotParameter {
 public:
  enum class Field {
    kPositionGain,
    kMotorTimeConstant,
    kVelocityFeedforward,
    kModeFrequency,
    kModeDamping,
    kModeInertiaRatio,
    kModeGain
  };

  /// Throws InputError naming `name` when it is not such a key, names a mode the robot lacks, or a
  /// servo number of an ideal servo (which has none to fit).
  RobotParameter(std::string_view name, const RobotModel& robot);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] Field field() const { return field_; }
  /// The mode's index in RobotModel::modes (mode fields).
  [[nodiscard]] std::size_t mode() const { return mode_; }
  [[nodiscard]] bool is_mode_field() const { return field_ >= Field::kModeFrequency; }

  [[nodiscard]] double get(const RobotModel& robot) const;
  void set(RobotModel& robot, double value) const;
  /// The range a fit keeps the value in: the robot file's valid range with open ends pulled in a
  /// little, a motor lag from one servo tick to 1 s, a position gain up to the rate.
  [[nodiscard]] double lower(const RobotModel& robot) const;
  [[nodiscard]] double upper(const RobotModel& robot) const;
  /// The same parameter fitted only within [lo, hi] (and its valid range): a model family's box.
  [[nodiscard]] RobotParameter within(double lo, double hi) const;

 private:
  [[nodiscard]] double valid_lower(const RobotModel& robot) const;
  [[nodiscard]] double valid_upper(const RobotModel& robot) const;

  std::string name_;
  Field field_ = Field::kPositionGain;
  std::size_t mode_ = 0;
  double box_lo_ = -std::numeric_limits<double>::infinity();
  double box_hi_ = std::numeric_limits<double>::infinity();
};

}  // namespace takt
