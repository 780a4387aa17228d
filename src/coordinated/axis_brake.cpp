#include "takt/coordinated/axis_brake.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "takt/physics/wafer_acceleration.hpp"

namespace takt {

JerkTrajectory axis_brake(const State& from, const MotionLimits& limits) {
  const double j = std::max(limits.jerk, limits.decel_jerk), d = limits.deceleration;
  // Seen from the side the velocity must come down from: bringing the acceleration to zero at full
  // jerk alone would leave the velocity at v + a·|a|/(2j), which must still fall to 0.
  const double sign =
      from.velocity + from.acceleration * std::abs(from.acceleration) / (2 * j) >= 0.0 ? 1.0 : -1.0;
  const double v = sign * from.velocity, a = sign * from.acceleration;
  // Down at full jerk to a peak deceleration −p, held at −d when p would pass it, back to zero:
  // v + (a² − 2p²)/(2j) − d·hold = 0.
  double peak = std::sqrt(std::max(0.0, j * v + 0.5 * a * a));
  double hold = 0.0;
  if (peak > d) {
    peak = d;
    hold = (v + (0.5 * a * a - d * d) / j) / d;
  }
  const double first = (a + peak) / j;  // from a down to −peak (a start already below −d rises to it)
  const std::array<JerkPhase, 3> phases{{{std::abs(first), first >= 0 ? -sign * j : sign * j},
                                         {std::max(hold, 0.0), 0.0},
                                         {peak / j, sign * j}}};
  const std::array<double, 3> entry{std::numeric_limits<double>::quiet_NaN(), -sign * peak, -sign * peak};
  return {from, phases, 0, entry};
}

MoveState AxisBrakes::at(double t) const {
  PerAxis<State> s;
  for (const Axis a : kAllAxes) s[a] = axes[a].at(t);
  return move_state_of(s);
}

AxisBrakes axis_brakes(const Path& path, double at, const StopLimits& limits) {
  require_stop_request(path, at, limits);
  AxisBrakes out;
  out.wafer = path.wafer();
  const MoveState now = path.at(at);
  for (const Axis a : kAllAxes) {
    const State& s = now.axes[a];
    if (path.segments(a).empty() || (s.velocity == 0.0 && s.acceleration == 0.0)) {
      out.axes[a] = JerkTrajectory(State{s.position, 0.0, 0.0, 0.0}, {}, 0);
      continue;
    }
    out.axes[a] = axis_brake(s, *limits[a]);
    out.duration = std::max(out.duration, out.axes[a].duration());
  }
  return out;
}

double axis_brakes_min_slip_margin(const AxisBrakes& brakes, double rate) {
  std::vector<double> times;
  for (long long k = 0;; ++k) {
    const double t = double(k) / rate;
    if (!(t < brakes.duration)) break;
    times.push_back(t);
  }
  for (const Axis a : kAllAxes) {
    double edge = 0.0;
    for (const JerkPhase& p : brakes.axes[a].phases()) times.push_back(edge += p.duration);
  }
  times.push_back(brakes.duration);
  double least = std::numeric_limits<double>::infinity();
  const SlipCondition& w = brakes.wafer;
  for (const double t : times) {
    const MoveState s = brakes.at(t);
    least = std::min(least, slip_margin(w.friction_coefficient, w.gravity, s.axes[Axis::kZ].acceleration,
                                        s.wafer.magnitude()));
  }
  return least;
}

}  // namespace takt
