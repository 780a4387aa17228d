#include "takt/cell/cell.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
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
  if (s.max_wait)
    require(std::isfinite(*s.max_wait) && *s.max_wait >= 0.0, at + ".max_wait", "a finite number >= 0 s",
            *s.max_wait);
  require(std::isfinite(s.valve_time) && s.valve_time >= 0.0, at + ".valve_time", "a finite number >= 0 s",
          s.valve_time);
}

// Stations of one step are identical chambers: the same process, residency limit and valve; a step's
// name names no station of another step (a route's entry means one thing).
void validate_steps(const std::vector<Station>& stations) {
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const Station& s = stations[i];
    const std::string at = "station[" + std::to_string(i) + "]";
    for (std::size_t j = 0; j < i; ++j) {
      const Station& first = stations[j];
      if (first.name == s.step_name() && first.step_name() != s.step_name())
        throw InputError(at + ".step '" + s.step_name() + "' is the name of station[" + std::to_string(j) +
                         "], which serves step '" + first.step_name() + "'");
      if (s.name == first.step_name() && first.step_name() != s.step_name())
        throw InputError(at + ".name '" + s.name + "' is the step station[" + std::to_string(j) + "] serves");
      if (first.step_name() != s.step_name()) continue;
      const auto differs = [&](std::string_view key) {
        return InputError(at + "." + std::string(key) + " differs from station[" + std::to_string(j) +
                          "]'s: stations of step '" + s.step_name() + "' are identical chambers");
      };
      if (s.process_time != first.process_time) throw differs("process_time");
      if (s.max_wait != first.max_wait) throw differs("max_wait");
      if (s.valve_time != first.valve_time) throw differs("valve_time");
      break;
    }
  }
}

// The arm reaches r with its fold within the workspace (docs/method.md §19).
void require_reach(const Kinematics& k, double r, const std::string& field) {
  require(k.reaches(r), field,
          "within the " + std::string(to_string(k.kind())) + " arm's reach (" +
              format_number(k.folded_radius()) + ", " + format_number(k.reach()) +
              "] mm at kinematics.fold_limit = " + format_number(k.geometry().fold_limit) + " rad",
          r);
}

// Two blades, A then B, each stacked (angle 0) or back to back (π) with a finite height; on a polar
// robot only (docs/cell-spec.md, "Blades").
void validate_blades(const std::vector<Blade>& blades, const Kinematics& kinematics) {
  if (blades.empty()) return;
  if (blades.size() != kBlades)
    throw InputError("robot.blade: a dual-blade robot has two [[robot.blade]] tables, A and B (got " +
                     std::to_string(blades.size()) + ")");
  for (std::size_t i = 0; i < blades.size(); ++i) {
    const std::string at = "robot.blade[" + std::to_string(i) + "]";
    const Blade& b = blades[i];
    if (b.name != kBladeNames[i])
      throw InputError(at + ".name must be \"" + std::string(kBladeNames[i]) + "\" (got \"" + b.name + "\")");
    const bool stacked = std::abs(b.angle) <= kBladeAngleTolerance;
    const bool opposite = std::abs(b.angle - std::numbers::pi) <= kBladeAngleTolerance;
    require(std::isfinite(b.angle) && (stacked || opposite), at + ".angle", "0 or π [rad]", b.angle);
    require(std::isfinite(b.height), at + ".height", "a finite number [mm]", b.height);
  }
  if (!kinematics.polar())
    throw InputError(
        "robot.blade: a dual-blade " + std::string(to_string(kinematics.kind())) +
        " arm is not modelled yet (two blades run on a polar robot; docs/cell-spec.md, \"Blades\")");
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
  validate_steps(stations);
  validate_blades(blades, kinematics);
}

std::vector<const Station*> Cell::step(std::string_view name, std::string_view field) const {
  std::vector<const Station*> out;
  std::vector<std::string> steps;
  for (const Station& s : stations) {
    if (s.step_name() == name) out.push_back(&s);
    if (std::find(steps.begin(), steps.end(), s.step_name()) == steps.end()) steps.push_back(s.step_name());
  }
  if (!out.empty()) return out;
  for (const Station& s : stations) {
    if (s.name == name)
      throw InputError(std::string(field) + ": '" + s.name + "' is a station of step '" + s.step_name() +
                       "': a route names steps");
  }
  std::string known;
  for (const std::string& s : steps) known += (known.empty() ? "" : ", ") + s;
  throw InputError(std::string(field) + ": no step '" + std::string(name) + "' (steps: " + known + ")");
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
