#include "takt/spec/cell_file.hpp"

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
#include "takt/io/toml_text.hpp"
#include "takt/spec/move_file.hpp"
#include "takt/spec/profile_file.hpp"
#include "takt/spec/robot_file.hpp"

namespace takt {
namespace {

// A mode's frequency: one number, or an array of (r, f) pairs.
FrequencyCurve read_frequency(TomlReader& mode) {
  if (!mode.holds_array("frequency")) return FrequencyCurve{{{0.0, mode.number("frequency")}}};
  FrequencyCurve curve;
  curve.points.clear();
  for (const std::vector<double>& pair : mode.number_rows("frequency")) {
    if (pair.size() != 2)
      throw InputError(mode.field("frequency") + " must be one number [Hz] or an array of [r, f] pairs");
    curve.points.emplace_back(pair[0], pair[1]);
  }
  return curve;
}

ArmModeSpec read_mode(TomlReader& mode) {
  ArmModeSpec m;
  m.direction = mode.choice("direction", kDirections);
  m.driven_by = mode.has("driven_by") ? mode.choice("driven_by", kDirections) : m.direction;
  m.frequency = read_frequency(mode);
  m.damping = mode.number("damping");
  m.gain = mode.number("gain");
  mode.reject_unknown("", {"direction", "driven_by", "frequency", "damping", "gain"});
  return m;
}

// [robot.kinematics]: absent or kind = "polar" for r and θ as axes; a linkage's dimensions otherwise.
Kinematics read_kinematics(TomlReader& robot) {
  auto k = robot.table("kinematics");
  if (!k) return {};
  const KinematicsKind kind = k->has("kind") ? k->choice("kind", kKinematicsKinds) : KinematicsKind::kPolar;
  if (kind == KinematicsKind::kPolar) {
    k->reject_unknown("(a polar robot has no linkage)", {"kind"});
    return {};
  }
  const ArmGeometry g{.upper_arm = k->number("upper_arm"),
                      .forearm = k->number("forearm"),
                      .hand = k->number("hand"),
                      .pin_offset = k->optional_number("pin_offset").value_or(0.0),
                      .fold_limit = k->number("fold_limit")};
  k->reject_unknown("in [robot.kinematics]",
                    {"kind", "upper_arm", "forearm", "hand", "pin_offset", "fold_limit"});
  try {
    return Kinematics(kind, g);
  } catch (const InputError& e) {
    throw InputError("robot." + std::string(e.what()));
  }
}

// [robot.motor.1.limits] and [robot.motor.2.limits]: velocity, acceleration and jerk, symmetric.
std::array<MotionLimits, kMotors> read_motor_limits(TomlReader& robot) {
  auto motors = robot.table("motor");
  if (!motors)
    throw InputError(
        robot.field("motor") +
        " is missing (a frog-leg or scara arm's drives are its motors: [robot.motor.1.limits] and "
        "[robot.motor.2.limits])");
  std::array<MotionLimits, kMotors> out{};
  for (std::size_t m = 0; m < kMotors; ++m) {
    const std::string name = std::to_string(m + 1);
    auto motor = motors->table(name);
    auto limits = motor ? motor->table("limits") : std::nullopt;
    if (!limits) throw InputError(motors->field(name) + ".limits is missing (velocity, acceleration, jerk)");
    MotionLimits& l = out[m];
    l.velocity = limits->number("velocity");
    l.acceleration = l.deceleration = limits->number("acceleration");
    l.jerk = l.decel_jerk = limits->number("jerk");
    limits->reject_unknown("(a motor's limits hold both ways: velocity, acceleration, jerk)",
                           {"velocity", "acceleration", "jerk"});
    motor->reject_unknown("", {"limits"});
  }
  motors->reject_unknown("(motors 1 and 2)", {"1", "2"});
  return out;
}

// The drive limits: r, θ and z as axes on a polar robot; z and the two motors on a linkage.
void read_drive_limits(TomlReader& robot, Cell& cell) {
  const bool polar = cell.kinematics.polar();
  if (polar && robot.has("motor"))
    throw InputError(
        robot.field("motor") +
        " is for frog-leg and scara arms (a polar robot's drives are its axes: [robot.axis.r.limits], "
        "[robot.axis.theta.limits])");
  if (!polar) cell.motor_limits = read_motor_limits(robot);
  auto axes = robot.table("axis");
  if (!axes) throw InputError(robot.field("axis") + " is missing (the drive limits of r, theta and z)");
  for (const Axis a : kAllAxes) {
    auto axis = axes->table(to_string(a));
    if (!polar && a != Axis::kZ) {
      if (axis)
        throw InputError(
            axes->field(to_string(a)) + " is not a drive of a " +
            std::string(to_string(cell.kinematics.kind())) +
            " arm: its motors rule r and theta ([robot.motor.1.limits], [robot.motor.2.limits])");
      continue;
    }
    if (!axis)
      throw InputError(axes->field(to_string(a)) + " is missing (a [" + axes->field(to_string(a)) +
                       ".limits] table is required)");
    cell.limits[a] = read_limits(*axis, "a drive", true);
    axis->reject_unknown("", {"limits"});
  }
  axes->reject_unknown(polar ? "(an axis of a polar robot)" : "(a linkage's lift)", {"r", "theta", "z"});
}

void read_robot_table(TomlReader& robot, Cell& cell) {
  RobotModel servo_and_settling;
  read_servo_and_settling(robot, servo_and_settling);
  cell.arm.rate = servo_and_settling.rate;
  cell.arm.servo = servo_and_settling.servo;
  cell.arm.sensor_noise = servo_and_settling.sensor_noise;
  cell.arm.settling = servo_and_settling.settling;
  cell.home_radius = robot.number("home_radius");
  if (robot.has("theta_range")) {
    const std::vector<double> range = robot.numbers("theta_range");
    if (range.size() != 2) throw InputError(robot.field("theta_range") + " must be [lo, hi] [rad]");
    cell.theta_range = std::array<double, 2>{range[0], range[1]};
  }
  cell.kinematics = read_kinematics(robot);
  read_drive_limits(robot, cell);
  cell.arm.modes.clear();
  for (TomlReader mode : robot.tables("mode")) cell.arm.modes.push_back(read_mode(mode));
  for (TomlReader blade : robot.has("blade") ? robot.tables("blade") : std::vector<TomlReader>{}) {
    Blade b;
    b.name = blade.string("name");
    b.angle = blade.optional_number("angle").value_or(0.0);
    b.height = blade.optional_number("height").value_or(0.0);
    blade.reject_unknown("", {"name", "angle", "height"});
    cell.blades.push_back(b);
  }
  robot.reject_unknown("in a cell's [robot]",
                       {"rate", "servo", "sensor", "settling", "home_radius", "theta_range", "kinematics",
                        "motor", "axis", "mode", "blade"});
}

Station read_station(TomlReader& t) {
  Station s;
  s.name = t.string("name");
  s.theta = t.number("theta");
  s.radius = t.number("radius");
  s.clearance = t.number("clearance");
  s.z = t.optional_number("z").value_or(0.0);
  s.stroke = t.optional_number("stroke").value_or(0.0);
  s.process_time = t.optional_number("process_time").value_or(0.0);
  s.step = t.has("step") ? t.string("step") : s.name;
  s.max_wait = t.optional_number("max_wait");
  s.valve_time = t.optional_number("valve_time").value_or(0.0);
  t.reject_unknown("", {"name", "theta", "radius", "clearance", "z", "stroke", "process_time", "step",
                        "max_wait", "valve_time"});
  return s;
}

Cell read_cell_root(TomlReader& root) {
  if (root.string("kind") != "cell") throw InputError("kind must be \"cell\"");
  Cell cell;
  auto robot = root.table("robot");
  if (!robot) throw InputError("robot is missing (a [robot] table is required)");
  read_robot_table(*robot, cell);
  cell.wafer = read_slip_condition(root);
  for (TomlReader station : root.tables("station")) cell.stations.push_back(read_station(station));
  root.reject_unknown("in a cell file", {"kind", "robot", "wafer", "station"});
  cell.validate();
  return cell;
}

}  // namespace

Cell read_cell_spec(const toml::table& table, std::string_view source) {
  try {
    TomlReader root(table, "");
    return read_cell_root(root);
  } catch (const InputError& e) {
    throw InputError(std::string(source) + ": " + e.what());
  }
}

Cell parse_cell_spec(std::string_view toml_text, std::string_view source) {
  return read_cell_spec(parse_toml(toml_text, source), source);
}

Cell load_cell(const std::filesystem::path& path) {
  return parse_cell_spec(read_text_file(path), path.string());
}

}  // namespace takt

namespace takt {

Cell default_cell() {
  return parse_cell_spec(default_cell_text(), "built-in cell");
}

Cell default_linkage_cell() {
  return parse_cell_spec(default_linkage_cell_text(), "built-in frog-leg cell");
}

Cell default_cluster_cell() {
  return parse_cell_spec(default_cluster_cell_text(), "built-in cluster tool");
}

namespace {

std::string mode_table(const ArmModeSpec& m) {
  std::string out = "[[robot.mode]]\ndirection = \"" + std::string(to_string(m.direction)) +
                    "\"\ndriven_by = \"" + std::string(to_string(m.driven_by)) + "\"\nfrequency = ";
  if (m.frequency.constant()) {
    out += format_number(m.frequency.points.front().second);
  } else {
    out += "[";
    for (std::size_t i = 0; i < m.frequency.points.size(); ++i)
      out += std::string(i ? ", " : "") + "[" + format_number(m.frequency.points[i].first) + ", " +
             format_number(m.frequency.points[i].second) + "]";
    out += "]";
  }
  return out + "\ndamping = " + format_number(m.damping) + "\ngain = " + format_number(m.gain) + "\n";
}

// [robot.kinematics] and the motors' limits of a linkage; nothing for a polar robot.
std::string kinematics_tables(const Cell& cell) {
  if (cell.kinematics.polar()) return {};
  const ArmGeometry& g = cell.kinematics.geometry();
  std::string out = "[robot.kinematics]\nkind = \"" + std::string(to_string(cell.kinematics.kind())) +
                    "\"\nupper_arm = " + format_number(g.upper_arm) +
                    "\nforearm = " + format_number(g.forearm) + "\nhand = " + format_number(g.hand) +
                    "\npin_offset = " + format_number(g.pin_offset) +
                    "\nfold_limit = " + format_number(g.fold_limit) + "\n";
  for (std::size_t m = 0; m < kMotors; ++m) {
    const MotionLimits& l = cell.motor_limits[m];
    out += "[robot.motor." + std::to_string(m + 1) + ".limits]\nvelocity = " + format_number(l.velocity) +
           "\nacceleration = " + format_number(l.acceleration) + "\njerk = " + format_number(l.jerk) + "\n";
  }
  return out;
}

std::string station_table(const Station& s) {
  return "[[station]]\nname = " + toml_string(s.name) + "\ntheta = " + format_number(s.theta) +
         "\nradius = " + format_number(s.radius) + "\nclearance = " + format_number(s.clearance) +
         "\nz = " + format_number(s.z) + "\nstroke = " + format_number(s.stroke) +
         "\nprocess_time = " + format_number(s.process_time) + "\n" +
         (s.step_name() == s.name ? "" : "step = " + toml_string(s.step_name()) + "\n") +
         (s.max_wait ? "max_wait = " + format_number(*s.max_wait) + "\n" : "") +
         (s.valve_time > 0.0 ? "valve_time = " + format_number(s.valve_time) + "\n" : "");
}

}  // namespace

std::string format_cell_spec(const Cell& cell, std::string_view comment) {
  std::string out;
  if (!comment.empty()) out += "# " + std::string(comment) + "\n";
  out += "kind = \"cell\"\n";
  // The robot file's writer gives [robot] with its rate, then servo, sensor and settling (no modes:
  // the arm's are written below); the cell's own [robot] keys go in after the rate.
  const RobotModel robot{.rate = cell.arm.rate,
                         .servo = cell.arm.servo,
                         .modes = {},
                         .sensor_noise = cell.arm.sensor_noise,
                         .settling = cell.arm.settling};
  std::string keys = "home_radius = " + format_number(cell.home_radius) + "\n";
  if (cell.theta_range)
    keys += "theta_range = [" + format_number((*cell.theta_range)[0]) + ", " +
            format_number((*cell.theta_range)[1]) + "]\n";
  std::string robot_tables = format_robot_spec(robot, "robot.");
  robot_tables.insert(robot_tables.find("[robot.servo]"), keys);
  out += robot_tables;
  out += kinematics_tables(cell);
  for (const Axis a : kAllAxes) {
    if (cell.kinematics.polar() || a == Axis::kZ)
      out += format_limits_table("robot.axis." + std::string(to_string(a)) + ".limits", cell.limits[a], true);
  }
  for (const ArmModeSpec& m : cell.arm.modes) out += mode_table(m);
  for (const Blade& b : cell.blades)
    out += "[[robot.blade]]\nname = " + toml_string(b.name) + "\nangle = " + format_number(b.angle) +
           "\nheight = " + format_number(b.height) + "\n";
  out += "[wafer]\nfriction_coefficient = " + format_number(cell.wafer.friction_coefficient) +
         "\nsafety_factor = " + format_number(cell.wafer.safety_factor) + "\n";
  for (const Station& s : cell.stations) out += station_table(s);
  return out;
}

}  // namespace takt
