#include "takt/spec/cell_file.hpp"

#include "takt/error.hpp"
#include "takt/io/toml_reader.hpp"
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
  auto axes = robot.table("axis");
  if (!axes) throw InputError(robot.field("axis") + " is missing (the drive limits of r, theta and z)");
  for (const Axis a : kAllAxes) {
    auto axis = axes->table(to_string(a));
    if (!axis)
      throw InputError(axes->field(to_string(a)) + " is missing (a [" + axes->field(to_string(a)) +
                       ".limits] table is required)");
    cell.limits[a] = read_limits(*axis, "a drive", true);
    axis->reject_unknown("", {"limits"});
  }
  axes->reject_unknown("(an axis of a polar robot)", {"r", "theta", "z"});
  cell.arm.modes.clear();
  for (TomlReader mode : robot.tables("mode")) cell.arm.modes.push_back(read_mode(mode));
  robot.reject_unknown("in a cell's [robot]",
                       {"rate", "servo", "sensor", "settling", "home_radius", "theta_range", "axis", "mode"});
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
  t.reject_unknown("", {"name", "theta", "radius", "clearance", "z", "stroke", "process_time"});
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

std::string station_table(const Station& s) {
  std::string name;
  for (const char c : s.name) name += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return "[[station]]\nname = \"" + name + "\"\ntheta = " + format_number(s.theta) +
         "\nradius = " + format_number(s.radius) + "\nclearance = " + format_number(s.clearance) +
         "\nz = " + format_number(s.z) + "\nstroke = " + format_number(s.stroke) +
         "\nprocess_time = " + format_number(s.process_time) + "\n";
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
  for (const Axis a : kAllAxes)
    out += format_limits_table("robot.axis." + std::string(to_string(a)) + ".limits", cell.limits[a], true);
  for (const ArmModeSpec& m : cell.arm.modes) out += mode_table(m);
  out += "[wafer]\nfriction_coefficient = " + format_number(cell.wafer.friction_coefficient) +
         "\nsafety_factor = " + format_number(cell.wafer.safety_factor) + "\n";
  for (const Station& s : cell.stations) out += station_table(s);
  return out;
}

}  // namespace takt
