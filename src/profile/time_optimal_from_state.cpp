// The time-optimal motion from any state to any state (docs/method.md, "Motion from any state").
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "brake.hpp"
#include "cruise_family.hpp"
#include "junction_family.hpp"
#include "takt/error.hpp"
#include "takt/profile/time_optimal.hpp"
#include "takt/profile/valid_ranges.hpp"
#include "uddu_candidates.hpp"
#include "velocity_change.hpp"

namespace takt {
namespace {

using detail::Boundary;
using detail::Bounds;
using detail::Durations;

// A candidate's phase may come out this far below zero from rounding [share of its duration, or s].
constexpr double kNegativeTime = 1e-12;
// Limits are kept to this share of their size; the end is reached to this share of the state's.
constexpr double kLimitSlack = 1e-10;
constexpr double kEndSlack = 1e-9;
// The end a motion is looked for at when none reaches kEndSlack: finding one tells a precision limit
// from a defect.
constexpr double kCoarseEndSlack = 1e-3;
// What the returned motion's end must match the target to (the contract), relative to its size.
constexpr double kReachedShare = 1e-8;
// A quartic case is searched a little past the best duration so far: a tie to rounding still counts.
constexpr double kBoundSlack = 1e-9;

// Finite and within takt's ranges (false for NaN and ±∞).
bool bounded(double value) {
  return std::abs(value) <= kDistanceRange.hi;
}

void require_state(const char* name, const State& s) {
  if (bounded(s.position) && bounded(s.velocity) && bounded(s.acceleration)) [[likely]]
    return;
  for (const auto& [field, value] :
       {std::pair{".position", s.position}, {".velocity", s.velocity}, {".acceleration", s.acceleration}}) {
    if (!bounded(value)) {
      throw InputError(std::string(name) + field + " must be a finite number of magnitude <= " +
                       format_number(kDistanceRange.hi) + " (got " + format_number(value) + ")");
    }
  }
}

[[noreturn]] void refuse_target(const std::string& what) {
  throw InputError("target." + what);
}

// A target is reachable when it lies inside the limits and the velocity before it did too: arriving
// with the acceleration falling below zero means the velocity was higher just before.
void require_reachable(const State& target, const StateLimits& l) {
  const auto bound = [](double limit) { return format_number(limit); };
  if (target.velocity > l.v_max || target.velocity < l.v_min) {
    refuse_target("velocity " + format_number(target.velocity) + " lies outside the velocity limits [" +
                  bound(l.v_min) + ", " + bound(l.v_max) + "]");
  }
  if (target.acceleration > l.a_max || target.acceleration < l.a_min) {
    refuse_target("acceleration " + format_number(target.acceleration) +
                  " lies outside the acceleration limits [" + bound(l.a_min) + ", " + bound(l.a_max) + "]");
  }
  const double a = target.acceleration, before = a * a / (2 * l.j_max);
  if (a < 0.0 && target.velocity + before > l.v_max) {
    refuse_target("acceleration " + format_number(a) +
                  " cannot be reached: just before it the velocity was " +
                  format_number(target.velocity + before) + " > limits.v_max " + bound(l.v_max));
  }
  if (a > 0.0 && target.velocity - before < l.v_min) {
    refuse_target("acceleration " + format_number(a) +
                  " cannot be reached: just before it the velocity was " +
                  format_number(target.velocity - before) + " < limits.v_min " + bound(l.v_min));
  }
}

// The acceleration a phase ends at, set to the value the next phase holds exactly when it is that to
// rounding (a long hold or cruise would otherwise integrate the rounding into the position).
double snapped(double a, double exact, double slack) {
  return std::abs(a - exact) <= slack ? exact : a;
}

// The total duration of a candidate that keeps the bounds and ends at the boundary, else nothing.
// Rounding-level negative phases are set to zero. The velocity is not checked during the rise
// (phases 0 and 1): from a start that needs no brake it stays inside there by the brake's own rule,
// and after a brake it is still on its unavoidable way back inside.
std::optional<double> checked(Durations& t, const Boundary& b, const Bounds& l, double end_slack) {
  double total = 0.0;
  for (const double d : t) total += std::abs(d);
  for (double& d : t) {
    if (!(d >= -kNegativeTime * std::max(1.0, total))) return std::nullopt;
    d = std::max(d, 0.0);
  }
  const double v_slack = kLimitSlack * std::max(l.v_up, -l.v_low);
  const double a_slack = kLimitSlack * std::max(l.a_up, -l.a_low);
  const auto velocity_ok = [&](double v) { return v <= l.v_up + v_slack && v >= l.v_low - v_slack; };
  double p = 0.0, v = b.v0, a = b.a0, duration = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double jerk = detail::kPhaseJerkSigns[i] * l.jerk, dt = t[i];
    if (dt == 0.0) continue;
    const double a_end = a + dt * jerk;
    const bool rise = i < 2;
    if (!rise && a * a_end < 0.0 && !velocity_ok(v - a * a / (2 * jerk)))
      return std::nullopt;  // a turning point
    p += dt * (v + dt * (0.5 * a + dt * jerk / 6.0));
    v += dt * (a + 0.5 * dt * jerk);
    a = snapped(a_end, detail::exact_entry_acceleration(t, i + 1, l), a_slack);
    duration += dt;
    if ((!rise && !velocity_ok(v)) || a > l.a_up + a_slack || a < l.a_low - a_slack) return std::nullopt;
  }
  const bool reached = std::abs(p - b.distance) <= end_slack * std::max(1.0, std::abs(b.distance)) &&
                       std::abs(v - b.vf) <= end_slack * std::max(1.0, std::abs(b.vf)) &&
                       std::abs(a - b.af) <= end_slack * std::max(1.0, std::abs(b.af));
  if (!reached) return std::nullopt;
  return duration;
}

struct Best {
  Durations durations{};
  double duration = std::numeric_limits<double>::infinity();
  double sign = 1.0;  // +1: the first jerk is +j_max; −1: the mirrored direction
};

// The boundary and the limits seen from one direction: `sign` = −1 mirrors them so that the
// first jerk is positive.
struct Frame {
  double sign;
  Boundary boundary;
  Bounds bounds;
};

Frame frame_of(double sign, const State& from, const State& target, const StateLimits& lim) {
  return {sign,
          {sign * from.velocity, sign * from.acceleration, sign * (target.position - from.position),
           sign * target.velocity, sign * target.acceleration},
          sign > 0 ? Bounds{lim.v_max, lim.v_min, lim.a_max, lim.a_min, lim.j_max}
                   : Bounds{-lim.v_min, -lim.v_max, -lim.a_min, -lim.a_max, lim.j_max}};
}

void keep_fastest(detail::Candidates&& candidates, const Frame& f, double end_slack, Best& best) {
  for (int i = 0; i < candidates.count; ++i) {
    Durations& t = candidates.list[size_t(i)];
    const std::optional<double> duration = checked(t, f.boundary, f.bounds, end_slack);
    if (duration && *duration < best.duration) best = {t, *duration, f.sign};
  }
}

// The fastest candidate of both directions: the closed-form cases first, so that the quartic cases
// search only below the best duration found.
Best fastest(const State& from, const State& target, const StateLimits& limits, double end_slack) {
  const std::array<Frame, 2> frames{frame_of(1.0, from, target, limits),
                                    frame_of(-1.0, from, target, limits)};
  Best best;
  for (const Frame& f : frames) {
    keep_fastest(detail::closed_form_candidates(f.boundary, f.bounds), f, end_slack, best);
  }
  for (const Frame& f : frames) {
    const double bound = best.duration * (1 + kBoundSlack);
    keep_fastest(detail::quartic_candidates(f.boundary, f.bounds, bound), f, end_slack, best);
  }
  return best;
}

// The end of the trajectory as built must be the target to kReachedShare of its size: a motion so long
// or so fast that the double cannot hold its states that closely is refused rather than returned.
void require_reached(const JerkTrajectory& t, const State& target) {
  const State end = t.end();
  const auto near = [](double x, double want) {
    return std::abs(x - want) <= kReachedShare * std::max(1.0, std::abs(want));
  };
  if (near(end.position, target.position) && near(end.velocity, target.velocity) &&
      near(end.acceleration, target.acceleration)) [[likely]]
    return;
  throw InputError(
      "target: the motion takes " + format_number(t.duration()) +
      " s and cannot reach the target to 1e-8 of its size in double precision (docs/valid-ranges.md)");
}

std::string describe(const State& from, const State& target) {
  return "from (" + format_number(from.position) + ", " + format_number(from.velocity) + ", " +
         format_number(from.acceleration) + ") to (" + format_number(target.position) + ", " +
         format_number(target.velocity) + ", " + format_number(target.acceleration) + ")";
}

// The time-optimal motion proper from `from` (inside the limits), as phases with their exact entries.
detail::MotionPhases fastest_motion(const State& from, const State& target, const StateLimits& limits) {
  const Best best = fastest(from, target, limits, kEndSlack);
  if (!std::isfinite(best.duration)) {
    // A motion found at a coarser end is one the double cannot hold closely enough (a very long or
    // very fast one).
    const Best coarse = fastest(from, target, limits, kCoarseEndSlack);
    if (std::isfinite(coarse.duration)) {
      throw InputError("target: the motion takes " + format_number(coarse.duration) +
                       " s and cannot reach the target to 1e-8 of its size in double precision "
                       "(docs/valid-ranges.md)");
    }
    // Found by none of the cases even at the coarse end: in practice a motion whose phases differ in
    // length by more than the double resolves (a jerk phase of nanoseconds in a motion of hours).
    throw InputError("target: no motion found " + describe(from, target) +
                     " to within 1e-3 of the target; its phases span more than double precision resolves "
                     "(docs/valid-ranges.md), or this is a defect to report");
  }
  detail::MotionPhases out;
  const Bounds frame_bounds = frame_of(best.sign, from, target, limits).bounds;
  for (size_t i = 0; i < best.durations.size(); ++i) {
    out.entry[i] = best.sign * detail::exact_entry_acceleration(best.durations, i, frame_bounds);
    const double sign = detail::kPhaseJerkSigns[i];  // a hold is +0, never −0
    out.phases[i] = {best.durations[i], sign == 0.0 ? 0.0 : best.sign * sign * limits.j_max};
  }
  return out;
}

// The velocity of a motion's cruise (its fourth phase).
double cruise_velocity(const detail::MotionPhases& m, const State& from) {
  State s = from;
  for (std::size_t i = 0; i < 3; ++i) {
    s.jerk = m.phases[i].jerk;
    s = advance(s, m.phases[i].duration);
  }
  return s.velocity;
}

// The shortest motion proper of at least `duration` [s], longer than the time-optimal one `fastest`.
detail::MotionPhases longer_motion(const State& from, const State& target, const StateLimits& limits,
                                   double duration, const detail::MotionPhases& fastest) {
  const double nearest = cruise_velocity(fastest, from);
  if (auto found = detail::cruise_motion_near(from, target, limits, duration, nearest)) return *found;
  const std::vector<double> zero_cruise = detail::zero_cruise_velocities(from, target, limits);
  if (auto found = detail::cruise_motion(from, target, limits, duration, zero_cruise)) return *found;
  if (auto found = detail::junction_motion(from, target, limits, duration)) return *found;
  if (auto found = detail::shortest_cruise_motion_above(from, target, limits, duration, zero_cruise))
    return *found;
  throw InputError("min_duration: no motion " + describe(from, target) + " takes at least " +
                   format_number(duration) + " s after its brake; this is a defect to report");
}

void require_min_duration(double min_duration) {
  if (min_duration >= 0.0 && min_duration <= kTravelTimeRange.hi) [[likely]]
    return;
  throw InputError("min_duration must be a finite number in [0, " + format_number(kTravelTimeRange.hi) +
                   "] s (got " + format_number(min_duration) + ")");
}

}  // namespace

JerkTrajectory time_optimal_profile(const State& start, const State& target, const StateLimits& limits,
                                    double min_duration) {
  require_state("start", start);
  require_state("target", target);
  validate(limits);
  require_min_duration(min_duration);
  require_reachable(target, limits);
  const std::array<JerkPhase, 2> brake = detail::brake_phases(start.velocity, start.acceleration, limits);
  State from{start.position, start.velocity, start.acceleration, 0.0};
  for (const JerkPhase& phase : brake) {
    from.jerk = phase.jerk;
    from = advance(from, phase.duration);
  }
  const double braking = brake[0].duration + brake[1].duration;
  detail::MotionPhases motion = fastest_motion(from, target, limits);
  // A least duration within rounding of the fastest motion's is that motion (time synchronization
  // asks an axis for its own duration, summed in another order).
  if (motion.duration() + braking < min_duration * (1.0 - detail::kDurationRoundoff))
    motion = longer_motion(from, target, limits, min_duration - braking, motion);
  std::array<JerkPhase, JerkTrajectory::kMaxPhases> phases{};
  std::array<double, JerkTrajectory::kMaxPhases> entry{};
  phases[0] = brake[0];
  phases[1] = brake[1];
  entry[0] = entry[1] = std::numeric_limits<double>::quiet_NaN();
  std::copy(motion.phases.begin(), motion.phases.end(), phases.begin() + 2);
  std::copy(motion.entry.begin(), motion.entry.end(), entry.begin() + 2);
  JerkTrajectory trajectory(start, phases, JerkTrajectory::kMaxBrakePhases, entry);
  require_reached(trajectory, target);
  return trajectory;
}

}  // namespace takt
