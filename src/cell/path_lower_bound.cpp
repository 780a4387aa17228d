#include "takt/cell/path_lower_bound.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "takt/coordinated/motor_extremes.hpp"
#include "takt/error.hpp"
#include "takt/physics/wafer_acceleration.hpp"

namespace takt {
namespace {

constexpr std::size_t kFirstIntervals = 256;
constexpr std::size_t kFinestIntervals = std::size_t(1) << 17;
// The pace is capped at this many times the path's own (where the path stands still, any pace keeps
// the limits): what passes a stretch that fast costs a thousandth of its own time.
constexpr double kFastestPace = 1000.0;
constexpr int kPaceHalvings = 64;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A drive's first and second derivatives along the path (per unit of s) and its limits.
struct DriveAlong {
  double first = 0.0, second = 0.0;
  double velocity = 0.0, acceleration = 0.0;
};

// What one grid point asks: its drives (two motors, or r and θ; z), the wafer's horizontal
// acceleration as x·per_pace + u·per_rate, and z's.
struct Stage {
  std::array<DriveAlong, 3> drives{};
  std::array<double, 2> per_pace{}, per_rate{};
  double pace_cap = 0.0;  // from the velocity limits
};

struct Span {
  double lo = -kInfinity, hi = kInfinity;
  [[nodiscard]] bool empty() const { return !(lo <= hi); }
  void cut(double a, double b) {
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
};

// The wafer on the blade: friction μ(g + z̈) holds SF·|a| and z̈ ≥ −g/SF.
struct CarriedWafer {
  bool loaded = false;
  SlipCondition slip;
};

std::array<DriveAlong, 3> drives_at(const MoveState& s, const Cell& cell) {
  const State& r = s.axes[Axis::kR];
  const State& th = s.axes[Axis::kTheta];
  const State& z = s.axes[Axis::kZ];
  const JointJets q = cell.kinematics.motor_jets(
      {{r.position, r.velocity, r.acceleration, 0.0}, {th.position, th.velocity, th.acceleration, 0.0}});
  const auto limits = [&](std::size_t m) -> MotionLimits {
    if (cell.kinematics.polar()) return cell.limits[m == 0 ? Axis::kR : Axis::kTheta];
    return cell.motor_limits[m];
  };
  std::array<DriveAlong, 3> out{};
  const std::array<Jet, 2> jets = {q.first, q.second};
  for (std::size_t m = 0; m < 2; ++m) {
    const MotionLimits l = limits(m);
    out[m] = {jets[m][1], jets[m][2], l.velocity, std::max(l.acceleration, l.deceleration)};
  }
  const MotionLimits& lz = cell.limits[Axis::kZ];
  out[2] = {z.velocity, z.acceleration, lz.velocity, std::max(lz.acceleration, lz.deceleration)};
  return out;
}

Stage stage_at(const MoveState& s, const Cell& cell) {
  Stage out;
  out.drives = drives_at(s, cell);
  const State& r = s.axes[Axis::kR];
  const State& th = s.axes[Axis::kTheta];
  // With ṡ² = x and s̈ = u: ṙ = r′ṡ, r̈ = r″x + r′u, θ̇² = θ′²x, θ̈ = θ″x + θ′u, ṙθ̇ = r′θ′x.
  const WaferAcceleration pace =
      wafer_acceleration({r.position, r.velocity, r.acceleration, th.velocity, th.acceleration});
  const WaferAcceleration rate = wafer_acceleration({r.position, 0.0, r.velocity, 0.0, th.velocity});
  out.per_pace = {pace.radial, pace.tangential};
  out.per_rate = {rate.radial, rate.tangential};
  out.pace_cap = kFastestPace * kFastestPace;
  for (const DriveAlong& d : out.drives) {
    if (d.first != 0.0) out.pace_cap = std::min(out.pace_cap, std::pow(d.velocity / d.first, 2));
  }
  return out;
}

// {u : ‖a + b·u‖ ≤ c + d·u}, an interval (the set is convex): its ends are among the roots of the
// squared equation, each piece between them tested.
Span cone_span(const std::array<double, 2>& a, const std::array<double, 2>& b, double c, double d) {
  const auto inside = [&](double u) { return std::hypot(a[0] + b[0] * u, a[1] + b[1] * u) <= c + d * u; };
  const double qa = b[0] * b[0] + b[1] * b[1] - d * d;
  const double qb = 2.0 * (a[0] * b[0] + a[1] * b[1] - c * d);
  const double qc = a[0] * a[0] + a[1] * a[1] - c * c;
  std::vector<double> ends;
  if (std::abs(qa) > 1e-12 * (b[0] * b[0] + b[1] * b[1] + d * d)) {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
      if (q != 0.0) {
        ends.push_back(q / qa);
        ends.push_back(qc / q);
      } else {
        ends.push_back(0.0);  // b·b − d² ≠ 0 with no linear or constant term: a double root at 0
      }
    }
  } else if (qb != 0.0) {
    ends.push_back(-qc / qb);
  }
  std::sort(ends.begin(), ends.end());
  if (ends.empty()) return inside(0.0) ? Span{} : Span{kInfinity, -kInfinity};
  Span out{kInfinity, -kInfinity};
  const auto take = [&](double lo, double hi, double probe) {
    if (!inside(probe)) return;
    out.lo = std::min(out.lo, lo);
    out.hi = std::max(out.hi, hi);
  };
  const double first = ends.front(), last = ends.back();
  take(-kInfinity, first, first - std::max(1.0, std::abs(first)));
  for (std::size_t i = 0; i + 1 < ends.size(); ++i) take(ends[i], ends[i + 1], 0.5 * (ends[i] + ends[i + 1]));
  take(last, kInfinity, last + std::max(1.0, std::abs(last)));
  return out;
}

// The rates u at pace x the stage allows.
Span allowed_rates(const Stage& s, const CarriedWafer& w, double x) {
  Span out;
  for (const DriveAlong& d : s.drives) {
    const double base = d.second * x;
    if (d.first == 0.0) {
      if (std::abs(base) > d.acceleration) return {kInfinity, -kInfinity};
      continue;
    }
    out.cut((-d.acceleration - base) / d.first, (d.acceleration - base) / d.first);
  }
  if (!w.loaded || out.empty()) return out;
  const DriveAlong& z = s.drives[2];
  const SlipCondition& slip = w.slip;
  // Lift-off: z″x + z′u ≥ −g/SF.
  const double floor = -slip.gravity / slip.safety_factor - z.second * x;
  if (z.first > 0.0) out.lo = std::max(out.lo, floor / z.first);
  if (z.first < 0.0) out.hi = std::min(out.hi, floor / z.first);
  if (z.first == 0.0 && floor > 0.0) return {kInfinity, -kInfinity};
  const double scale = slip.friction_coefficient / slip.safety_factor;
  const Span cone = cone_span({x * s.per_pace[0], x * s.per_pace[1]}, s.per_rate,
                              scale * (slip.gravity + z.second * x), scale * z.first);
  out.lo = std::max(out.lo, cone.lo);
  out.hi = std::min(out.hi, cone.hi);
  return out;
}

// The rates at pace x that bring the next point's pace within [0, next] over an interval of width h.
Span step_rates(const Stage& s, const CarriedWafer& w, double x, double next, double h) {
  Span out = allowed_rates(s, w, x);
  out.cut(-x / (2.0 * h), (next - x) / (2.0 * h));
  return out;
}

// The greatest pace at a stage from which a rate keeps the next pace within [0, next]; the feasible
// paces form an interval from 0 (the set of (x, u) is convex and holds (0, 0)).
double greatest_pace(const Stage& s, const CarriedWafer& w, double next, double h, bool last) {
  const auto feasible = [&](double x) {
    return last ? !allowed_rates(s, w, x).empty() : !step_rates(s, w, x, next, h).empty();
  };
  if (feasible(s.pace_cap)) return s.pace_cap;
  double lo = 0.0, hi = s.pace_cap;
  for (int i = 0; i < kPaceHalvings; ++i) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? lo : hi) = mid;
  }
  return lo;
}

double traversal_time(const std::vector<Stage>& stages, const CarriedWafer& w, double h) {
  const std::size_t n = stages.size() - 1;
  std::vector<double> reachable(n + 1, 0.0);
  reachable[n] = greatest_pace(stages[n], w, 0.0, h, true);
  for (std::size_t i = n; i-- > 0;) reachable[i] = greatest_pace(stages[i], w, reachable[i + 1], h, false);
  double x = reachable[0], time = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Span u = step_rates(stages[i], w, x, reachable[i + 1], h);
    const double next = u.empty() ? reachable[i + 1] : std::clamp(x + 2.0 * h * u.hi, 0.0, reachable[i + 1]);
    const double pace = std::sqrt(x) + std::sqrt(next);
    if (!(pace > 0.0)) return kInfinity;
    time += 2.0 * h / pace;
    x = next;
  }
  return time;
}

double bound_on(const Path& path, const Cell& cell, const CarriedWafer& w, std::size_t intervals) {
  const double h = path.duration() / double(intervals);
  std::vector<Stage> stages;
  stages.reserve(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i) stages.push_back(stage_at(path.at(double(i) * h), cell));
  return traversal_time(stages, w, h);
}

}  // namespace

PathLowerBound path_lower_bound(const Path& path, const Cell& cell, bool loaded) {
  const CarriedWafer w{loaded, path.wafer()};
  PathLowerBound out;
  double coarser = bound_on(path, cell, w, kFirstIntervals / 2);
  for (std::size_t n = kFirstIntervals; n <= kFinestIntervals; n *= 2) {
    out.time = bound_on(path, cell, w, n);
    out.intervals = n;
    out.refinement = std::abs(out.time - coarser) / out.time;
    if (out.refinement <= kPathBoundAccuracy) return out;
    coarser = out.time;
  }
  throw InputError("path: its time-optimal traversal does not settle to " +
                   format_number(kPathBoundAccuracy) + " on " + std::to_string(kFinestIntervals) +
                   " intervals (last change " + format_number(out.refinement) + ")");
}

}  // namespace takt
