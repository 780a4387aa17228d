#include "takt/cell/transfer_leg.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "takt/error.hpp"
#include "takt/math/bisection.hpp"

namespace takt {
namespace {

constexpr double kTurn = 2.0 * std::numbers::pi;
// Turns within this of half a revolution are ties (the stations' angles are given in decimals).
constexpr double kTieAngle = 1e-9;
// Positions within this of a rule's value keep it (rounding of the path's evaluation) [mm, rad].
constexpr double kRuleTolerance = 1e-9;
// Halvings of a clearance crossing's bracket (a tick of the arm's rate) down to the double's ulp.
constexpr int kClearanceHalvings = 64;

// The first value of `angle` + 2πn at or above `lo`.
double first_at_or_above(double angle, double lo) {
  return angle + kTurn * std::ceil((lo - angle) / kTurn);
}

double start_angle(const Cell& cell, const Station& from, std::optional<double> given) {
  if (given) return *given;
  if (!cell.theta_range) return from.theta;
  return first_at_or_above(from.theta, (*cell.theta_range)[0]);
}

double target_angle(const Cell& cell, const Station& to, double start, std::string_view field) {
  if (!cell.theta_range) {
    double turn = std::remainder(to.theta - start, kTurn);
    if (std::abs(std::abs(turn) - std::numbers::pi) < kTieAngle) turn = std::numbers::pi;
    return start + turn;
  }
  const auto [lo, hi] = *cell.theta_range;
  if (start < lo - kRuleTolerance || start > hi + kRuleTolerance)
    throw InputError(std::string(field) + ": θ = " + format_number(start) +
                     " lies outside robot.theta_range");
  // Every value of to.theta within the range; the shortest turn, a tie positive.
  std::optional<double> best;
  for (double t = first_at_or_above(to.theta, lo); t <= hi; t += kTurn) {
    if (!best || std::abs(t - start) < std::abs(*best - start) - kTieAngle) best = t;
  }
  if (!best)
    throw InputError(std::string(field) + ": robot.theta_range holds no angle of station '" + to.name + "'");
  return *best;
}

// The stations whose angle lies strictly between the leg's start and target angles.
std::vector<Station> passed_stations(const Cell& cell, const TransferLeg& leg) {
  const double lo = std::min(leg.start[Axis::kTheta], leg.theta_target);
  const double hi = std::max(leg.start[Axis::kTheta], leg.theta_target);
  std::vector<Station> out;
  for (const Station& s : cell.stations) {
    if (s.name == leg.from.name || s.name == leg.to.name) continue;
    const double first = first_at_or_above(s.theta, lo);
    if (first > lo + kTieAngle && first < hi - kTieAngle) out.push_back(s);
  }
  return out;
}

}  // namespace

PolarPoint TransferLeg::end() const {
  PolarPoint p;
  p[Axis::kR] = to.radius;
  p[Axis::kTheta] = theta_target;
  p[Axis::kZ] = z_final;
  return p;
}

TransferLeg plan_leg(const Cell& cell, const Station& from, const Station& to, bool loaded,
                     std::optional<double> theta_start, std::string_view field) {
  if (from.name == to.name)
    throw InputError(std::string(field) + ": the leg's stations must differ (both are '" + from.name + "')");
  TransferLeg leg;
  leg.from = from;
  leg.to = to;
  leg.loaded = loaded;
  leg.start[Axis::kR] = from.radius;
  leg.start[Axis::kTheta] = start_angle(cell, from, theta_start);
  leg.start[Axis::kZ] = loaded ? from.z + from.stroke : from.z;
  leg.theta_target = target_angle(cell, to, leg.start[Axis::kTheta], field);
  leg.z_clear = loaded ? to.z + to.stroke : to.z;
  leg.z_final = loaded ? to.z : to.z + to.stroke;
  leg.passed = passed_stations(cell, leg);
  leg.deepest_clearance = std::min(from.clearance, to.clearance);
  for (const Station& s : leg.passed) leg.deepest_clearance = std::min(leg.deepest_clearance, s.clearance);
  return leg;
}

namespace {

// The times a check looks at: the arm's ticks and every segment's ends.
std::vector<double> check_times(const Path& path, double rate) {
  std::vector<double> t;
  const auto ticks = static_cast<long long>(std::ceil(path.duration() * rate));
  for (long long k = 0; k <= ticks; ++k) t.push_back(std::min(path.duration(), double(k) / rate));
  for (const Axis a : kAllAxes) {
    for (const AxisMotion& m : path.segments(a)) {
      t.push_back(m.start_time);
      t.push_back(std::min(path.duration(), m.start_time + m.profile.duration()));
    }
  }
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

bool near(double a, double b) {
  return std::abs(a - b) <= kRuleTolerance * std::max(1.0, std::abs(b));
}

std::string at_time(double t, double r) {
  return " at t = " + format_number(t) + " s, r = " + format_number(r) + " mm";
}

// The final stroke's start: the last z segment when it ends at z_final and the leg has a stroke.
double stroke_start(const Path& path, const TransferLeg& leg) {
  const auto z = path.segments(Axis::kZ);
  if (!leg.has_stroke() || z.empty()) return path.duration();
  return z.back().start_time;
}

// The instant within [lo, hi] where r crosses `radius`, `inside_at_lo` telling which side lo is on.
double crossing(const Path& path, double radius, double lo, double hi, bool inside_at_lo) {
  const auto lo_side = [&](double t) {
    return (path.axis_at(Axis::kR, t).position <= radius + kRuleTolerance) == inside_at_lo;
  };
  return bisect({lo, hi}, lo_side, kClearanceHalvings, 0.0).hi;
}

}  // namespace

ClearanceCrossings clearance_crossings(const Path& path, const TransferLeg& leg, double rate) {
  ClearanceCrossings out;
  if (leg.from.name == leg.to.name) return out;
  const std::vector<double> t = check_times(path, rate);
  const auto inside = [&](std::size_t i, double clearance) {
    return path.axis_at(Axis::kR, t[i]).position <= clearance + kRuleTolerance;
  };
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!inside(i, leg.from.clearance)) continue;
    out.leaves_from = i == 0 ? t[0] : crossing(path, leg.from.clearance, t[i - 1], t[i], false);
    break;
  }
  for (std::size_t i = t.size(); i-- > 0;) {
    if (!inside(i, leg.to.clearance)) continue;
    out.enters_to = i + 1 == t.size() ? t[i] : crossing(path, leg.to.clearance, t[i], t[i + 1], true);
    break;
  }
  return out;
}

KeepOutCheck check_keep_out(const Path& path, const TransferLeg& leg, const Cell& cell) {
  KeepOutCheck out;
  const std::vector<double> times = check_times(path, cell.arm.rate);
  std::vector<MoveState> states;
  for (const double t : times) states.push_back(path.at(t));
  const auto fail = [&](std::string why) {
    if (out.ok) out.violation = std::move(why);
    out.ok = false;
  };
  const auto r_of = [&](std::size_t i) { return states[i].axes[Axis::kR].position; };
  out.min_radius = r_of(0);
  std::size_t first_clear = times.size(), last_clear = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    out.min_radius = std::min(out.min_radius, r_of(i));
    if (r_of(i) <= leg.from.clearance + kRuleTolerance) first_clear = std::min(first_clear, i);
    if (r_of(i) <= leg.to.clearance + kRuleTolerance) last_clear = i;
  }
  if (out.min_radius < cell.home_radius - kRuleTolerance)
    fail("r = " + format_number(out.min_radius) + " mm goes below robot.home_radius");
  if (first_clear == times.size()) fail("r never reaches the clearance of " + leg.from.name);
  const double stroke = stroke_start(path, leg);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const State& th = states[i].axes[Axis::kTheta];
    const State& z = states[i].axes[Axis::kZ];
    if (i < first_clear &&
        !(near(th.position, leg.start[Axis::kTheta]) && near(z.position, leg.start[Axis::kZ])))
      fail("θ or z moves before r reaches the clearance of " + leg.from.name + at_time(times[i], r_of(i)));
    if (i > last_clear && times[i] < stroke &&
        !(near(th.position, leg.theta_target) && near(z.position, leg.z_clear)))
      fail("θ or z moves after r leaves the clearance of " + leg.to.name + at_time(times[i], r_of(i)));
    if (i == 0) continue;
    const double a = states[i - 1].axes[Axis::kTheta].position, b = th.position;
    for (const Station& s : leg.passed) {
      const double c = first_at_or_above(s.theta, std::min(a, b));
      if (c <= std::max(a, b) && std::max(r_of(i - 1), r_of(i)) > s.clearance + kRuleTolerance)
        fail("θ passes " + s.name + " beyond its clearance" + at_time(times[i], r_of(i)));
    }
  }
  const PolarPoint end = leg.end();
  for (const Axis a : kAllAxes) {
    if (!near(path.start()[a], leg.start[a]))
      fail(std::string(to_string(a)) + " does not start where the leg does");
    if (!near(path.target()[a], end[a])) fail(std::string(to_string(a)) + " does not end where the leg does");
  }
  return out;
}

}  // namespace takt
