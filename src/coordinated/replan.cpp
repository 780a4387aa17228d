// A new move from a motion's exact state mid-move (docs/method.md §28).
#include "takt/coordinated/replan.hpp"

#include <algorithm>
#include <array>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "takt/coordinated/wafer_extremes.hpp"
#include "takt/error.hpp"
#include "takt/profile/time_optimal.hpp"

namespace takt {
namespace {

// Durations this close are one: time synchronization has converged.
constexpr double kSyncShare = 1e-12;
// A duration some axis cannot take moves the end to the next one; a few such steps at most.
constexpr int kMaxSyncRounds = 16;
// Below this factor no slower run is tried (each halving runs the motion's ramps 8 times longer).
constexpr double kLeastFactor = 1.0 / 256.0;
constexpr std::uintmax_t kMaxFactorIterations = 40;
// The first factor tried sits this far below the one a margin rising as 1/f² would give.
constexpr double kFirstGuessShare = 0.8;
// Velocities and accelerations in proportion to the distances to this share (phase sync).
constexpr double kProportionShare = 1e-9;

using Trajectories = PerAxis<std::optional<JerkTrajectory>>;

// Where each axis is at t, and whether it must move (not at the target, or not at rest there).
struct Start {
  PerAxis<State> state;
  PerAxis<bool> moves{};
};

Start start_of(const MoveState& s, const PolarPoint& target) {
  Start out;
  for (const Axis a : kAllAxes) {
    const State& x = s.axes[a];
    out.state[a] = {x.position, x.velocity, x.acceleration, 0.0};
    out.moves[a] = x.position != target[a] || x.velocity != 0.0 || x.acceleration != 0.0;
  }
  return out;
}

// An axis' drive limits as signed bounds: towards the target the acceleration limit speeds it up
// and the deceleration limit slows it (away from it, the other way round); the jerk the lower of
// the two the drive allows, so that both hold.
StateLimits signed_limits(const MotionLimits& m, double direction) {
  const double up = direction >= 0.0 ? m.acceleration : m.deceleration;
  const double down = direction >= 0.0 ? m.deceleration : m.acceleration;
  return {m.velocity, -m.velocity, up, -down, std::min(m.jerk, m.decel_jerk)};
}

double direction_of(const State& s, double target) {
  if (target != s.position) return target > s.position ? 1.0 : -1.0;
  return s.velocity != 0.0 ? (s.velocity > 0.0 ? 1.0 : -1.0) : (s.acceleration > 0.0 ? -1.0 : 1.0);
}

// Every axis ends when the slowest does: each the shortest motion at least that long, until no axis
// must take longer (one in a blocked interval moves the end for all).
void synchronize_time(const Start& s, const PolarPoint& target, const PerAxis<StateLimits>& l,
                      Trajectories& out) {
  double end = 0.0;
  for (const Axis a : kAllAxes) {
    if (out[a]) end = std::max(end, out[a]->duration());
  }
  for (int round = 0; round < kMaxSyncRounds; ++round) {
    double longest = end;
    for (const Axis a : kAllAxes) {
      if (!s.moves[a]) continue;
      out[a] = time_optimal_profile(s.state[a], {target[a], 0.0, 0.0, 0.0}, l[a], end);
      longest = std::max(longest, out[a]->duration());
    }
    if (longest <= end * (1.0 + kSyncShare)) return;
    end = longest;
  }
}

// The path parameter's bounds along the line to the target: axis a moves Δ_a·s, so each of its
// bounds allows s that bound divided by Δ_a (mirrored where Δ_a < 0).
StateLimits line_limits(const Start& s, const PolarPoint& target, const PerAxis<StateLimits>& l) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  StateLimits out{kNone, -kNone, kNone, -kNone, kNone};
  for (const Axis a : kAllAxes) {
    const double d = target[a] - s.state[a].position;
    if (d == 0.0) continue;
    const double m = std::abs(d);
    const StateLimits& b = l[a];
    out.v_max = std::min(out.v_max, (d > 0 ? b.v_max : -b.v_min) / m);
    out.v_min = std::max(out.v_min, (d > 0 ? b.v_min : -b.v_max) / m);
    out.a_max = std::min(out.a_max, (d > 0 ? b.a_max : -b.a_min) / m);
    out.a_min = std::max(out.a_min, (d > 0 ? b.a_min : -b.a_max) / m);
    out.j_max = std::min(out.j_max, b.j_max / m);
  }
  return out;
}

// The distance of the axis that moves farthest: phase sync's reference.
Axis farthest(const Start& s, const PolarPoint& target) {
  Axis best = Axis::kR;
  for (const Axis a : kAllAxes) {
    if (std::abs(target[a] - s.state[a].position) > std::abs(target[best] - s.state[best].position)) best = a;
  }
  return best;
}

// One motion of s ∈ [0, 1] along the straight line; every axis' velocity and acceleration must be
// the line's (Δ_a·ṡ, Δ_a·s̈), else there is no such line.
JerkTrajectory line_motion(const Start& s, const PolarPoint& target, const PerAxis<StateLimits>& l) {
  const Axis ref = farthest(s, target);
  const double d_ref = target[ref] - s.state[ref].position;
  if (d_ref == 0.0)
    throw InputError("sync: \"phase\" needs a target away from the state at t (use \"time\" to stop there)");
  const double rate = s.state[ref].velocity / d_ref, change = s.state[ref].acceleration / d_ref;
  double v_scale = 0.0, a_scale = 0.0;
  for (const Axis a : kAllAxes) {
    v_scale = std::max(v_scale, std::abs(s.state[a].velocity));
    a_scale = std::max(a_scale, std::abs(s.state[a].acceleration));
  }
  for (const Axis a : kAllAxes) {
    const double d = target[a] - s.state[a].position;
    const bool in_line =
        std::abs(s.state[a].velocity - d * rate) <= kProportionShare * std::max(1.0, v_scale) &&
        std::abs(s.state[a].acceleration - d * change) <= kProportionShare * std::max(1.0, a_scale);
    if (!in_line)
      throw InputError(
          "sync: \"phase\" needs every axis' velocity and acceleration at t in proportion to its "
          "distance to the target (" +
          axis_field(a) + " is not); use \"time\"");
  }
  return time_optimal_profile({0.0, rate, change, 0.0}, {1.0, 0.0, 0.0, 0.0}, line_limits(s, target, l));
}

// The drive's limits at factor f: velocity ·f, acceleration ·f²; the jerk is kept, so that the
// drive may always change its acceleration at full rate (lowered too, it would hold a start's
// acceleration longer and carry its velocity past where the wafer slips).
MotionLimits lowered_limits(const MotionLimits& m, double f) {
  return {m.velocity * f, m.acceleration * f * f, m.deceleration * f * f, m.jerk, m.decel_jerk};
}

// The move at limit factor f.
Move move_at(const Start& s, const PolarPoint& target, const DriveLimits& drive, Sync sync,
             const SlipCondition& wafer, double f) {
  PerAxis<StateLimits> l;
  DriveLimits kept;
  for (const Axis a : kAllAxes) {
    if (!s.moves[a]) continue;
    kept[a] = lowered_limits(*drive[a], f);
    l[a] = signed_limits(*kept[a], direction_of(s.state[a], target[a]));
  }
  PerAxis<std::optional<AxisMotion>> axes;
  PolarPoint start;
  for (const Axis a : kAllAxes) start[a] = s.state[a].position;
  if (sync == Sync::kPhase) {
    const JerkTrajectory line = line_motion(s, target, l);
    const Profile p(ProfileKind::kTimeOptimal, PiecewiseJerkProfile::from_moving_start(line));
    for (const Axis a : kAllAxes) {
      if (s.moves[a]) axes[a] = AxisMotion{p, start[a], target[a] - start[a], 0.0};
    }
    return Move(start, target, sync, wafer, axes, kept);
  }
  Trajectories t;
  for (const Axis a : kAllAxes) {
    if (s.moves[a]) t[a] = time_optimal_profile(s.state[a], {target[a], 0.0, 0.0, 0.0}, l[a]);
  }
  if (sync == Sync::kTime) synchronize_time(s, target, l, t);
  for (const Axis a : kAllAxes) {
    if (t[a])
      axes[a] = AxisMotion{Profile(ProfileKind::kTimeOptimal, PiecewiseJerkProfile::from_moving_start(*t[a])),
                           start[a], 1.0, 0.0};
  }
  return Move(start, target, sync, wafer, axes, kept);
}

void require_request(double t, double duration, const PolarPoint& target) {
  if (!(t >= 0.0 && t <= duration))
    throw InputError("t must lie within the motion, [0, " + format_number(duration) + "] s (got " +
                     format_number(t) + ")");
  for (const Axis a : kAllAxes) {
    if (!std::isfinite(target[a]))
      throw InputError("target." + std::string(to_string(a)) + " must be a finite number");
  }
  if (target[Axis::kR] < 0.0)
    throw InputError("target.r must be >= 0 (a radius from the rotation axis; got " +
                     format_number(target[Axis::kR]) + ")");
}

// How far the move is from slipping, continuous in it: ≥ 0 exactly when slip_safe() holds.
double slip_slack(const Move& m) {
  const SlipCondition& w = m.wafer();
  const double margin = wafer_extremes(m).min_margin / w.safety_factor - 1.0;
  const double lift = 1.0 + lowest_z_acceleration(m) * w.safety_factor / w.gravity;
  return std::min(margin, lift);
}

// A move at a lowered factor, or none when its motions cannot be held in double precision (so slow
// that a duration passes takt's range).
template <class Build>
std::optional<Move> built_or_none(const Build& build, double f) {
  try {
    return build(f);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

Replan replan_from(const MoveState& state, const PolarPoint& target, const DriveLimits& drive, Sync sync,
                   const SlipCondition& wafer) {
  const Start s = start_of(state, target);
  for (const Axis a : kAllAxes) {
    if (s.moves[a] && !drive[a])
      throw InputError("limits: " + axis_field(a) + " moves and has no drive limits to replan it under");
  }
  // The state at t is the new move's first instant whatever its limits: it must keep the wafer.
  const double first = slip_margin(wafer.friction_coefficient, wafer.gravity,
                                   state.axes[Axis::kZ].acceleration, state.wafer.magnitude());
  if (first < wafer.safety_factor)
    throw InputError("wafer.safety_factor: the state at t has a slip margin of " + format_number(first) +
                     " < " + format_number(wafer.safety_factor) +
                     " already; no replan from it keeps the wafer");
  const auto build = [&](double f) { return move_at(s, target, drive, sync, wafer, f); };
  Move full = build(1.0);
  if (slip_slack(full) >= 0.0) return {std::move(full), 1.0};
  // The largest factor that keeps the wafer: from the factor that would keep it if the margin rose
  // as 1/f² (as it does for a motion from rest), lowered until one does, then the slack's root
  // between that and the last that did not.
  const double slack_full = slip_slack(full);
  double hi = 1.0, slack_hi = slack_full, slack_lo = 0.0;
  double lo = std::clamp(std::sqrt(std::max(0.0, 1.0 + slack_full)) * kFirstGuessShare, kLeastFactor,
                         kFirstGuessShare);
  std::optional<Move> kept;
  for (; lo >= kLeastFactor; hi = lo, lo /= 2.0) {
    std::optional<Move> m = built_or_none(build, lo);
    if (!m) break;
    slack_lo = slip_slack(*m);
    if (slack_lo >= 0.0) {
      kept.emplace(std::move(*m));
      break;
    }
    slack_hi = slack_lo;
  }
  if (!kept)
    throw InputError("wafer.safety_factor: no common lowering of the axes' limits (down to 1/" +
                     format_number(1.0 / kLeastFactor) +
                     ") keeps the wafer's slip margin at its safety factor from this state");
  if (slack_lo == 0.0) return {std::move(*kept), lo};
  // In u = 1/f² the accelerations, and so the margin, change about linearly: few steps find it.
  const auto slack = [&](double u) { return slip_slack(build(1.0 / std::sqrt(u))); };
  std::uintmax_t iterations = kMaxFactorIterations;
  const auto [u_unsafe, u_safe] = boost::math::tools::toms748_solve(
      slack, 1.0 / (hi * hi), 1.0 / (lo * lo), slack_hi, slack_lo,
      [](double a, double b) { return std::abs(b - a) <= 2.0 * kReplanFactorShare * std::min(a, b); },
      iterations);
  (void)u_unsafe;
  const double safe = 1.0 / std::sqrt(u_safe);
  if (Move m = build(safe); slip_slack(m) >= 0.0) return {std::move(m), safe};
  return {std::move(*kept), lo};
}

}  // namespace

Replan replan(const Move& move, double t, const PolarPoint& target, const DriveLimits& limits) {
  require_request(t, move.duration(), target);
  return replan_from(move.at(t), target, limits, move.sync(), move.wafer());
}

Replan replan(const Path& path, double t, const PolarPoint& target, const DriveLimits& limits, Sync sync) {
  require_request(t, path.duration(), target);
  return replan_from(path.at(t), target, limits, sync, path.wafer());
}

Move Move::replan(double t, const PolarPoint& target) const {
  return takt::replan(*this, t, target, limits_).move;
}

}  // namespace takt
