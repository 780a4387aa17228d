#include "takt/spec/robot_file.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"

namespace takt {

namespace {

void read_settling(TomlReader& root, SettlingSpec& out) {
  if (auto settling = root.table("settling")) {
    out.band = settling->optional_number("band").value_or(out.band);
    out.window = settling->optional_number("window").value_or(out.window);
    if (settling->has("repeats"))
      out.repeats = int(std::clamp(settling->integer("repeats"), -1LL, 1000000LL));
    if (settling->has("seed")) {
      const long long seed = settling->integer("seed");
      if (seed < 0 || seed > std::numeric_limits<unsigned>::max()) {
        throw InputError("settling.seed must be from 0 to 4294967295 (got " + std::to_string(seed) + ")");
      }
      out.seed = unsigned(seed);
    }
    settling->reject_unknown("", {"band", "window", "repeats", "seed"});
  }
}

}  // namespace

void read_servo_and_settling(TomlReader& root, RobotModel& robot) {
  robot.rate = root.optional_number("rate").value_or(robot.rate);
  if (auto servo = root.table("servo")) {
    if (servo->has("kind")) robot.servo.kind = servo->choice("kind", kServoKinds);
    robot.servo.position_gain = servo->optional_number("position_gain").value_or(robot.servo.position_gain);
    robot.servo.motor_time_constant =
        servo->optional_number("motor_time_constant").value_or(robot.servo.motor_time_constant);
    robot.servo.velocity_feedforward =
        servo->optional_number("velocity_feedforward").value_or(robot.servo.velocity_feedforward);
    servo->reject_unknown("", {"kind", "position_gain", "motor_time_constant", "velocity_feedforward"});
  }
  if (auto sensor = root.table("sensor")) {
    robot.sensor_noise = sensor->optional_number("noise").value_or(robot.sensor_noise);
    sensor->reject_unknown("", {"noise"});
  }
  read_settling(root, robot.settling);
}

RobotModel read_robot(TomlReader& root) {
  RobotModel robot;
  read_servo_and_settling(root, robot);
  if (root.has("mode")) {
    robot.modes.clear();
    const auto modes = root.tables("mode");
    for (TomlReader mode : modes) {
      ArmMode m;
      m.frequency = mode.number("frequency");
      m.damping = mode.number("damping");
      m.gain = mode.number("gain");
      m.inertia_ratio = mode.optional_number("inertia_ratio").value_or(m.inertia_ratio);
      mode.reject_unknown("", {"frequency", "damping", "gain", "inertia_ratio"});
      robot.modes.push_back(m);
    }
  }
  if (auto wafer = root.table("wafer")) {
    Wafer w;
    w.friction_coefficient = wafer->number("friction_coefficient");
    w.mass = wafer->number("mass");
    w.tilt_accel_deg = wafer->optional_number("tilt_accel_deg").value_or(0.0);
    w.tilt_decel_deg = wafer->optional_number("tilt_decel_deg").value_or(0.0);
    w.drag = wafer->optional_number("drag").value_or(0.0);
    wafer->reject_unknown("", {"friction_coefficient", "mass", "tilt_accel_deg", "tilt_decel_deg", "drag"});
    robot.wafer = w;
  }
  root.reject_unknown("in a robot file", {"rate", "servo", "mode", "sensor", "settling", "wafer"});
  robot.validate();
  return robot;
}

RobotModel parse_robot_spec(std::string_view toml_text, std::string_view source) {
  return read_toml(toml_text, source, [](TomlReader& root) { return read_robot(root); });
}

RobotModel load_robot_spec(const std::filesystem::path& path) {
  return parse_robot_spec(read_text_file(path), path.string());
}

}  // namespace takt

namespace takt {

std::string format_robot_spec(const RobotModel& robot, std::string_view prefix) {
  const std::string p(prefix);
  std::string out;
  if (!p.empty()) out.append("[").append(p, 0, p.size() - 1).append("]\n");
  out += "rate = " + format_number(robot.rate) + "\n";
  out += "[" + p + "servo]\nkind = \"" +
         std::string(robot.servo.kind == ServoModel::Kind::kIdeal ? "ideal" : "p") + "\"\n";
  out += "position_gain = " + format_number(robot.servo.position_gain) + "\n";
  out += "motor_time_constant = " + format_number(robot.servo.motor_time_constant) + "\n";
  out += "velocity_feedforward = " + format_number(robot.servo.velocity_feedforward) + "\n";
  for (const ArmMode& m : robot.modes) {
    out += "[[" + p + "mode]]\nfrequency = " + format_number(m.frequency) +
           "\ndamping = " + format_number(m.damping) + "\ngain = " + format_number(m.gain) + "\n";
    // Written only where it is set: a stiff transmission's file reads as before.
    if (m.inertia_ratio != 0.0) out += "inertia_ratio = " + format_number(m.inertia_ratio) + "\n";
  }
  out += "[" + p + "sensor]\nnoise = " + format_number(robot.sensor_noise) + "\n";
  out += "[" + p + "settling]\nband = " + format_number(robot.settling.band) +
         "\nwindow = " + format_number(robot.settling.window) +
         "\nrepeats = " + std::to_string(robot.settling.repeats) +
         "\nseed = " + std::to_string(robot.settling.seed) + "\n";
  if (robot.wafer) {
    const Wafer& w = *robot.wafer;
    out += "[" + p + "wafer]\nfriction_coefficient = " + format_number(w.friction_coefficient) +
           "\nmass = " + format_number(w.mass) + "\ntilt_accel_deg = " + format_number(w.tilt_accel_deg) +
           "\ntilt_decel_deg = " + format_number(w.tilt_decel_deg) + "\ndrag = " + format_number(w.drag) +
           "\n";
  }
  return out;
}

}  // namespace takt
