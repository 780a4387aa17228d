#include "takt/calibration/robot_parameter.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "takt/error.hpp"

namespace takt {
namespace {

using Field = RobotParameter::Field;

constexpr std::array<std::pair<std::string_view, Field>, 3> kServoKeys{
    {{"position_gain", Field::kPositionGain},
     {"motor_time_constant", Field::kMotorTimeConstant},
     {"velocity_feedforward", Field::kVelocityFeedforward}}};
constexpr std::array<std::pair<std::string_view, Field>, 4> kModeKeys{
    {{"frequency", Field::kModeFrequency},
     {"damping", Field::kModeDamping},
     {"gain", Field::kModeGain},
     {"inertia_ratio", Field::kModeInertiaRatio}}};

// How far inside an open end of a range a fit stays: a gain or time constant of 0, a mode at half
// the rate, or a damping of 1 is not a robot.
constexpr double kSmallestPositive = 1e-9;
constexpr double kHighestDamping = 0.999;
constexpr double kHighestFrequencyShare = 0.499;  ///< of the rate
// The servo's own range: a motor lag of at least one servo tick and at most kLongestLag, a position
// gain of at most the rate (a P loop stiffer than its own sampling is not a servo). They keep the
// servo's poles within the rate, which the settling model's sampling relies on.
constexpr double kLongestLag = 1.0;  // [s]

const std::string kAllowed =
    "servo.position_gain, servo.motor_time_constant, servo.velocity_feedforward, mode.frequency, "
    "mode.damping, mode.gain, mode.inertia_ratio, mode[N].KEY";

[[noreturn]] void unknown(std::string_view name, std::string_view why) {
  throw InputError("'" + std::string(name) + "' " + std::string(why) + " (allowed: " + kAllowed + ")");
}

template <std::size_t N>
std::optional<Field> field_of(const std::array<std::pair<std::string_view, Field>, N>& keys,
                              std::string_view key) {
  for (const auto& [k, f] : keys) {
    if (k == key) return f;
  }
  return std::nullopt;
}

// "mode.KEY" → (0, KEY); "mode[N].KEY" → (N − 1, KEY).
std::pair<std::size_t, std::string_view> mode_key(std::string_view name) {
  std::string_view rest = name.substr(4);
  std::size_t mode = 0;
  if (rest.starts_with("[")) {
    const auto close = rest.find(']');
    if (close == std::string_view::npos) unknown(name, "is not a robot-file key");
    int n = 0;
    const auto [end, ec] = std::from_chars(rest.data() + 1, rest.data() + close, n);
    if (ec != std::errc() || end != rest.data() + close || n < 1) unknown(name, "has no mode number >= 1");
    mode = std::size_t(n - 1);
    rest = rest.substr(close + 1);
  }
  if (!rest.starts_with(".")) unknown(name, "is not a robot-file key");
  return {mode, rest.substr(1)};
}

}  // namespace

RobotParameter::RobotParameter(std::string_view name, const RobotModel& robot) : name_(name) {
  if (name == "sensor.noise") {
    unknown(name, "is estimated from the residuals, not fitted (docs/calibration.md)");
  }
  if (name.starts_with("servo.")) {
    const auto f = field_of(kServoKeys, name.substr(6));
    if (!f) unknown(name, "is not a fitted robot-file key");
    if (robot.servo.kind == ServoModel::Kind::kIdeal)
      unknown(name, "belongs to a P servo; the robot's is ideal");
    field_ = *f;
    return;
  }
  if (!name.starts_with("mode")) unknown(name, "is not a fitted robot-file key");
  const auto [mode, key] = mode_key(name);
  const auto f = field_of(kModeKeys, key);
  if (!f) unknown(name, "is not a fitted robot-file key");
  if (mode >= robot.modes.size()) {
    unknown(name, "names a mode the robot does not have (it has " + std::to_string(robot.modes.size()) + ")");
  }
  field_ = *f;
  mode_ = mode;
}

double RobotParameter::get(const RobotModel& robot) const {
  switch (field_) {
    case Field::kPositionGain:
      return robot.servo.position_gain;
    case Field::kMotorTimeConstant:
      return robot.servo.motor_time_constant;
    case Field::kVelocityFeedforward:
      return robot.servo.velocity_feedforward;
    case Field::kModeFrequency:
      return robot.modes[mode_].frequency;
    case Field::kModeDamping:
      return robot.modes[mode_].damping;
    case Field::kModeGain:
      return robot.modes[mode_].gain;
    case Field::kModeInertiaRatio:
      return robot.modes[mode_].inertia_ratio;
  }
  return 0.0;
}

void RobotParameter::set(RobotModel& robot, double value) const {
  switch (field_) {
    case Field::kPositionGain:
      robot.servo.position_gain = value;
      break;
    case Field::kMotorTimeConstant:
      robot.servo.motor_time_constant = value;
      break;
    case Field::kVelocityFeedforward:
      robot.servo.velocity_feedforward = value;
      break;
    case Field::kModeFrequency:
      robot.modes[mode_].frequency = value;
      break;
    case Field::kModeDamping:
      robot.modes[mode_].damping = value;
      break;
    case Field::kModeGain:
      robot.modes[mode_].gain = value;
      break;
    case Field::kModeInertiaRatio:
      robot.modes[mode_].inertia_ratio = value;
      break;
  }
}

RobotParameter RobotParameter::within(double lo, double hi) const {
  RobotParameter p = *this;
  p.box_lo_ = lo;
  p.box_hi_ = hi;
  return p;
}

double RobotParameter::lower(const RobotModel& robot) const {
  return std::max(box_lo_, valid_lower(robot));
}

double RobotParameter::upper(const RobotModel& robot) const {
  return std::min(box_hi_, valid_upper(robot));
}

double RobotParameter::valid_lower(const RobotModel& robot) const {
  switch (field_) {
    case Field::kMotorTimeConstant:
      return 1.0 / robot.rate;
    case Field::kVelocityFeedforward:
    case Field::kModeDamping:
    case Field::kModeInertiaRatio:
      return 0.0;
    case Field::kModeGain:
      return -std::numeric_limits<double>::max();
    default:
      return kSmallestPositive;
  }
}

double RobotParameter::valid_upper(const RobotModel& robot) const {
  switch (field_) {
    case Field::kPositionGain:
      return robot.rate;
    case Field::kMotorTimeConstant:
      return kLongestLag;
    case Field::kVelocityFeedforward:
      return 1.0;
    case Field::kModeDamping:
      return kHighestDamping;
    case Field::kModeFrequency:
      return kHighestFrequencyShare * robot.rate;
    case Field::kModeInertiaRatio:
      return kMaxInertiaRatio;
    default:
      return std::numeric_limits<double>::max();
  }
}

}  // namespace takt
