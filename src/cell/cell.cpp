#include "takt/cell/cell.hpp"

#include <cmath>
#include <set>

#include "takt/error.hpp"

namespace takt {
namespace {

void require(bool ok, const std::string& field, const std::string& rule, double value) {
  if (!ok) throw InputError(field + " must be " + rule + " (got " + format_number(value) + ")");
}

void validate_limits(const MotionLimits& l, const std::string& field) {
  for (const auto& [value, key] : {std::pair{l.velocity, "velocity"},
                                   {l.acceleration, "acceleration"},
                                   {l.deceleration, "deceleration"},
                                   {l.jerk, "jerk"},
                                   {l.decel_jerk, "decel_jerk"}})
    require(std::isfinite(value) && value > 0.0, field + "." + key, "a finite number > 0", value);
}

void validate_station(const Station& s, const std::string& at, double home_radius) {
  require(std::isfinite(s.theta), at + ".theta", "a finite number [rad]", s.theta);
  require(std::isfinite(s.radius) && s.radius >= home_radius, at + ".radius",
          "a finite number >= robot.home_radius = " + format_number(home_radius), s.radius);
  require(std::isfinite(s.clearance) && s.clearance >= home_radius && s.clearance <= s.radius,
          at + ".clearance",
          "within [robot.home_radius, radius] = [" + format_number(home_radius) + ", " +
              format_number(s.radius) + "]",
          s.clearance);
  require(std::isfinite(s.z), at + ".z", "a finite number [mm]", s.z);
  require(std::isfinite(s.stroke) && s.stroke >= 0.0, at + ".stroke", "a finite number >= 0 mm", s.stroke);
  require(std::isfinite(s.process_time) && s.process_time >= 0.0, at + ".process_time",
          "a finite number >= 0 s", s.process_time);
}

// The arm reaches r with its fold within the workspace (docs/method.md §19).
void require_reach(const Kinematics& k, double r, const std::string& field) {
  require(k.reaches(r), field,
          "within the " + std::string(to_string(k.kind())) + " arm's reach (" +
              format_number(k.folded_radius()) + ", " + format_number(k.reach()) +
              "] mm at kinematics.fold_limit = " + format_number(k.geometry().fold_limit) + " rad",
          r);
}

}  // namespace

void Cell::validate() const {
  try {
    arm.validate();
  } catch (const InputError& e) {
    throw InputError(std::string("robot.") + e.what());
  }
  require(std::isfinite(home_radius) && home_radius >= 0.0, "robot.home_radius", "a finite number >= 0 mm",
          home_radius);
  for (const Axis a : kAllAxes) {
    if (kinematics.polar() || a == Axis::kZ)
      validate_limits(limits[a], "robot.axis." + std::string(to_string(a)) + ".limits");
  }
  if (!kinematics.polar()) {
    for (std::size_t m = 0; m < kMotors; ++m)
      validate_limits(motor_limits[m], "robot.motor." + std::to_string(m + 1) + ".limits");
    require_reach(kinematics, home_radius, "robot.home_radius");
  }
  if (theta_range) {
    const auto [lo, hi] = *theta_range;
    require(std::isfinite(lo) && std::isfinite(hi) && lo < hi, "robot.theta_range",
            "two finite angles lo < hi [rad]", hi - lo);
  }
  validate_ends(MoveSpec{{}, {}, Sync::kNone, wafer, {}});
  if (stations.size() < 2) throw InputError("station: a cell needs at least two [[station]] tables");
  std::set<std::string, std::less<>> names;
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const std::string at = "station[" + std::to_string(i) + "]";
    if (stations[i].name.empty()) throw InputError(at + ".name must not be empty");
    if (!names.insert(stations[i].name).second)
      throw InputError(at + ".name '" + stations[i].name + "' names another station too");
    validate_station(stations[i], at, home_radius);
    if (!kinematics.polar()) require_reach(kinematics, stations[i].radius, at + ".radius");
  }
}

const Station& Cell::station(std::string_view name, std::string_view field) const {
  std::string known;
  for (const Station& s : stations) {
    if (s.name == name) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw InputError(std::string(field) + ": no station '" + std::string(name) + "' (stations: " + known + ")");
}

}  // namespace takt
