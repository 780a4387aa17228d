#include "takt/sim/arm_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "takt/error.hpp"

namespace takt {

double FrequencyCurve::at(double r) const {
  if (r <= points.front().first) return points.front().second;
  if (r >= points.back().first) return points.back().second;
  const auto after =
      std::upper_bound(points.begin(), points.end(), r,
                       [](double x, const std::pair<double, double>& p) { return x < p.first; });
  const auto before = after - 1;
  const double share = (r - before->first) / (after->first - before->first);
  return before->second + share * (after->second - before->second);
}

double FrequencyCurve::lowest() const {
  return std::min_element(points.begin(), points.end(), [](auto& a, auto& b) { return a.second < b.second; })
      ->second;
}

double FrequencyCurve::highest() const {
  return std::max_element(points.begin(), points.end(), [](auto& a, auto& b) { return a.second < b.second; })
      ->second;
}

void ArmModel::validate() const {
  // The servo, sensor and settling keys are a robot's; its checks apply to every mode at its extremes.
  RobotModel robot{
      .rate = rate, .servo = servo, .modes = {}, .sensor_noise = sensor_noise, .settling = settling};
  if (modes.empty()) throw InputError("mode: at least one [[mode]] is required");
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const ArmModeSpec& m = modes[i];
    const std::string at = "mode[" + std::to_string(i) + "].frequency";
    if (m.frequency.points.empty()) throw InputError(at + " must give one frequency or (r, f) pairs");
    for (std::size_t k = 0; k < m.frequency.points.size(); ++k) {
      const double r = m.frequency.points[k].first;
      if (!(std::isfinite(r) && r >= 0.0))
        throw InputError(at + ": radius " + format_number(r) + " must be a finite number >= 0 mm");
      if (k > 0 && !(r > m.frequency.points[k - 1].first))
        throw InputError(at + ": the radii must increase (" + format_number(r) + " after " +
                         format_number(m.frequency.points[k - 1].first) + ")");
    }
    robot.modes.push_back({m.frequency.lowest(), m.damping, m.gain});
    robot.modes.push_back({m.frequency.highest(), m.damping, m.gain});
  }
  try {
    robot.validate();
  } catch (const InputError& e) {
    // The robot's mode[k] is the arm's mode[k / 2] at its lowest or highest frequency.
    std::string what = e.what();
    if (what.starts_with("mode[")) {
      const std::size_t close = what.find(']');
      what = "mode[" + std::to_string(std::stoul(what.substr(5, close - 5)) / 2) + what.substr(close);
    }
    throw InputError(what);
  }
}

ArmModel arm_of(const RobotModel& robot, Direction direction) {
  ArmModel arm{.rate = robot.rate,
               .servo = robot.servo,
               .modes = {},
               .sensor_noise = robot.sensor_noise,
               .settling = robot.settling};
  for (std::size_t i = 0; i < robot.modes.size(); ++i) {
    const ArmMode& m = robot.modes[i];
    // The arm's modes follow its extension, driven by the axes' acceleration; none loads its axis.
    if (m.inertia_ratio != 0.0)
      throw InputError("mode[" + std::to_string(i) +
                       "].inertia_ratio: the arm model has stiff transmissions only");
    arm.modes.push_back({direction, direction, FrequencyCurve{{{0.0, m.frequency}}}, m.damping, m.gain});
  }
  return arm;
}

}  // namespace takt
