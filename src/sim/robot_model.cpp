#include "takt/sim/robot_model.hpp"

#include <cmath>
#include <string>

#include "takt/error.hpp"

namespace takt {
namespace {

void require(bool ok, const std::string& field, const char* rule, double value) {
  if (!ok) throw InputError(field + " must be " + rule + " (got " + format_number(value) + ")");
}

bool finite_positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

}  // namespace

void RobotModel::validate() const {
  require(finite_positive(rate) && rate <= 1e6, "rate", "a finite number in (0, 1e6] Hz", rate);
  if (servo.kind == ServoModel::Kind::kProportional) {
    require(finite_positive(servo.position_gain), "servo.position_gain", "a finite number > 0 1/s",
            servo.position_gain);
    require(finite_positive(servo.motor_time_constant), "servo.motor_time_constant", "a finite number > 0 s",
            servo.motor_time_constant);
    require(std::isfinite(servo.velocity_feedforward) && servo.velocity_feedforward >= 0.0 &&
                servo.velocity_feedforward <= 1.0,
            "servo.velocity_feedforward", "within [0, 1]", servo.velocity_feedforward);
  }
  if (modes.empty()) throw InputError("mode: at least one [[mode]] is required");
  for (size_t i = 0; i < modes.size(); ++i) {
    const std::string at = "mode[" + std::to_string(i) + "]";
    require(finite_positive(modes[i].frequency) && modes[i].frequency < rate / 2, at + ".frequency",
            "a finite number > 0 Hz below half the rate", modes[i].frequency);
    require(std::isfinite(modes[i].damping) && modes[i].damping >= 0.0 && modes[i].damping < 1.0,
            at + ".damping", "within [0, 1)", modes[i].damping);
    require(std::isfinite(modes[i].gain), at + ".gain", "a finite number", modes[i].gain);
    require(std::isfinite(modes[i].inertia_ratio) && modes[i].inertia_ratio >= 0.0 &&
                modes[i].inertia_ratio <= kMaxInertiaRatio,
            at + ".inertia_ratio", ("within [0, " + format_number(kMaxInertiaRatio) + "]").c_str(),
            modes[i].inertia_ratio);
  }
  require(std::isfinite(sensor_noise) && sensor_noise >= 0.0, "sensor.noise", "a finite number >= 0 mm",
          sensor_noise);
  require(finite_positive(settling.band), "settling.band", "a finite number > 0 mm", settling.band);
  require(finite_positive(settling.window) && settling.window <= 60.0, "settling.window", "in (0, 60] s",
          settling.window);
  require(settling.repeats >= 1 && settling.repeats <= 10000, "settling.repeats", "from 1 to 10000",
          double(settling.repeats));
}

RobotModel default_robot() {
  RobotModel robot;  // the defaults of the members are the paper's robot (examples/robot.toml)
  robot.wafer = kPaperWafer;
  return robot;
}

}  // namespace takt
